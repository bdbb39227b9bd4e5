// Shared by the crash-tolerance rostests: a node's process id (the master's
// lookupNode, then the node's own getPid over XML-RPC) and kill -9 of it.
#ifndef MPTP_TEST_ROS_NODE_KILL_H
#define MPTP_TEST_ROS_NODE_KILL_H

#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <signal.h>
#include <xmlrpcpp/XmlRpc.h>

#include <string>

namespace mptp_test {

/// The pid of `node` (e.g. "/belief_prm"), or -1 if it is not registered or
/// does not answer.
inline int nodePid(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue a, r;
  a[0] = ros::this_node::getName();
  if (!client.execute("getPid", a, r) || r.getType() != XmlRpc::XmlRpcValue::TypeArray || r.size() < 3) return -1;
  if (static_cast<int>(r[0]) != 1) return -1;
  return static_cast<int>(r[2]);
}

/// Waits (wall time) until `node` answers with a pid other than `old_pid`
/// (it was respawned); the new pid, or -1 after `seconds`.
inline int waitForNewPid(const std::string& node, int old_pid, double seconds) {
  const ros::WallTime t0 = ros::WallTime::now();
  while ((ros::WallTime::now() - t0).toSec() < seconds && ros::ok()) {
    const int pid = nodePid(node);
    if (pid > 0 && pid != old_pid) return pid;
    ros::WallDuration(0.2).sleep();
  }
  return -1;
}

/// kill -9: a crash, not a shutdown (no node unregisters).
inline bool killNode(int pid) { return pid > 0 && ::kill(pid, SIGKILL) == 0; }

}  // namespace mptp_test

#endif  // MPTP_TEST_ROS_NODE_KILL_H

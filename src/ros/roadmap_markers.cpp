#include "mptp/ros/roadmap_markers.h"

#include "mptp/motion/belief_prm_attachment.h"

namespace mptp {
namespace ros_adapter {

visualization_msgs::MarkerArray roadmapMarkers(const motion::Roadmap& rm, const std::string& frame_id) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker nodes, edges;
  for (auto* m : {&nodes, &edges}) {
    m->header.frame_id = frame_id;
    m->header.stamp = ros::Time::now();
    m->ns = "roadmap";
    m->action = visualization_msgs::Marker::ADD;
    m->pose.orientation.w = 1.0;
  }
  nodes.id = 0;
  nodes.type = visualization_msgs::Marker::POINTS;
  nodes.scale.x = nodes.scale.y = 0.08;
  edges.id = 1;
  edges.type = visualization_msgs::Marker::LINE_LIST;
  edges.scale.x = 0.01;
  edges.color.r = edges.color.g = edges.color.b = 0.5f;
  edges.color.a = 0.4f;
  for (const auto& n : rm.nodes()) {
    geometry_msgs::Point p;
    p.x = n.pose.x();
    p.y = n.pose.y();
    p.z = 0.03;
    nodes.points.push_back(p);
    std_msgs::ColorRGBA c;
    c.a = 1.0f;
    switch (n.kind) {
      case motion::RoadmapNode::Kind::kStart: c.g = 0.8f; break;
      case motion::RoadmapNode::Kind::kRegion: c.r = 0.1f; c.g = 0.1f; c.b = 0.1f; break;
      case motion::RoadmapNode::Kind::kFree: c.r = 0.6f; c.g = 0.6f; c.b = 0.6f; break;
      case motion::RoadmapNode::Kind::kDoorFront: c.r = 0.9f; c.g = 0.1f; c.b = 0.1f; break;
    }
    nodes.colors.push_back(c);
    for (const auto& e : rm.edges(n.id)) {
      if (e.to < n.id) continue;
      edges.points.push_back(p);
      geometry_msgs::Point q;
      q.x = rm.node(e.to).pose.x();
      q.y = rm.node(e.to).pose.y();
      q.z = 0.03;
      edges.points.push_back(q);
    }
  }
  out.markers.push_back(nodes);
  out.markers.push_back(edges);
  return out;
}

visualization_msgs::MarkerArray roadmapMarkers(const task::SemanticAttachment& attachment, const std::string& frame_id) {
  if (const auto* b = dynamic_cast<const motion::BeliefPrmAttachment*>(&attachment))
    return roadmapMarkers(b->roadmap(), frame_id);
  return {};
}

}  // namespace ros_adapter
}  // namespace mptp

// belief_prm_bench: roadmap size/build time and belief-PRM query times/costs on
// the office world, for d in {1, 1.5, 2}, modes {mptp, petlon} and a few seeds
// (issue 5, items 3-6). Prints CSV on stdout. Run on purpose, not in CI.
//
//   belief_prm_bench [--seeds N] [--densities 1,1.5,2] [--modes mptp,petlon]
//                    [--world PATH] [--belief PATH] [--set KEY=VALUE]... [--paths]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/motion/belief_prm.h"

using mptp::motion::BeliefPrm;
using mptp::motion::CostMode;
using mptp::motion::MotionAnswer;
using mptp::motion::MotionContext;

namespace {

std::string landmarksSeen(const BeliefPrm& prm, const MotionAnswer& a) {
  std::string out;
  for (size_t i = 1; i < a.path.size(); ++i)
    for (int l : prm.propagator().observableLandmarks(a.path[i].pose, {}))
      out += (out.empty() ? "" : "|") + prm.world().landmarks()[static_cast<size_t>(l)].id;
  return out.empty() ? "-" : out;
}

double minY(const MotionAnswer& a) {
  double y = 1e9;
  for (const auto& n : a.path) y = std::min(y, n.pose.y());
  return y;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = mptp::packageDirectory();
  std::string world = root + "/config/worlds/office.yaml";
  std::string belief_yaml = root + "/config/belief.yaml";
  int seeds = 3;
  std::vector<std::string> densities{"1", "1.5", "2"}, modes{"mptp", "petlon"};
  std::map<std::string, std::string> sets;
  bool paths = false;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--densities") { s = mptp::assign(args.value(), &v); densities = mptp::splitList(v); }
    else if (a == "--modes") { s = mptp::assign(args.value(), &v); modes = mptp::splitList(v); }
    else if (a == "--world") s = mptp::assign(args.value(), &world);
    else if (a == "--belief") s = mptp::assign(args.value(), &belief_yaml);
    else if (a == "--paths") paths = true;
    else if (a == "--set") {
      s = mptp::assign(args.value(), &v);
      const std::string kv = v;
      const auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::cerr << "--set expects KEY=VALUE\n";
        return 3;
      }
      sets[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else {
      std::cerr << "usage: belief_prm_bench [--seeds N] [--densities a,b] [--modes m,n] [--world PATH] [--belief PATH] "
                   "[--set KEY=VALUE]... [--paths]\n";
      return 3;
    }
    if (!s) {
      std::cerr << "error: " << s.message() << "\n";
      return 3;
    }
  }
  std::printf(
      "world,d,seed,mode,nodes,edges,build_s,query,time_s,predicts,updates,labels,cost,length_m,goal_trace,"
      "feasible,goal_node,min_y,landmarks_seen\n");
  for (const auto& d : densities) {
    for (int seed = 1; seed <= seeds; ++seed) {
      auto o = sets;
      o["density"] = d;
      o["seed"] = std::to_string(seed);
      auto prm = BeliefPrm::create(world, belief_yaml, root + "/config/belief_prm.yaml", o);
      if (!prm) {
        std::cerr << prm.status().toString() << "\n";
        return 3;
      }
      BeliefPrm& m = **prm;
      for (const auto& mode_name : modes) {
        auto mode = mptp::motion::parseCostMode(mode_name);
        if (!mode) {
          std::cerr << mode.status().toString() << "\n";
          return 3;
        }
        MotionContext ctx = m.initialContext();
        for (const std::string goal : {"c3", "c4"}) {
          const auto t0 = std::chrono::steady_clock::now();
          auto a = m.gotoRegion(ctx, goal, *mode);
          const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (!a) {
            std::cerr << a.status().toString() << "\n";
            return 3;
          }
          const std::string from = goal == "c3" ? "s" : "c3";
          std::printf("%s,%s,%d,%s,%zu,%zu,%.3f,%s->%s,%.4f,%ld,%ld,%ld,%.3f,%.2f,%.3f,%d,%d,%.2f,%s\n",
                      m.world().name().c_str(), d.c_str(), seed, mode_name.c_str(), m.roadmap().nodes().size(),
                      m.roadmap().edgeCount(), m.roadmap().buildSeconds(), from.c_str(), goal.c_str(), t,
                      a->ekf_predicts, a->ekf_updates, a->labels_expanded, a->cost, a->path_length, a->goal_trace,
                      a->feasible ? 1 : 0, a->goal_node, minY(*a), landmarksSeen(m, *a).c_str());
          if (paths) {
            for (const auto& n : a->path)
              std::fprintf(stderr, "  %d (%.2f, %.2f) tr=%.3f\n", n.node, n.pose.x(), n.pose.y(),
                           n.belief.cov.trace());
          }
          if (!a->found) break;
          ctx = a->successor;
        }
      }
    }
  }
  return 0;
}

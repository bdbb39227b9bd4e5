// Generated instances of the test domains test/data/pddl/gate and
// test/data/pddl/crane (one agent's action must fit inside another's; a
// resource released at one action's end is used again later), shared by
// task_temporal_soundness_test and bench/makespan_bench.
#ifndef MPTP_TEST_UNIT_TEMPORAL_INSTANCES_H
#define MPTP_TEST_UNIT_TEMPORAL_INSTANCES_H

#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mptp {
namespace instances {

// A gate problem: places west, mid_1..mid_m, east on a road chain (lengths
// 1-6: driving round may be cheaper than the gate's 4), a helper at the
// booth, the courier at the west end; one parcel between the ends, either
// way, or two parcels swapped between them.
inline std::string gateProblem(std::mt19937& rng, int index) {
  std::uniform_int_distribution<int> mids(1, 2), len(1, 6), scenario(0, 3);
  const int m = mids(rng);
  std::vector<std::string> chain = {"west"};
  for (int i = 1; i <= m; ++i) chain.push_back("mid" + std::to_string(i));
  chain.push_back("east");
  std::vector<std::pair<std::string, std::string>> parcels;  // from, to
  const int sc = scenario(rng);
  if (sc == 0) parcels = {{"west", "east"}, {"east", "west"}};
  else if (sc == 1) parcels = {{"west", "east"}};
  else parcels = {{"east", "west"}};
  std::ostringstream o;
  o << "(define (problem gate-gen-" << index << ") (:domain gate)\n  (:objects";
  for (const auto& p : chain) o << " " << p;
  o << " booth - place k - courier h - helper g - gate";
  for (size_t i = 0; i < parcels.size(); ++i) o << " x" << i;
  o << " - parcel)\n  (:init (at k west) (at h booth) (empty k) (button booth g)\n"
    << "    (through west east g) (through east west g) (= (cost) 0)\n";
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    const int l = len(rng);
    o << "    (road " << chain[i] << " " << chain[i + 1] << ") (road " << chain[i + 1] << " " << chain[i] << ")"
      << " (= (len " << chain[i] << " " << chain[i + 1] << ") " << l << ") (= (len " << chain[i + 1] << " "
      << chain[i] << ") " << l << ")\n";
  }
  for (size_t i = 0; i < parcels.size(); ++i) o << "    (parcel-at x" << i << " " << parcels[i].first << ")\n";
  o << "  )\n  (:goal (and";
  for (size_t i = 0; i < parcels.size(); ++i) o << " (parcel-at x" << i << " " << parcels[i].second << ")";
  o << "))\n  (:metric minimize (cost)))\n";
  return o.str();
}

// A crane problem: 2 or 3 linked sites, a worker, one or two cranes whose
// lifts last 3, 5 or 7 (a weld lasts 4), one or two beams.
inline std::string craneProblem(std::mt19937& rng, int index) {
  std::uniform_int_distribution<int> sites(2, 3), cranes(1, 2), beams(1, 2), dist(1, 4), hold(0, 2);
  const int ns = sites(rng), nc = cranes(rng), nb = beams(rng);
  std::uniform_int_distribution<int> site(1, ns);
  std::ostringstream o;
  o << "(define (problem crane-gen-" << index << ") (:domain crane)\n  (:objects";
  for (int s = 1; s <= ns; ++s) o << " s" << s;
  o << " - site w - worker";
  for (int c = 0; c < nc; ++c) o << " c" << c;
  o << " - crane";
  for (int b = 0; b < nb; ++b) o << " b" << b;
  o << " - beam)\n  (:init (at w s" << site(rng) << ") (idle w) (= (cost) 0)\n";
  for (int c = 0; c < nc; ++c) {
    // The last crane is long enough for a weld, so that most instances are solvable.
    const int h = c == nc - 1 ? (hold(rng) == 0 ? 5 : 7) : 3 + 2 * hold(rng);
    o << "    (at c" << c << " s" << site(rng) << ") (free c" << c << ") (= (hold c" << c << ") " << h << ")\n";
  }
  for (int s = 1; s < ns; ++s) {
    const int d = dist(rng);
    o << "    (link s" << s << " s" << s + 1 << ") (link s" << s + 1 << " s" << s << ") (= (dist s" << s << " s"
      << s + 1 << ") " << d << ") (= (dist s" << s + 1 << " s" << s << ") " << d << ")\n";
  }
  for (int b = 0; b < nb; ++b) o << "    (beam-at b" << b << " s" << site(rng) << ")\n";
  o << "  )\n  (:goal (and";
  for (int b = 0; b < nb; ++b) o << " (welded b" << b << ")";
  o << "))\n  (:metric minimize (cost)))\n";
  return o.str();
}

/// The problem with its cost metric replaced by (:metric minimize (total-time)).
inline std::string withMakespanMetric(std::string problem) {
  const std::string from = "(:metric minimize (cost))";
  const size_t at = problem.find(from);
  if (at != std::string::npos) problem.replace(at, from.size(), "(:metric minimize (total-time))");
  return problem;
}

}  // namespace instances
}  // namespace mptp

#endif  // MPTP_TEST_UNIT_TEMPORAL_INSTANCES_H

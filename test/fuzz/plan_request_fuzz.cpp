/**
 * @file plan_request_fuzz.cpp
 * @brief libFuzzer target: the core part of a plan request, i.e. the
 *        planning facade that the ROS plan service calls (task/plan_request.h;
 *        issue 16 item 1).
 *
 * The input's bytes decide every field of a PlanRequest (byte_reader.h):
 * the facade (the office world with its cost table, or the corridor world
 * with the belief-space PRM), the domain and problem (shipped, or text from
 * the input), goal regions (known names or not), achieved facts, a start
 * belief with any doubles (NaN, infinities, a non-PSD covariance), roadmap
 * edits (doors, discs, garbage), the cost mode, seed, density, strategy and
 * search options. The time limit is kept in (0, 0.25] s, so that no input
 * plans for long (0 would mean no limit), and the memory limit at 512 MB.
 * Properties, beyond not crashing, leaking or hanging:
 *  - the facade answers every request with a status, and a message whenever
 *    there is no plan;
 *  - a plan's steps are ordered in time, with finite start times and
 *    durations;
 *  - the facade answers the same request the same way again afterwards
 *    (nothing a failed request did changed it), except for limits hit by
 *    time.
 */
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "byte_reader.h"
#include "fuzz_check.h"
#include "mptp/task/plan_request.h"
#include "mptp/task/roadmap_edit.h"

using namespace mptp;
using namespace mptp::task;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;

std::unique_ptr<PlanningFacade> makeFacade(const std::string& world, const std::string& domain,
                                           const std::string& attachment, const std::string& config,
                                           std::vector<std::string> overrides) {
  PlanningSetup setup;
  setup.world_file = kRoot + "/config/worlds/" + world + ".yaml";
  setup.domain_file = kRoot + "/pddl/" + domain + "/domain.pddl";
  setup.attachment.name = attachment;
  setup.attachment.config_file = kRoot + "/" + config;
  setup.attachment.overrides = std::move(overrides);
  setup.max_cached_attachments = 4;
  auto f = PlanningFacade::create(std::move(setup));
  FUZZ_CHECK(f.isOk(), f.status().message());
  return std::move(f).value();
}

double anyDouble(fuzz::ByteReader& in) {
  switch (in.integer<int>(0, 7)) {
    case 0: return std::nan("");
    case 1: return in.boolean() ? INFINITY : -INFINITY;
    case 2: return in.anyBits();
    default: return in.number(-2.0, 40.0);
  }
}

std::string pick(fuzz::ByteReader& in, const std::vector<std::string>& known) {
  if (in.integer<int>(0, 5) == 0) return in.text(24);
  return known[in.integer<std::size_t>(0, known.size() - 1)];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  static PlanningFacade* office = makeFacade("office", "office", "table", "pddl/office/tables/office.yaml", {})
                                      .release();
  // The corridor with the belief-space PRM at a low density, so that a
  // roadmap is built in well under a second.
  static PlanningFacade* corridor =
      makeFacade("corridor", "corridor", "belief_prm", "config/belief_prm.yaml",
                 {"world_file=config/worlds/corridor.yaml", "density=0.5"})
          .release();
  fuzz::ByteReader in(data, size);
  const bool use_corridor = in.integer<int>(0, 3) == 0;
  PlanningFacade& facade = use_corridor ? *corridor : *office;
  const std::string domain = use_corridor ? "corridor" : "office";
  const std::vector<std::string> regions =
      use_corridor ? std::vector<std::string>{"s", "corridor", "r1", "r2", "r3", "r5", "r9", "r10"}
                   : std::vector<std::string>{"s", "c1", "c2", "c3", "c6", "c9", "l"};

  PlanRequest req;
  switch (in.integer<int>(0, 5)) {
    case 0: req.domain_text = in.text(4096); break;
    case 1: req.domain_path = kRoot + "/pddl/" + (use_corridor ? "office" : "corridor") + "/domain.pddl"; break;
    default: break;  // the setup's domain
  }
  switch (in.integer<int>(0, 5)) {
    case 0: req.problem_text = in.text(4096); break;
    case 1:
      req.problem_path = kRoot + "/pddl/" + domain + "/problems/" +
                         (use_corridor ? "corridor_r2_r3.pddl" : "office_c2.pddl");
      break;
    case 2: break;  // no problem at all
    default: {
      const int n = in.integer<int>(0, 4);
      for (int i = 0; i < n; ++i) req.goal_regions.push_back(pick(in, regions));
    }
  }
  const int n_achieved = in.integer<int>(0, 2);
  for (int i = 0; i < n_achieved; ++i) {
    const std::string text = in.boolean() ? "(" + std::string(use_corridor ? "visited " : "collected ") +
                                                    pick(in, regions) + ")"
                                              : in.text(32);
    auto atom = parseFactAtom(text);
    if (atom) req.achieved.push_back(*atom);
    else FUZZ_CHECK(fuzz::saysWhy(atom.status().message()), "fact rejected without a message");
  }
  if (in.boolean()) {
    Waypoint w;
    w.x = in.boolean() ? anyDouble(in) : in.number(0.0, 36.0);
    w.y = in.boolean() ? anyDouble(in) : in.number(0.0, 25.0);
    w.theta = anyDouble(in);
    if (in.boolean()) {
      for (double& c : w.covariance) c = anyDouble(in);
    } else {
      w.covariance[0] = w.covariance[4] = in.number(0.0, 0.5);
      w.covariance[8] = in.number(0.0, 0.1);
    }
    req.start_belief = w;
  }
  const int n_edits = in.integer<int>(0, 2);
  for (int i = 0; i < n_edits; ++i) {
    std::string text;
    switch (in.integer<int>(0, 2)) {
      case 0: text = pick(in, {"d1", "door_r1", "c2_door", "lift_door"}); break;
      case 1: {
        BlockedDisc d{anyDouble(in), anyDouble(in), anyDouble(in)};
        text = formatBlockedEdit(d);
        break;
      }
      default: text = "blocked:" + in.text(24);
    }
    auto edit = parseRoadmapEdit(text);
    if (edit) req.roadmap_edits.push_back(*edit);
    else FUZZ_CHECK(fuzz::saysWhy(edit.status().message()), "edit rejected without a message");
  }
  req.cost_mode = pick(in, {"", "", "euclidean", "sigma_euclidean", "petlon", "mptp"});
  req.seed = in.integer<int>(-1, 2);
  const double densities[] = {-1.0, 0.5, 0.8, 0.0};
  req.density = densities[in.integer<int>(0, 3)];
  req.strategy = in.integer<int>(0, 4) == 0 ? PlanStrategy::kPetlonLoop : PlanStrategy::kAttachmentSearch;
  req.search.mode = in.boolean() ? SearchMode::kAnytime : SearchMode::kOptimal;
  req.search.time_limit = in.number(0.01, 0.25);
  req.search.memory_limit_mb = 512;
  req.search.threads = 1;
  if (in.integer<int>(0, 7) == 0) req.search.time_limit = -anyDouble(in);  // an invalid limit
  if (in.boolean()) req.feasibility = in.boolean() ? FeasibilityPolicy::kPrune : FeasibilityPolicy::kCheckFinal;

  if (req.search.time_limit == 0) return 0;  // 0 = no limit: not for a fuzzer
  const PlanResult r = facade.plan(req);
  FUZZ_CHECK(r.hasPlan() || fuzz::saysWhy(r.message), std::string("no plan and no message, status ") +
                                                         planStatusName(r.status));
  double last = -INFINITY;
  for (const auto& s : r.steps) {
    FUZZ_CHECK(std::isfinite(s.start) && std::isfinite(s.duration) && s.duration >= 0, "a step with bad times");
    FUZZ_CHECK(s.start >= last, "plan steps out of time order");
    last = s.start;
  }
  if (r.status == PlanStatus::kInputError) {
    // Bad input changes nothing: the same request is refused the same way.
    const PlanResult again = facade.plan(req);
    FUZZ_CHECK(again.status == PlanStatus::kInputError && again.message == r.message,
               "a refused request is answered differently the second time: " + again.message);
  }
  return 0;
}

// validation_bench: the paper's office "Validation" (§V-C): plan c3, c4, c6,
// c9 (pddl/office/problems/office_c3_c4_c6_c9.pddl) with Euclidean cost and
// with σ-Euclidean cost, then give the Euclidean plan to the motion planner to
// cost its uncertainty (the paper: 298.84 against the σ-Euclidean plan's
// 90.89, about 3.3x). Per seed (roadmap and observation seed), both plans come
// from one facade, on the same roadmap; both are replayed leg by leg under
// σ-Euclidean cost from the world's start belief (execution/monte_carlo.h
// replayPlan, as mptp_recost does), and the ratio is the Euclidean plan's
// re-costed total over the σ-Euclidean plan's. Non-navigation steps keep their
// plan cost. One CSV row per seed (--out).
// Run on purpose (bench/run_paper.sh), not in CI.
//
//   validation_bench [--seeds N] [--d D] [--time-limit S] [--out PATH]
#include <cstdio>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/statistics.h"
#include "mptp/execution/monte_carlo.h"
#include "paper_bench.h"

namespace {

namespace ex = mptp::execution;

struct Recost {
  double total = 0, length = 0, sum_trace = 0, final_trace = 0;
  bool feasible = true;
};

/// The plan `r` replayed under `mode` on `prm`.
mptp::Result<Recost> recost(mptp::motion::BeliefPrm& prm, const mptp::task::PlanResult& r,
                            mptp::motion::CostMode mode) {
  const ex::PlanFile plan = ex::planFileFromResult(r);
  auto legs = ex::replayPlan(prm, plan.steps, mode);
  if (!legs) return legs.status();
  Recost out;
  std::size_t k = 0;
  for (const auto& s : plan.steps) {
    if (!ex::isNavigationAction(s.action)) {
      out.total += s.cost;
      continue;
    }
    const auto& a = (*legs)[k++];
    out.total += a.cost;
    out.length += a.path_length;
    out.sum_trace += a.sum_trace;
    out.final_trace = a.goal_trace;
    out.feasible = out.feasible && a.found && a.feasible;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 25;
  double density = -1, time_limit = 300;
  std::string out_path = "bench/out/validation.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--seeds") s = mptp::assign(args.integer(1), &seeds);
    else if (a == "--d") s = mptp::assign(args.number(0.0), &density);
    else if (a == "--time-limit") s = mptp::assign(args.number(0.0), &time_limit);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else s = mptp::Status::inputError("unknown option '" + a + "' (usage: validation_bench [--seeds N] [--d D] "
                                      "[--time-limit S] [--out PATH])");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  std::ofstream csv = mptp::bench::openCsv(
      out_path, "validation_bench: office c3 c4 c6 c9, Euclidean and sigma-Euclidean plans (optimal A*), "
                "both re-costed under sigma-Euclidean cost; times include building the roadmap");
  csv << "seed,d,euclid_status,sigma_status,euclid_plan_cost,euclid_length_m,euclid_recost,euclid_sum_trace,"
         "euclid_final_trace,sigma_plan_cost,sigma_length_m,sigma_recost,sigma_sum_trace,sigma_final_trace,ratio,"
         "euclid_s,sigma_s,"
      << mptp::bench::metaHeader() << "\n";
  std::printf("validation_bench: %s; %d seed(s)\n", mptp::bench::machine().c_str(), seeds);
  std::vector<double> ratios, er, sr;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto facade = mptp::bench::beliefPrmFacade("pddl/office/domain.pddl", "config/worlds/office.yaml");
    mptp::task::PlanRequest req;
    req.problem_path = mptp::resolveResource("pddl/office/problems/office_c3_c4_c6_c9.pddl");
    req.seed = seed;
    req.density = density;
    req.search.time_limit = time_limit;
    req.cost_mode = "euclidean";
    const auto e = mptp::bench::timedPlan(*facade, req);
    req.cost_mode = "sigma_euclidean";
    const auto s = mptp::bench::timedPlan(*facade, req);
    for (const auto* run : {&e, &s}) {
      if (run->result.status == mptp::task::PlanStatus::kInputError) {
        std::fprintf(stderr, "error: %s\n", run->result.message.c_str());
        return 3;
      }
    }
    Recost re, rs;
    double ratio = NAN;
    if (e.result.hasPlan() && s.result.hasPlan()) {
      auto att = facade->attachment("sigma_euclidean", seed, density);
      auto* bp = att ? dynamic_cast<mptp::motion::BeliefPrmAttachment*>(*att) : nullptr;
      if (!bp) {
        std::fprintf(stderr, "error: no belief-PRM attachment\n");
        return 3;
      }
      auto a = recost(bp->module(), e.result, mptp::motion::CostMode::kSigmaEuclidean);
      auto b = recost(bp->module(), s.result, mptp::motion::CostMode::kSigmaEuclidean);
      if (!a || !b) {
        std::fprintf(stderr, "error: %s\n", (!a ? a.status() : b.status()).toString().c_str());
        return 3;
      }
      re = *a;
      rs = *b;
      ratio = re.total / rs.total;
      ratios.push_back(ratio);
      er.push_back(re.total);
      sr.push_back(rs.total);
    }
    csv << seed << "," << density << "," << mptp::task::planStatusName(e.result.status) << ","
        << mptp::task::planStatusName(s.result.status) << "," << e.result.cost << "," << re.length << ","
        << re.total << "," << re.sum_trace << "," << re.final_trace << "," << s.result.cost << "," << rs.length << ","
        << rs.total << "," << rs.sum_trace << "," << rs.final_trace << "," << ratio << "," << e.total_s << ","
        << s.total_s << "," << mptp::bench::metaColumns(s.roadmap, true) << "\n";
    csv.flush();
    std::printf("  seed %d: Euclidean plan %.2f m, re-costed %.2f; sigma-Euclidean plan %.2f m, %.2f; ratio %.2f\n",
                seed, re.length, re.total, rs.length, rs.total, ratio);
    std::fflush(stdout);
  }
  if (!ratios.empty()) {
    std::printf("median over %zu seeds: Euclidean plan re-costed %.2f, sigma-Euclidean plan %.2f, ratio %.2f "
                "(IQR %.2f-%.2f; paper 298.84 / 90.89 = 3.29)\n",
                ratios.size(), mptp::median(er), mptp::median(sr), mptp::median(ratios), mptp::quantile(ratios, 0.25),
                mptp::quantile(ratios, 0.75));
  }
  std::printf("CSV: %s\n", out_path.c_str());
  return 0;
}

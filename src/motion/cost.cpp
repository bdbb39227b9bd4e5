#include "mptp/motion/cost.h"

namespace mptp {
namespace motion {

const char* costModeName(CostMode mode) {
  switch (mode) {
    case CostMode::kMptp: return "mptp";
    case CostMode::kPetlon: return "petlon";
    case CostMode::kSigmaEuclidean: return "sigma_euclidean";
    case CostMode::kEuclidean: return "euclidean";
  }
  return "?";
}

Result<CostMode> parseCostMode(const std::string& name) {
  for (CostMode m : {CostMode::kMptp, CostMode::kPetlon, CostMode::kSigmaEuclidean, CostMode::kEuclidean})
    if (name == costModeName(m)) return m;
  return Status::inputError("unknown cost mode '" + name +
                            "' (expected one of: mptp, petlon, sigma_euclidean, euclidean)");
}

const char* searchAlgorithmName(SearchAlgorithm search) {
  return search == SearchAlgorithm::kGreedy ? "greedy" : "best_first";
}

Result<SearchAlgorithm> parseSearchAlgorithm(const std::string& name) {
  if (name == "greedy") return SearchAlgorithm::kGreedy;
  if (name == "best_first") return SearchAlgorithm::kBestFirst;
  return Status::inputError("unknown search '" + name + "' (expected one of: greedy, best_first)");
}

double additiveCost(CostMode mode, const CostWeights& w, double length, double sum_trace) {
  switch (mode) {
    case CostMode::kMptp: return w.mu * length + w.msigma * sum_trace;
    case CostMode::kPetlon: return w.mu * length;
    case CostMode::kSigmaEuclidean: return w.msigma * sum_trace;
    case CostMode::kEuclidean: return 0.0;
  }
  return 0.0;
}

double terminalCost(CostMode mode, const CostWeights& w, double euclid_start_goal) {
  if (mode == CostMode::kSigmaEuclidean) return w.meuc * euclid_start_goal;
  if (mode == CostMode::kEuclidean) return euclid_start_goal;
  return 0.0;
}

}  // namespace motion
}  // namespace mptp

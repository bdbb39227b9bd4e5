#include "mptp/common/status.h"

namespace mptp {

const char* statusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kInvalidPlan: return "invalid plan";
    case StatusCode::kUnsolvable: return "unsolvable";
    case StatusCode::kInputError: return "input error";
    case StatusCode::kTimeLimit: return "time limit";
    case StatusCode::kMemoryLimit: return "memory limit";
    case StatusCode::kNotFound: return "not found";
    case StatusCode::kInfeasible: return "infeasible";
    case StatusCode::kInternal: return "internal error";
    case StatusCode::kTransportFailure: return "transport failure";
  }
  return "unknown";
}

std::string Status::toString() const {
  if (isOk()) return "ok";
  return std::string(statusCodeName(code_)) + ": " + message_;
}

}  // namespace mptp

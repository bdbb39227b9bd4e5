// mptp_validate DOMAIN PROBLEM PLAN [--attachment NAME --attachment-config FILE] [--epsilon E]
//
// Validates a temporal plan independently of any planner and prints the
// metric. Exit codes (mptp/common/status.h): 0 valid, 1 invalid plan (the
// first failing step and the reason are printed), 3 input error.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/semantic_attachment.h"

namespace {

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0
            << " DOMAIN PROBLEM PLAN [--attachment NAME --attachment-config FILE] [--set KEY=VALUE ...] [--epsilon E]\n";
  return static_cast<int>(mptp::StatusCode::kInputError);
}

int inputError(const mptp::Status& s) {
  std::cerr << "error: " << s.message() << "\n";
  return static_cast<int>(mptp::StatusCode::kInputError);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string attachment_name, attachment_config;
  std::vector<std::string> overrides;
  mptp::task::ValidatorOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    if (a == "--attachment") {
      if (!value(&attachment_name)) return usage(argv[0]);
    } else if (a == "--attachment-config") {
      if (!value(&attachment_config)) return usage(argv[0]);
    } else if (a == "--set") {
      std::string kv;
      if (!value(&kv)) return usage(argv[0]);
      overrides.push_back(kv);
    } else if (a == "--epsilon") {
      std::string e;
      if (!value(&e)) return usage(argv[0]);
      char* end = nullptr;
      options.epsilon = std::strtod(e.c_str(), &end);
      if (end == e.c_str() || *end != '\0' || !(options.epsilon > 0)) {
        return inputError(mptp::Status::inputError("--epsilon expects a positive number, found '" + e + "'"));
      }
    } else if (a == "-h" || a == "--help") {
      usage(argv[0]);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "error: unknown option '" << a << "'\n";
      return usage(argv[0]);
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 3) return usage(argv[0]);
  if (!attachment_config.empty() && attachment_name.empty()) {
    return inputError(mptp::Status::inputError("--attachment-config given without --attachment"));
  }

  auto domain = mptp::pddl::loadDomain(positional[0]);
  if (!domain) return inputError(domain.status());
  auto problem = mptp::pddl::loadProblem(positional[1], *domain);
  if (!problem) return inputError(problem.status());
  auto plan = mptp::pddl::loadPlan(positional[2]);
  if (!plan) return inputError(plan.status());

  std::unique_ptr<mptp::task::SemanticAttachment> attachment;
  if (!attachment_name.empty()) {
    auto made = mptp::task::makeAttachment(attachment_name, attachment_config, overrides);
    if (!made) return inputError(made.status());
    attachment = std::move(made).value();
    options.initial_context = attachment->initialContext();
    options.attachment = attachment.get();
  }

  auto report = mptp::task::validatePlan(*domain, *problem, *plan, options);
  if (!report) return inputError(report.status());
  if (!report->valid) {
    std::cout << "plan invalid\n" << report->reason << "\n";
    return static_cast<int>(mptp::StatusCode::kInvalidPlan);
  }
  std::cout << "plan valid\n";
  if (report->has_metric) {
    std::cout << "metric: " << report->metric << "\n";
  } else if (problem->metric.present) {
    std::cout << "metric: undefined\n";
  } else {
    std::cout << "metric: none (the problem has no :metric)\n";
  }
  std::cout << "makespan: " << report->makespan << "\n";
  return 0;
}

// mptp_validate DOMAIN PROBLEM PLAN [--attachment NAME --attachment-config FILE] [--epsilon E]
//
// Validates a temporal plan independently of any planner and prints the
// metric. Exit codes (mptp/common/status.h): 0 valid, 1 invalid plan (the
// first failing step and the reason are printed), 3 input error. Where the
// domain or problem strays from the PDDL BNF but is read as VAL reads it
// (pddl/parser.h), "warning: file:line:col: ..." goes to stderr.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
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

/// Where the input strays from the PDDL BNF but was read leniently.
void printWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string attachment_name, attachment_config;
  std::vector<std::string> overrides;
  mptp::task::ValidatorOptions options;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    std::string v;
    mptp::Status s;
    if (a == "--attachment") s = mptp::assign(args.value(), &attachment_name);
    else if (a == "--attachment-config") s = mptp::assign(args.value(), &attachment_config);
    else if (a == "--set") { s = mptp::assign(args.value(), &v); overrides.push_back(v); }
    else if (a == "--epsilon") s = mptp::assign(args.number(0.0, false, "a positive number"), &options.epsilon);
    else if (a == "-h" || a == "--help") { usage(argv[0]); return 0; }
    else if (!a.empty() && a[0] == '-') { std::cerr << "error: unknown option '" << a << "'\n"; return usage(argv[0]); }
    else positional.push_back(a);
    if (!s) return inputError(s);
  }
  if (positional.size() != 3) return usage(argv[0]);
  if (!attachment_config.empty() && attachment_name.empty()) {
    return inputError(mptp::Status::inputError("--attachment-config given without --attachment"));
  }

  auto domain = mptp::pddl::loadDomain(positional[0]);
  if (!domain) return inputError(domain.status());
  printWarnings(domain->warnings);
  auto problem = mptp::pddl::loadProblem(positional[1], *domain);
  if (!problem) return inputError(problem.status());
  printWarnings(problem->warnings);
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

/**
 * @file plan_fuzz.cpp
 * @brief libFuzzer target: the plan reader (pddl/plan.h), and the validator
 *        on what it reads (issue 16 item 1).
 *
 * Input: plan text (the corpus' seeds are the shipped and test plans).
 * Properties, beyond not crashing, leaking or hanging:
 *  - a rejection carries a message;
 *  - a parsed plan prints (printPlan) to text that parses to a plan printing
 *    the same;
 *  - validating it against the office domain's small problem with its cost
 *    table gives a report (valid or with a reason), or an input error with a
 *    message: never a crash or an internal error.
 */
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/table_attachment.h"

using namespace mptp;

namespace {

struct Fixture {
  pddl::Domain domain;
  pddl::Problem problem;
  task::TableAttachment table;
  Fixture() {
    const std::string root = MPTP_SOURCE_DIR;
    auto d = pddl::loadDomain(root + "/pddl/office/domain.pddl");
    FUZZ_CHECK(d.isOk(), d.status().message());
    domain = *d;
    auto p = pddl::loadProblem(root + "/test/data/pddl/office_small.pddl", domain);
    FUZZ_CHECK(p.isOk(), p.status().message());
    problem = *p;
    const Status s = table.configureFromFile(root + "/test/data/pddl/office_small_table.yaml");
    FUZZ_CHECK(s.isOk(), s.message());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Fixture* fixture = new Fixture();  // lives for the process, like libFuzzer's
  if (size > 64 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto plan = pddl::parsePlan(text, "fuzz.plan");
  if (!plan) {
    FUZZ_CHECK(plan.status().code() == StatusCode::kInputError, plan.status().message());
    FUZZ_CHECK(fuzz::saysWhy(plan.status().message()), "plan rejected without a message");
    return 0;
  }
  const std::string printed = pddl::printPlan(*plan);
  auto again = pddl::parsePlan(printed, "printed.plan");
  FUZZ_CHECK(again.isOk(), "the printed plan does not parse: " + again.status().message() + "\n" + printed);
  FUZZ_CHECK(pddl::printPlan(*again) == printed, "the printed plan prints differently:\n" + printed);
  task::ValidatorOptions options;
  options.attachment = &fixture->table;
  auto report = task::validatePlan(fixture->domain, fixture->problem, *plan, options);
  if (!report) {
    FUZZ_CHECK(report.status().code() == StatusCode::kInputError, report.status().message());
    FUZZ_CHECK(fuzz::saysWhy(report.status().message()), "validation failed without a message");
    return 0;
  }
  FUZZ_CHECK(report->valid || fuzz::saysWhy(report->reason), "an invalid plan without a reason");
  return 0;
}

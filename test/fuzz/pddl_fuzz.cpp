/**
 * @file pddl_fuzz.cpp
 * @brief libFuzzer target: the PDDL domain and problem parsers with
 *        grounding (issue 16 item 1).
 *
 * Input: a domain, optionally followed by a line ";;;; problem" and a
 * problem (the corpus' seeds are the shipped domains with their problems and
 * the error fixtures). Properties, beyond not crashing, leaking or hanging:
 *  - every rejection carries a message;
 *  - a parsed domain (problem) prints to PDDL that parses again and prints
 *    the same (printer.h round trip);
 *  - grounding, with a memory limit of 64 MB and a 2 s deadline, either
 *    succeeds, or fails with input error, memory limit or time limit, and a
 *    message.
 */
#include <chrono>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/printer.h"

using namespace mptp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto parts = fuzz::splitParts(input, ";;;; problem", 2);
  auto domain = pddl::parseDomain(parts[0], "fuzz-domain.pddl");
  if (!domain) {
    FUZZ_CHECK(domain.status().code() == StatusCode::kInputError, "domain: " + domain.status().message());
    FUZZ_CHECK(fuzz::saysWhy(domain.status().message()), "domain rejected without a message");
    return 0;
  }
  const std::string printed = pddl::printDomain(*domain);
  auto reparsed = pddl::parseDomain(printed, "printed-domain.pddl");
  FUZZ_CHECK(reparsed.isOk(), "the printed domain does not parse: " + reparsed.status().message() + "\n" + printed);
  FUZZ_CHECK(pddl::printDomain(*reparsed) == printed, "the printed domain prints differently:\n" + printed);
  if (parts.size() < 2) return 0;
  auto problem = pddl::parseProblem(parts[1], "fuzz-problem.pddl", *domain);
  if (!problem) {
    FUZZ_CHECK(problem.status().code() == StatusCode::kInputError, "problem: " + problem.status().message());
    FUZZ_CHECK(fuzz::saysWhy(problem.status().message()), "problem rejected without a message");
    return 0;
  }
  const std::string printed_problem = pddl::printProblem(*problem);
  auto reparsed_problem = pddl::parseProblem(printed_problem, "printed-problem.pddl", *domain);
  FUZZ_CHECK(reparsed_problem.isOk(),
             "the printed problem does not parse: " + reparsed_problem.status().message() + "\n" + printed_problem);
  FUZZ_CHECK(pddl::printProblem(*reparsed_problem) == printed_problem,
             "the printed problem prints differently:\n" + printed_problem);
  pddl::GroundingOptions options;
  options.memory_limit_mb = 64;
  options.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  auto task = pddl::ground(*domain, *problem, options);
  if (!task) {
    const StatusCode c = task.status().code();
    FUZZ_CHECK(c == StatusCode::kInputError || c == StatusCode::kMemoryLimit || c == StatusCode::kTimeLimit,
               "grounding: " + task.status().message());
    FUZZ_CHECK(fuzz::saysWhy(task.status().message()), "grounding failed without a message");
    return 0;
  }
  (void)pddl::describeCounts(*task);
  return 0;
}

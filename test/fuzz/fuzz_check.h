/**
 * @file fuzz_check.h
 * @brief The fuzz targets' property check: FUZZ_CHECK(cond, what) prints
 *        what was violated and aborts, so libFuzzer records the input as a
 *        crash and replay_main fails on it. Also splitting one input into
 *        the parts a target reads.
 */
#ifndef MPTP_TEST_FUZZ_FUZZ_CHECK_H
#define MPTP_TEST_FUZZ_FUZZ_CHECK_H

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#define FUZZ_CHECK(cond, what)                                                         \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      std::fprintf(stderr, "%s:%d: fuzz property violated: %s\n", __FILE__, __LINE__, \
                   std::string(what).c_str());                                         \
      std::abort();                                                                    \
    }                                                                                  \
  } while (0)

namespace mptp {
namespace fuzz {

/// @brief The parts of `input` between the lines that are exactly
///        `separator` (a PDDL or YAML comment, so a seed file stays a
///        readable file of the format); at most `max_parts` parts, the last
///        one taking the rest.
inline std::vector<std::string> splitParts(const std::string& input, const std::string& separator,
                                           std::size_t max_parts) {
  std::vector<std::string> parts;
  const std::string sep = "\n" + separator + "\n";
  std::size_t from = 0;
  while (parts.size() + 1 < max_parts) {
    const std::size_t at = input.find(sep, from);
    if (at == std::string::npos) break;
    parts.push_back(input.substr(from, at - from + 1));
    from = at + sep.size();
  }
  parts.push_back(input.substr(from));
  return parts;
}

/// @brief A status message must say something: a non-empty message.
inline bool saysWhy(const std::string& message) { return message.find_first_not_of(" \t\n") != std::string::npos; }

}  // namespace fuzz
}  // namespace mptp

#endif  // MPTP_TEST_FUZZ_FUZZ_CHECK_H

/**
 * @file cli.h
 * @brief Argument reading for the command-line tools and benches: options
 *        with values, numbers checked with an error that names the option and
 *        what it found, and comma-separated lists.
 */
#ifndef MPTP_COMMON_CLI_H
#define MPTP_COMMON_CLI_H

#include <string>
#include <vector>

#include "mptp/common/status.h"

namespace mptp {

/// @brief "a,b,,c" -> {a, b, c} (empty items are dropped).
std::vector<std::string> splitList(const std::string& text, char separator = ',');

/// @brief The whole of `text` as a finite number; kInputError
///        "<what> expects a number, found '<text>'" otherwise.
Result<double> parseNumber(const std::string& text, const std::string& what);

/**
 * @brief Walks argv: `next()` moves to the next argument; `value()` takes the
 *        one after an option, `number()` reads it as a number (with optional
 *        bounds). Errors name the option:
 *        "--seeds needs a value", "-t expects a number > 0, found 'x'".
 */
class ArgReader {
 public:
  ArgReader(int argc, char** argv) : argc_(argc), argv_(argv) {}
  /// @brief Advances; false when no argument is left.
  bool next() { return ++i_ < argc_; }
  /// @brief The current argument.
  std::string arg() const { return argv_[i_]; }
  /// @brief The value that follows the current option.
  Result<std::string> value();
  /// @brief value() as a number > `above` (or >= it when `inclusive`). A
  ///        non-empty `expects` replaces the error's wording for a value that
  ///        is no number or out of bounds: "-t expects <expects>, found 'x'".
  Result<double> number(double above = -1e308, bool inclusive = true, const std::string& expects = "");
  /// @brief value() as a whole number >= `min`; `expects` as for number().
  Result<int> integer(int min = 0, const std::string& expects = "");

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
};

/// @brief Stores a read value in `*out` (converted), or returns its error:
///        `s = assign(args.integer(1), &runs);`
template <typename T, typename U>
Status assign(const Result<T>& r, U* out) {
  if (!r) return r.status();
  *out = static_cast<U>(*r);
  return Status::ok();
}

}  // namespace mptp

#endif  // MPTP_COMMON_CLI_H

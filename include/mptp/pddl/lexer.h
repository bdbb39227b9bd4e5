/**
 * @file lexer.h
 * @brief Tokeniser for PDDL 2.1 text: parentheses, symbols (names, :keywords,
 *        ?variables, operators) and numbers, each with file:line:column.
 */
#ifndef MPTP_PDDL_LEXER_H
#define MPTP_PDDL_LEXER_H

#include <string>
#include <vector>

#include "mptp/common/status.h"

namespace mptp {
namespace pddl {

/// @brief A position in a source file; line and column count from 1.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// @brief "file:line:column".
  std::string toString() const;
};

/// @brief One lexical token. Symbols are lower-cased (PDDL is case-insensitive).
struct Token {
  enum class Kind { kOpen, kClose, kSymbol, kNumber, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;  ///< the symbol text (lower case), or the number as written
  double number = 0.0;
  SourceLocation loc;
  /// @brief How the token is named in an error message: "'('", "symbol 'foo'", "end of file".
  std::string describe() const;
};

/// @brief Splits PDDL text into tokens; ';' starts a comment to the end of the line.
/// @return the tokens, always terminated by one kEnd token, or an input error
///         "file:line:col: unexpected character ..." for characters outside PDDL.
Result<std::vector<Token>> tokenize(const std::string& text, const std::string& file);

/// @brief Reads a whole file into a string; a notFound/inputError names the path.
Result<std::string> readTextFile(const std::string& path);

/// @brief The file name without directories ("pddl/office/domain.pddl" -> "domain.pddl").
std::string baseName(const std::string& path);

}  // namespace pddl
}  // namespace mptp

#endif  // MPTP_PDDL_LEXER_H

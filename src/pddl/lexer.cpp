#include "mptp/pddl/lexer.h"

#include "mptp/common/yaml_file.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mptp {
namespace pddl {

std::string SourceLocation::toString() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Token::describe() const {
  switch (kind) {
    case Kind::kOpen: return "'('";
    case Kind::kClose: return "')'";
    case Kind::kSymbol: return "'" + text + "'";
    case Kind::kNumber: return "number " + text;
    case Kind::kEnd: return "end of file";
  }
  return "?";
}

namespace {

bool isSymbolChar(char c) {
  if (std::isalnum(static_cast<unsigned char>(c))) return true;
  switch (c) {
    case '-': case '_': case '?': case ':': case '.': case '<': case '>':
    case '=': case '*': case '/': case '+': case '#': case '@': case '!':
      return true;
    default:
      return false;
  }
}

bool parseNumber(const std::string& s, double* out) {
  // [-]digits[.digits] or [-].digits
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  std::size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++digits; }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++digits; }
  }
  if (digits == 0 || i != s.size()) return false;
  *out = std::strtod(s.c_str(), nullptr);
  return true;
}

}  // namespace

Result<std::vector<Token>> tokenize(const std::string& text, const std::string& file) {
  std::vector<Token> tokens;
  tokens.reserve(text.size() / 3 + 1);
  int line = 1, col = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') { ++line; col = 1; ++i; continue; }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') { ++col; ++i; continue; }
    if (c == ';') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    Token t;
    t.loc = SourceLocation{file, line, col};
    if (c == '(' || c == ')') {
      t.kind = c == '(' ? Token::Kind::kOpen : Token::Kind::kClose;
      t.text = std::string(1, c);
      tokens.push_back(std::move(t));
      ++i; ++col;
      continue;
    }
    if (!isSymbolChar(c)) {
      std::string shown = std::isprint(static_cast<unsigned char>(c))
                              ? std::string("'") + c + "'"
                              : "byte 0x" + [&] { std::ostringstream o; o << std::hex << (static_cast<unsigned>(static_cast<unsigned char>(c))); return o.str(); }();
      return Status::inputError(t.loc.toString() + ": unexpected character " + shown +
                                ", expected a name, a number, '(' or ')'");
    }
    std::size_t j = i;
    while (j < n && isSymbolChar(text[j])) ++j;
    std::string word = text.substr(i, j - i);
    double value = 0;
    if (parseNumber(word, &value)) {
      if (!std::isfinite(value))
        return Status::inputError(t.loc.toString() + ": number '" + (word.size() > 40 ? word.substr(0, 40) + "..." : word) +
                                  "' (" + std::to_string(word.size()) + " characters) is beyond the range of a double");
      t.kind = Token::Kind::kNumber;
      t.number = value;
      t.text = word;
    } else {
      t.kind = Token::Kind::kSymbol;
      for (char& ch : word) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      t.text = std::move(word);
    }
    col += static_cast<int>(j - i);
    i = j;
    tokens.push_back(std::move(t));
  }
  Token end;
  end.kind = Token::Kind::kEnd;
  end.loc = SourceLocation{file, line, col};
  tokens.push_back(std::move(end));
  return tokens;
}

Result<std::string> readTextFile(const std::string& path) {
  const Status file = checkRegularFile(path, "file");
  if (!file.isOk()) {
    if (file.code() == StatusCode::kNotFound) return Status::notFound("cannot open file '" + path + "'");
    return file;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::notFound("cannot open file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Status::inputError("error reading file '" + path + "'");
  return ss.str();
}

std::string baseName(const std::string& path) {
  const auto pos = path.find_last_of('/');
  return pos == std::string::npos ? path : path.substr(pos + 1);
}

}  // namespace pddl
}  // namespace mptp

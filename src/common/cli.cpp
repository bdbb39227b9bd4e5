#include "mptp/common/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mptp {

std::vector<std::string> splitList(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, separator);)
    if (!item.empty()) out.push_back(item);
  return out;
}

Result<double> parseNumber(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    return Status::inputError(what + " expects a number, found '" + text + "'");
  return v;
}

Result<std::string> ArgReader::value() {
  const std::string option = arg();
  if (i_ + 1 >= argc_) return Status::inputError(option + " needs a value");
  return std::string(argv_[++i_]);
}

Result<double> ArgReader::number(double above, bool inclusive, const std::string& expects) {
  const std::string option = arg();
  auto v = value();
  if (!v) return v.status();
  auto x = parseNumber(*v, option);
  if (x && (inclusive ? *x >= above : *x > above)) return *x;
  std::ostringstream os;
  os << option << " expects ";
  if (!expects.empty()) os << expects;
  else if (!x) os << "a number";
  else os << "a number " << (inclusive ? ">= " : "> ") << above;
  os << ", found '" << *v << "'";
  return Status::inputError(os.str());
}

Result<int> ArgReader::integer(int min, const std::string& expects) {
  const std::string option = arg();
  auto v = value();
  if (!v) return v.status();
  auto x = parseNumber(*v, option);
  if (!x || *x != std::floor(*x) || *x < min || *x > 2147483647.0)
    return Status::inputError(option + " expects " +
                              (expects.empty() ? "a whole number >= " + std::to_string(min) : expects) +
                              ", found '" + *v + "'");
  return static_cast<int>(*x);
}

}  // namespace mptp

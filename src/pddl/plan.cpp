#include "mptp/pddl/plan.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mptp {
namespace pddl {

std::string PlanStep::actionString() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

namespace {

/// The fewest decimals >= `decimals` with which `v` reads back to within the
/// tolerance of printPlanNumber.
std::string fewestDecimals(double v, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  if (!std::isfinite(v)) return buf;
  // Rounding noise of sums of times, well inside the validator's duration
  // tolerance (1e-6).
  const double tolerance = std::min(1e-7, 1e-9 * std::max(1.0, std::fabs(v)));
  for (int d = decimals; d <= 17 && std::fabs(std::strtod(buf, nullptr) - v) > tolerance; ++d) {
    std::snprintf(buf, sizeof(buf), "%.*f", d + 1, v);
  }
  return buf;
}

}  // namespace

std::string printPlanNumber(double v, int decimals) {
  // The number read back from the text may need fewer decimals than `v`
  // (20.777777777777779 needs 8 at its tolerance, 20.77777778 only 7 at its
  // own): print that shorter form, until the text is the one its own value
  // prints as. So printing a plan read back from a printed plan gives the
  // same text. The decimals only ever decrease, so this ends.
  // A shorter form is taken only while it stays within twice the tolerance
  // of `v` itself.
  std::string text = fewestDecimals(v, decimals);
  const double bound = 2.0 * std::min(1e-7, 1e-9 * std::max(1.0, std::fabs(v)));
  for (std::string shorter; std::isfinite(v); text = shorter) {
    shorter = fewestDecimals(std::strtod(text.c_str(), nullptr), decimals);
    if (shorter.size() >= text.size() || std::fabs(std::strtod(shorter.c_str(), nullptr) - v) > bound) break;
  }
  return text;
}

std::string PlanStep::toString() const {
  std::string s = printPlanNumber(time) + ": " + actionString();
  if (has_duration) s += " [" + printPlanNumber(duration) + "]";
  return s;
}

std::string printPlan(const Plan& plan) {
  std::string out;
  for (const auto& s : plan.steps) out += s.toString() + "\n";
  return out;
}

namespace {

class LineParser {
 public:
  LineParser(const std::string& line, const std::string& file, int lineno)
      : s_(line), file_(file), line_(lineno) {}

  Status parse(PlanStep* step) {
    skipSpace();
    step->loc = loc();
    double t = 0;
    if (!number(&t)) return error("a start time such as 0.000");
    step->time = t;
    skipSpace();
    if (!consume(':')) return error("':' after the start time");
    skipSpace();
    if (!consume('(')) return error("'(' to begin the action");
    skipSpace();
    if (!name(&step->action)) return error("an action name");
    for (;;) {
      skipSpace();
      if (consume(')')) break;
      std::string arg;
      if (!name(&arg)) return error("an object name or ')'");
      step->args.push_back(arg);
    }
    skipSpace();
    if (consume('[')) {
      skipSpace();
      double d = 0;
      if (!number(&d)) return error("a duration");
      skipSpace();
      if (!consume(']')) return error("']' after the duration");
      step->has_duration = true;
      step->duration = d;
    }
    skipSpace();
    if (i_ < s_.size()) return error("end of line");
    return Status::ok();
  }

 private:
  const std::string& s_;
  const std::string& file_;
  int line_;
  std::size_t i_ = 0;

  SourceLocation loc() const { return SourceLocation{file_, line_, static_cast<int>(i_) + 1}; }
  Status error(const std::string& expected) const {
    std::string found = i_ < s_.size() ? "'" + std::string(1, s_[i_]) + "'" : "end of line";
    return Status::inputError(loc().toString() + ": expected " + expected + ", found " + found);
  }
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool consume(char c) {
    if (i_ < s_.size() && s_[i_] == c) { ++i_; return true; }
    return false;
  }
  bool number(double* out) {
    std::size_t j = i_;
    if (j < s_.size() && (s_[j] == '-' || s_[j] == '+')) ++j;
    std::size_t digits = 0;
    while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) { ++j; ++digits; }
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) { ++j; ++digits; }
    }
    if (digits == 0) return false;
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '-' || s_[k] == '+')) ++k;
      std::size_t ed = 0;
      while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) { ++k; ++ed; }
      if (ed) j = k;
    }
    const double v = std::strtod(s_.substr(i_, j - i_).c_str(), nullptr);
    // Beyond a double (1e999): no time or duration, and it would print as
    // "inf", which reads back as nothing.
    if (!std::isfinite(v)) return false;
    *out = v;
    i_ = j;
    return true;
  }
  bool name(std::string* out) {
    std::size_t j = i_;
    while (j < s_.size()) {
      const char c = s_[j];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ++j;
      else break;
    }
    if (j == i_) return false;
    out->clear();
    for (std::size_t k = i_; k < j; ++k) out->push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(s_[k]))));
    i_ = j;
    return true;
  }
};

}  // namespace

Result<Plan> parsePlan(const std::string& text, const std::string& file) {
  Plan plan;
  std::size_t pos = 0;
  int lineno = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    ++lineno;
    pos = end + 1;
    const auto semi = line.find(';');
    if (semi != std::string::npos) line.erase(semi);
    bool blank = true;
    for (char c : line) if (!std::isspace(static_cast<unsigned char>(c))) { blank = false; break; }
    if (!blank) {
      PlanStep step;
      LineParser lp(line, file, lineno);
      Status s = lp.parse(&step);
      if (!s) return s;
      plan.steps.push_back(std::move(step));
    }
    if (end == text.size()) break;
  }
  return plan;
}

Result<Plan> loadPlan(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.status();
  return parsePlan(*text, path);
}

}  // namespace pddl
}  // namespace mptp

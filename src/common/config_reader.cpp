#include "mptp/common/config_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace mptp {

namespace {

std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string joinList(const std::vector<std::string>& items) {
  std::string list;
  for (const auto& s : items) list += (list.empty() ? "" : ", ") + s;
  return list;
}

/// Whole-string decimal integer (strtoll: optional sign, no trailing text).
bool parseSigned(const std::string& s, long long* v, bool* out_of_range) {
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  *v = std::strtoll(begin, &end, 10);
  *out_of_range = errno == ERANGE;
  return end != begin && *end == '\0';
}

bool parseUnsigned(const std::string& s, unsigned long long* v, bool* out_of_range) {
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  *v = std::strtoull(begin, &end, 10);
  *out_of_range = errno == ERANGE;
  return end != begin && *end == '\0';
}

bool negativeText(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  return first != std::string::npos && s[first] == '-';
}

}  // namespace

// ---------------------------------------------------------------------------
// Range
// ---------------------------------------------------------------------------

Range Range::from(double lo, bool open) const {
  Range r = *this;
  r.lo_ = lo;
  r.lo_open_ = open;
  return r;
}

Range Range::to(double hi, bool open) const {
  Range r = *this;
  r.hi_ = hi;
  r.hi_open_ = open;
  return r;
}

Range Range::as(std::string text) const {
  Range r = *this;
  r.text_ = std::move(text);
  return r;
}

bool Range::contains(double v) const {
  if (lo_ && !(lo_open_ ? v > *lo_ : v >= *lo_)) return false;
  if (hi_ && !(hi_open_ ? v < *hi_ : v <= *hi_)) return false;
  return !std::isnan(v);
}

std::string Range::describe() const {
  if (!text_.empty()) return text_;
  if (lo_ && hi_) {
    return std::string("in ") + (lo_open_ ? "(" : "[") + formatNumber(*lo_) + ", " +
           formatNumber(*hi_) + (hi_open_ ? ")" : "]");
  }
  if (lo_) return (lo_open_ ? "> " : ">= ") + formatNumber(*lo_);
  if (hi_) return (hi_open_ ? "< " : "<= ") + formatNumber(*hi_);
  return "a number";
}

// ---------------------------------------------------------------------------
// ConfigReader
// ---------------------------------------------------------------------------

ConfigReader::ConfigReader(std::string source, bool positions)
    : source_(std::move(source)), positions_(positions) {}

void ConfigReader::fail(const YAML::Node& at, const std::string& key, const std::string& why) {
  if (!ok()) return;
  std::string m = where(at) + ": ";
  if (!key.empty()) m += "key '" + key + "': ";
  status_ = Status::inputError(m + why);
}

std::string ConfigReader::where(const YAML::Node& n) const {
  if (!positions_ || !n.IsDefined()) return source_;
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return source_;
  return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string ConfigReader::join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string ConfigReader::index(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

std::string ConfigReader::describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

bool ConfigReader::absent(const YAML::Node& n) { return !n.IsDefined() || n.IsNull(); }

std::optional<double> ConfigReader::number(const YAML::Node& n, const std::string& key) {
  double v = 0.0;
  if (!n.IsDefined() || !n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    fail(n, key, "expected a number, found " + describe(n));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    fail(n, key, "expected a finite number, found " + describe(n));
    return std::nullopt;
  }
  return v;
}

std::optional<double> ConfigReader::number(const YAML::Node& n, const std::string& key,
                                           const Range& range) {
  const auto v = number(n, key);
  if (!v) return std::nullopt;
  if (!range.contains(*v)) {
    fail(n, key, "must be " + range.describe() + ", found " + describe(n));
    return std::nullopt;
  }
  return v;
}

std::optional<long long> ConfigReader::integer(const YAML::Node& n, const std::string& key,
                                               long long min, long long max) {
  long long v = 0;
  bool out_of_range = false;
  if (!n.IsDefined() || !n.IsScalar() || !parseSigned(n.Scalar(), &v, &out_of_range)) {
    fail(n, key, "expected an integer, found " + describe(n));
    return std::nullopt;
  }
  if (v < min || (out_of_range && v < 0)) {
    fail(n, key, "must be >= " + std::to_string(min) + ", found " + describe(n));
    return std::nullopt;
  }
  if (v > max || (out_of_range && v > 0)) {
    fail(n, key, "must be <= " + std::to_string(max) + ", found " + describe(n));
    return std::nullopt;
  }
  return v;
}

std::optional<unsigned long long> ConfigReader::unsignedInteger(const YAML::Node& n,
                                                                const std::string& key,
                                                                unsigned long long min,
                                                                unsigned long long max) {
  if (!n.IsDefined() || !n.IsScalar()) {
    fail(n, key, "expected an integer, found " + describe(n));
    return std::nullopt;
  }
  const std::string& s = n.Scalar();
  bool out_of_range = false;
  unsigned long long v = 0;
  if (negativeText(s)) {
    long long negative = 0;
    if (!parseSigned(s, &negative, &out_of_range)) {
      fail(n, key, "expected an integer, found " + describe(n));
      return std::nullopt;
    }
    if (negative != 0 || out_of_range) {
      fail(n, key, "must be >= " + std::to_string(min) + ", found " + describe(n));
      return std::nullopt;
    }
    out_of_range = false;  // "-0" is 0
  } else if (!parseUnsigned(s, &v, &out_of_range)) {
    fail(n, key, "expected an integer, found " + describe(n));
    return std::nullopt;
  }
  if (v < min) {
    fail(n, key, "must be >= " + std::to_string(min) + ", found " + describe(n));
    return std::nullopt;
  }
  if (v > max || out_of_range) {
    fail(n, key, "must be <= " + std::to_string(max) + ", found " + describe(n));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> ConfigReader::boolean(const YAML::Node& n, const std::string& key) {
  bool v = false;
  if (!n.IsDefined() || !n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(n, key, "expected true or false, found " + describe(n));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> ConfigReader::text(const YAML::Node& n, const std::string& key) {
  if (!n.IsDefined() || !n.IsScalar()) {
    fail(n, key, "expected a string, found " + describe(n));
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::vector<double>> ConfigReader::numbers(const YAML::Node& n,
                                                         const std::string& key,
                                                         std::size_t count) {
  if (!n.IsDefined() || !n.IsSequence()) {
    const std::string what = count == 0 ? "numbers" : std::to_string(count) + " numbers";
    fail(n, key, "expected a list of " + what + ", found " + describe(n));
    return std::nullopt;
  }
  if (count != 0 && n.size() != count) {
    fail(n, key,
         "expected " + std::to_string(count) + " numbers, found " + std::to_string(n.size()));
    return std::nullopt;
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto x = number(n[i], index(key, i));
    if (!x) return std::nullopt;
    v.push_back(*x);
  }
  return v;
}

bool ConfigReader::expectMap(const YAML::Node& n, const std::string& key) {
  if (n.IsDefined() && n.IsMap()) return true;
  fail(n, key, "expected a map, found " + describe(n));
  return false;
}

bool ConfigReader::expectList(const YAML::Node& n, const std::string& key) {
  if (n.IsDefined() && n.IsSequence()) return true;
  fail(n, key, "expected a list, found " + describe(n));
  return false;
}

YAML::Node ConfigReader::child(const YAML::Node& parent, const std::string& prefix,
                               const std::string& name, bool required) {
  // (No assignment to a YAML::Node here: assigning an absent key's node throws,
  // and assigning to a node that refers into a tree rewrites the tree.)
  if (!absent(parent) && !expectMap(parent, prefix)) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node n = absent(parent) ? YAML::Node(YAML::NodeType::Undefined) : parent[name];
  if (absent(n)) {
    if (required) fail(parent, join(prefix, name), "missing (required)");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return n;
}

bool ConfigReader::checkKeys(const YAML::Node& map, const std::string& prefix,
                             const std::vector<std::string>& allowed) {
  if (absent(map)) return true;
  if (!expectMap(map, prefix)) return false;
  for (const auto& entry : map) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : describe(entry.first);
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      fail(entry.first, join(prefix, key),
           "unknown key (expected one of: " + joinList(allowed) + ")");
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------
// ConfigTable
// ---------------------------------------------------------------------------

ConfigTable& ConfigTable::add(std::string key, ReadFn read) {
  Entry e;
  e.key = std::move(key);
  e.read = std::move(read);
  entries_.push_back(std::move(e));
  return *this;
}

ConfigTable& ConfigTable::number(std::string key, double* out, Range range) {
  return add(std::move(key),
             [out, range](ConfigReader& r, const YAML::Node& n, const std::string& k) {
               if (auto v = r.number(n, k, range)) *out = *v;
             });
}

ConfigTable& ConfigTable::number(std::string key, std::optional<double>* out, Range range) {
  return add(std::move(key),
             [out, range](ConfigReader& r, const YAML::Node& n, const std::string& k) {
               if (auto v = r.number(n, k, range)) *out = *v;
             });
}

ConfigTable& ConfigTable::boolean(std::string key, bool* out) {
  return add(std::move(key), [out](ConfigReader& r, const YAML::Node& n, const std::string& k) {
    if (auto v = r.boolean(n, k)) *out = *v;
  });
}

ConfigTable& ConfigTable::text(std::string key, std::string* out) {
  return add(std::move(key), [out](ConfigReader& r, const YAML::Node& n, const std::string& k) {
    if (auto v = r.text(n, k)) *out = *v;
  });
}

ConfigTable& ConfigTable::text(std::string key, std::function<Status(const std::string&)> set) {
  return add(std::move(key), [set](ConfigReader& r, const YAML::Node& n, const std::string& k) {
    const auto v = r.text(n, k);
    if (!v) return;
    const Status s = set(*v);
    if (!s) r.fail(n, k, s.message());
  });
}

ConfigTable& ConfigTable::section(std::string key, ConfigTable sub) {
  auto shared = std::make_shared<const ConfigTable>(std::move(sub));
  add(std::move(key), [shared](ConfigReader& r, const YAML::Node& n, const std::string& k) {
    shared->read(r, n, k);
  });
  entries_.back().section = shared;
  return *this;
}

ConfigTable& ConfigTable::custom(std::string key, ReadFn read) {
  return add(std::move(key), std::move(read));
}

ConfigTable& ConfigTable::accept(std::string key) {
  return add(std::move(key), [](ConfigReader&, const YAML::Node&, const std::string&) {});
}

ConfigTable& ConfigTable::required() {
  if (!entries_.empty()) entries_.back().required = true;
  return *this;
}

std::vector<std::string> ConfigTable::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries_) k.push_back(e.key);
  return k;
}

const ConfigTable::Entry* ConfigTable::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

void ConfigTable::read(ConfigReader& r, const YAML::Node& map, const std::string& prefix) const {
  if (ConfigReader::absent(map)) {
    for (const auto& e : entries_)
      if (e.required) r.fail(map, ConfigReader::join(prefix, e.key), "missing (required)");
    return;
  }
  if (!r.checkKeys(map, prefix, keys())) return;
  for (const auto& e : entries_) {
    const YAML::Node n = map[e.key];
    const std::string key = ConfigReader::join(prefix, e.key);
    if (ConfigReader::absent(n)) {
      if (e.required) r.fail(map, key, "missing (required)");
      continue;
    }
    e.read(r, n, key);
  }
}

Status ConfigTable::set(const std::string& dotted_key, const std::string& value_text) const {
  ConfigReader r("--set " + dotted_key + "=" + value_text, false);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    r.fail(value, dotted_key, "cannot parse the value as YAML: " + e.msg);
    return r.status();
  }
  setAt(r, "", dotted_key, value);
  return r.status();
}

void ConfigTable::setAt(ConfigReader& r, const std::string& prefix, const std::string& rest,
                        const YAML::Node& value) const {
  const auto dot = rest.find('.');
  const std::string head = rest.substr(0, dot);
  const std::string key = ConfigReader::join(prefix, head);
  const Entry* e = find(head);
  if (e == nullptr) {
    r.fail(value, ConfigReader::join(prefix, rest),
           "unknown key (expected one of: " + joinList(keys()) + ")");
    return;
  }
  if (dot == std::string::npos) {
    e->read(r, value, key);
    return;
  }
  if (!e->section) {
    r.fail(value, ConfigReader::join(prefix, rest), "'" + key + "' is not a section");
    return;
  }
  e->section->setAt(r, key, rest.substr(dot + 1), value);
}

}  // namespace mptp

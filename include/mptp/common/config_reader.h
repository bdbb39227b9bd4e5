/**
 * @file config_reader.h
 * @brief The one reader of configuration YAML (issue 15, "types instead of
 *        strings"): typed values from YAML nodes, and declarative key tables
 *        that fill an options struct from a YAML map or from `--set KEY=VALUE`
 *        overrides with the same converters.
 *
 * Every error says what, where and why:
 *   "<source>:<line>:<col>: key '<dotted.key>': <why>"
 * (no position when the node has none, no key part when there is no key).
 * A ConfigReader keeps the first error and never throws; its typed getters
 * return std::nullopt for a value they rejected.
 *
 * Conventions shared by every options file:
 *  - numbers are finite YAML numbers (".inf" and ".nan" are rejected);
 *  - integers are decimal integer literals ("3", "-2"; not "3.0", "0x10");
 *  - booleans are YAML booleans (true/false, yes/no, on/off);
 *  - a key whose value is null (`key:` or `key: ~`) counts as absent;
 *  - in a ConfigTable, unknown keys are errors that list the known keys, and
 *    absent keys keep the destination's default.
 */
#ifndef MPTP_COMMON_CONFIG_READER_H
#define MPTP_COMMON_CONFIG_READER_H

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/common/yaml_file.h"

namespace mptp {

/**
 * @brief An accepted interval of numbers, e.g. Range::above(0) (> 0),
 *        Range::atLeast(0).atMost(1) ([0, 1]). In messages it reads as
 *        "> 0", ">= 0", "<= 1" or "in (0, 1]", or as the text given to as().
 */
class Range {
 public:
  /// @brief Every finite number.
  static Range any() { return Range(); }
  /// @brief Numbers > lo.
  static Range above(double lo) { return Range().from(lo, true); }
  /// @brief Numbers >= lo.
  static Range atLeast(double lo) { return Range().from(lo, false); }

  /// @brief This range, also < hi.
  Range below(double hi) const { return to(hi, true); }
  /// @brief This range, also <= hi.
  Range atMost(double hi) const { return to(hi, false); }
  /// @brief This range, described in messages as `text` (e.g. "in (0, pi) rad").
  Range as(std::string text) const;

  bool contains(double v) const;
  /// @brief "> 0", ">= 0", "in (0, 1]", ... (what follows "must be").
  std::string describe() const;

 private:
  Range from(double lo, bool open) const;
  Range to(double hi, bool open) const;

  std::optional<double> lo_, hi_;
  bool lo_open_ = false, hi_open_ = false;
  std::string text_;
};

/// @brief Reads typed values from YAML nodes of one source (a file, or a
///        `--set` override) and keeps the first error.
class ConfigReader {
 public:
  /// @param source names the input in messages (a path, "--set k=v", ...)
  /// @param positions whether messages carry the nodes' line:column (off for
  ///        values that were not read from `source` itself, e.g. `--set` text)
  explicit ConfigReader(std::string source, bool positions = true);

  bool ok() const { return status_.isOk(); }
  /// @brief Ok, or the first error (kInputError).
  const Status& status() const { return status_; }
  const std::string& source() const { return source_; }

  /// @brief Records "<where(at)>: key '<key>': <why>" unless an error is
  ///        already recorded (no key part if `key` is empty).
  void fail(const YAML::Node& at, const std::string& key, const std::string& why);
  /// @brief "<source>:<line>:<col>", or "<source>" if `n` has no position.
  std::string where(const YAML::Node& n) const;

  /// @brief "prefix.key", or "key" if the prefix is empty.
  static std::string join(const std::string& prefix, const std::string& key);
  /// @brief "key[i]".
  static std::string index(const std::string& key, std::size_t i);
  /// @brief How a node reads in messages: "'3'", "a list", "a map", "nothing".
  static std::string describe(const YAML::Node& n);
  /// @brief True if `n` is absent or null (then it counts as not given).
  static bool absent(const YAML::Node& n);

  /// @brief A finite number.
  std::optional<double> number(const YAML::Node& n, const std::string& key);
  /// @brief A finite number in `range` ("must be > 0, found '-1'").
  std::optional<double> number(const YAML::Node& n, const std::string& key, const Range& range);
  /// @brief A decimal integer in [min, max].
  std::optional<long long> integer(const YAML::Node& n, const std::string& key,
                                   long long min = std::numeric_limits<long long>::min(),
                                   long long max = std::numeric_limits<long long>::max());
  /// @brief A non-negative decimal integer in [min, max] (64-bit seeds).
  std::optional<unsigned long long> unsignedInteger(
      const YAML::Node& n, const std::string& key, unsigned long long min = 0,
      unsigned long long max = std::numeric_limits<unsigned long long>::max());
  /// @brief A YAML boolean.
  std::optional<bool> boolean(const YAML::Node& n, const std::string& key);
  /// @brief A scalar's text.
  std::optional<std::string> text(const YAML::Node& n, const std::string& key);
  /// @brief A list of finite numbers (elements named "key[i]"); `count` 0: any length.
  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& key,
                                             std::size_t count);

  /// @brief True if `n` is a map; otherwise fails "expected a map, found ...".
  bool expectMap(const YAML::Node& n, const std::string& key);
  /// @brief True if `n` is a list; otherwise fails "expected a list, found ...".
  bool expectList(const YAML::Node& n, const std::string& key);

  /**
   * @brief The child `name` of the map `parent` (whose dotted key is `prefix`).
   *        Absent or null: an undefined node, and if `required` the error
   *        "key '<prefix.name>': missing (required)" at the parent. A parent
   *        that is not a map fails "expected a map".
   */
  YAML::Node child(const YAML::Node& parent, const std::string& prefix, const std::string& name,
                   bool required);

  /// @brief Fails at the first key of `map` not in `allowed`:
  ///        "key '<prefix.key>': unknown key (expected one of: a, b)".
  bool checkKeys(const YAML::Node& map, const std::string& prefix,
                 const std::vector<std::string>& allowed);

 private:
  std::string source_;
  bool positions_;
  Status status_;
};

/**
 * @brief A declarative table of the keys of one YAML map: each key has a typed
 *        destination (and a Range, a minimum, or a converter), sections nest.
 *
 *   ConfigTable t;
 *   t.number("time_step", &o.time_step, Range::above(0))
 *       .section("drive", ConfigTable().number("max_linear_speed", &o.drive.max_linear_speed));
 *   t.read(reader, root);                  // from YAML
 *   Status s = t.set("drive.max_linear_speed", "0.3");   // from --set
 *
 * The table holds pointers to the destinations: they must outlive it.
 */
class ConfigTable {
 public:
  /// @brief Reads the value `n` of the key whose dotted name is `key`.
  using ReadFn = std::function<void(ConfigReader& r, const YAML::Node& n, const std::string& key)>;

  ConfigTable& number(std::string key, double* out, Range range = Range::any());
  /// @brief A number that stays unset when the key is absent.
  ConfigTable& number(std::string key, std::optional<double>* out, Range range = Range::any());
  /// @brief An integer >= min that fits `Int` (e.g. int, long, std::uint64_t).
  template <class Int>
  ConfigTable& integer(std::string key, Int* out,
                       long long min = std::numeric_limits<long long>::min());
  ConfigTable& boolean(std::string key, bool* out);
  ConfigTable& text(std::string key, std::string* out);
  /// @brief A scalar handed to `set` as text (enums, "auto", ...); a non-ok
  ///        Status is reported with its message as the reason.
  ConfigTable& text(std::string key, std::function<Status(const std::string&)> set);
  /// @brief A nested map read by `sub` (its keys are "key.<sub key>").
  ConfigTable& section(std::string key, ConfigTable sub);
  /// @brief Any other reader of the value (e.g. a number or the word "auto").
  ConfigTable& custom(std::string key, ReadFn read);
  /// @brief A known key this table does not read (another reader validates it).
  ConfigTable& accept(std::string key);
  /// @brief Marks the key added last as required.
  ConfigTable& required();

  /// @brief The keys, in the order they were added.
  std::vector<std::string> keys() const;

  /**
   * @brief Reads `map` (dotted name `prefix`): unknown keys are errors listing
   *        the known keys, absent keys keep their defaults, absent required
   *        keys are errors. A null `map` reads as an empty one.
   */
  void read(ConfigReader& r, const YAML::Node& map, const std::string& prefix = "") const;

  /**
   * @brief Applies one `--set dotted_key=value_text` override: the text is
   *        parsed as YAML and converted as if it stood in the file. Errors are
   *        "--set <key>=<text>: key '<key>': <why>" (kInputError).
   */
  Status set(const std::string& dotted_key, const std::string& value_text) const;

 private:
  struct Entry {
    std::string key;
    ReadFn read;
    std::shared_ptr<const ConfigTable> section;  ///< set for sections
    bool required = false;
  };
  ConfigTable& add(std::string key, ReadFn read);
  const Entry* find(const std::string& key) const;
  void setAt(ConfigReader& r, const std::string& prefix, const std::string& rest,
             const YAML::Node& value) const;

  std::vector<Entry> entries_;
};

template <class Int>
ConfigTable& ConfigTable::integer(std::string key, Int* out, long long min) {
  static_assert(std::is_integral<Int>::value && !std::is_same<Int, bool>::value,
                "ConfigTable::integer needs an integer type");
  return custom(
      std::move(key), [out, min](ConfigReader& r, const YAML::Node& n, const std::string& k) {
        if constexpr (std::is_unsigned<Int>::value) {
          const unsigned long long lo = min > 0 ? static_cast<unsigned long long>(min) : 0ULL;
          if (auto v = r.unsignedInteger(n, k, lo, std::numeric_limits<Int>::max()))
            *out = static_cast<Int>(*v);
        } else {
          const long long lo = std::max<long long>(min, std::numeric_limits<Int>::min());
          if (auto v = r.integer(n, k, lo, std::numeric_limits<Int>::max()))
            *out = static_cast<Int>(*v);
        }
      });
}

}  // namespace mptp

#endif  // MPTP_COMMON_CONFIG_READER_H

// Tests of the shared configuration reader (common/config_reader.h): typed
// values, the "<source>:<line>:<col>: key '<key>': <why>" messages, key tables
// read from YAML and from --set overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "mptp/common/config_reader.h"

namespace mptp {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Range, ContainsAndDescribe) {
  EXPECT_TRUE(Range::any().contains(-1e300));
  EXPECT_FALSE(Range::above(0).contains(0.0));
  EXPECT_TRUE(Range::atLeast(0).contains(0.0));
  EXPECT_FALSE(Range::atLeast(0).contains(std::nan("")));
  EXPECT_TRUE(Range::above(0).atMost(1).contains(1.0));
  EXPECT_FALSE(Range::above(0).below(1).contains(1.0));
  EXPECT_EQ(Range::above(0).describe(), "> 0");
  EXPECT_EQ(Range::atLeast(0.5).describe(), ">= 0.5");
  EXPECT_EQ(Range::above(0).atMost(1).describe(), "in (0, 1]");
  EXPECT_EQ(Range::atLeast(0).below(2).as("in [0, 2) s").describe(), "in [0, 2) s");
}

TEST(ConfigReader, TypedValuesAndMessages) {
  const YAML::Node root = YAML::Load("a: 1.5\nb: wide\nc: 3\nd: 3.0\ne: yes\nf: [1, 2]\ng: .inf\n");
  ConfigReader r("x.yaml");
  EXPECT_EQ(r.number(root["a"], "a"), 1.5);
  EXPECT_EQ(r.integer(root["c"], "c"), 3);
  EXPECT_EQ(r.boolean(root["e"], "e"), true);
  EXPECT_EQ(r.text(root["b"], "b"), std::string("wide"));
  EXPECT_EQ(r.numbers(root["f"], "f", 2)->size(), 2u);
  EXPECT_TRUE(r.ok());

  ConfigReader bad_number("x.yaml");
  EXPECT_FALSE(bad_number.number(root["b"], "b"));
  EXPECT_EQ(bad_number.status().code(), StatusCode::kInputError);
  EXPECT_EQ(bad_number.status().message(), "x.yaml:2:4: key 'b': expected a number, found 'wide'");

  ConfigReader not_finite("x.yaml");
  EXPECT_FALSE(not_finite.number(root["g"], "g"));
  EXPECT_TRUE(contains(not_finite.status().message(), "expected a finite number"))
      << not_finite.status().message();

  ConfigReader not_integer("x.yaml");
  EXPECT_FALSE(not_integer.integer(root["d"], "d"));
  EXPECT_TRUE(
      contains(not_integer.status().message(), "key 'd': expected an integer, found '3.0'"));

  ConfigReader range("x.yaml");
  EXPECT_FALSE(range.number(root["a"], "a", Range::above(2)));
  EXPECT_TRUE(contains(range.status().message(), "key 'a': must be > 2, found '1.5'"))
      << range.status().message();

  ConfigReader count("x.yaml");
  EXPECT_FALSE(count.numbers(root["f"], "f", 3));
  EXPECT_TRUE(contains(count.status().message(), "expected 3 numbers, found 2"));

  ConfigReader list("x.yaml");
  EXPECT_FALSE(list.text(root["f"], "f"));
  EXPECT_TRUE(contains(list.status().message(), "expected a string, found a list"));
}

TEST(ConfigReader, KeepsTheFirstErrorAndChildren) {
  const YAML::Node root = YAML::Load("m: {p: 1}\nn: ~\n");
  ConfigReader r("y.yaml");
  EXPECT_FALSE(r.child(root, "", "n", false));  // null counts as absent
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.child(root["m"], "m", "q", true));
  EXPECT_FALSE(r.child(root, "", "z", true));
  EXPECT_EQ(r.status().message(), "y.yaml:1:4: key 'm.q': missing (required)");
  EXPECT_FALSE(r.checkKeys(root["m"], "m", {"a", "b"}));
  EXPECT_EQ(r.status().message(), "y.yaml:1:4: key 'm.q': missing (required)");  // still the first

  ConfigReader keys("y.yaml");
  EXPECT_FALSE(keys.checkKeys(root["m"], "m", {"a", "b"}));
  EXPECT_EQ(keys.status().message(), "y.yaml:1:5: key 'm.p': unknown key (expected one of: a, b)");
}

TEST(ConfigReader, UnsignedIntegers) {
  const YAML::Node root =
      YAML::Load("big: 18446744073709551615\nneg: -1\nover: 18446744073709551616\n");
  ConfigReader r("s.yaml");
  EXPECT_EQ(r.unsignedInteger(root["big"], "big"), 18446744073709551615ULL);
  EXPECT_TRUE(r.ok());
  ConfigReader neg("s.yaml");
  EXPECT_FALSE(neg.unsignedInteger(root["neg"], "neg"));
  EXPECT_TRUE(contains(neg.status().message(), "must be >= 0, found '-1'"))
      << neg.status().message();
  ConfigReader over("s.yaml");
  EXPECT_FALSE(over.unsignedInteger(root["over"], "over"));
  EXPECT_TRUE(contains(over.status().message(), "must be <=")) << over.status().message();
}

struct Options {
  double speed = 0.5;
  std::optional<double> limit;
  int count = 2;
  std::uint32_t seed = 1;
  bool fast = false;
  std::string mode = "a";
  double inner = 1.0;
};

ConfigTable table(Options* o) {
  ConfigTable t;
  t.number("speed", &o->speed, Range::above(0))
      .number("limit", &o->limit)
      .integer("count", &o->count, 1)
      .integer("seed", &o->seed, 0)
      .boolean("fast", &o->fast)
      .text("mode",
            [o](const std::string& v) {
              if (v != "a" && v != "b")
                return Status::inputError("expected a or b, found '" + v + "'");
              o->mode = v;
              return Status::ok();
            })
      .section("sub", ConfigTable().number("inner", &o->inner).required());
  return t;
}

TEST(ConfigTable, ReadsKnownKeysAndKeepsDefaults) {
  Options o;
  ConfigReader r("t.yaml");
  table(&o).read(r, YAML::Load("speed: 2\nfast: true\nmode: b\nsub: {inner: 4}\nlimit: ~\n"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(o.speed, 2.0);
  EXPECT_TRUE(o.fast);
  EXPECT_EQ(o.mode, "b");
  EXPECT_EQ(o.inner, 4.0);
  EXPECT_FALSE(o.limit.has_value());
  EXPECT_EQ(o.count, 2);  // absent: default

  Options defaults;
  ConfigReader empty("t.yaml");
  table(&defaults).read(empty, YAML::Load(""));
  EXPECT_TRUE(empty.ok());
}

TEST(ConfigTable, ErrorsNameTheDottedKey) {
  auto error = [](const std::string& yaml) {
    Options o;
    ConfigReader r("t.yaml");
    table(&o).read(r, YAML::Load(yaml));
    return r.status().message();
  };
  EXPECT_EQ(error("sped: 1\n"),
            "t.yaml:1:1: key 'sped': unknown key (expected one of: speed, limit, count, seed, "
            "fast, mode, sub)");
  EXPECT_EQ(error("sub: {inner: x}\n"),
            "t.yaml:1:14: key 'sub.inner': expected a number, found 'x'");
  EXPECT_EQ(error("sub: {}\n"), "t.yaml:1:6: key 'sub.inner': missing (required)");
  EXPECT_EQ(error("sub: 3\n"), "t.yaml:1:6: key 'sub': expected a map, found '3'");
  EXPECT_EQ(error("mode: c\n"), "t.yaml:1:7: key 'mode': expected a or b, found 'c'");
  EXPECT_EQ(error("count: 0\n"), "t.yaml:1:8: key 'count': must be >= 1, found '0'");
  EXPECT_EQ(error("seed: 4294967296\n"),
            "t.yaml:1:7: key 'seed': must be <= 4294967295, found '4294967296'");
  EXPECT_EQ(error("[1]\n"), "t.yaml:1:1: expected a map, found a list");
}

TEST(ConfigTable, SetOverridesUseTheSameConverters) {
  Options o;
  const ConfigTable t = table(&o);
  EXPECT_TRUE(t.set("sub.inner", "2.5").isOk());
  EXPECT_EQ(o.inner, 2.5);
  EXPECT_TRUE(t.set("limit", "3").isOk());
  EXPECT_EQ(o.limit, 3.0);
  EXPECT_TRUE(t.set("fast", "true").isOk());
  EXPECT_TRUE(o.fast);
  const Status bad = t.set("speed", "-1");
  EXPECT_EQ(bad.code(), StatusCode::kInputError);
  EXPECT_EQ(bad.message(), "--set speed=-1: key 'speed': must be > 0, found '-1'");
  EXPECT_TRUE(contains(t.set("sub.outer", "1").message(),
                       "key 'sub.outer': unknown key (expected one of: inner)"));
  EXPECT_TRUE(contains(t.set("speed.x", "1").message(), "'speed' is not a section"));
  EXPECT_TRUE(contains(t.set("speed", "").message(), "expected a number, found nothing"));
  EXPECT_TRUE(contains(t.set("speed", "[1").message(), "cannot parse the value as YAML"));
  EXPECT_EQ(o.speed, 0.5);  // untouched by the failed overrides
}

TEST(YamlText, InvalidYamlNamesSourceAndPosition) {
  auto bad = parseYamlText("a: [1, 2\n", "z.yaml");
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.status().code(), StatusCode::kInputError);
  EXPECT_TRUE(contains(bad.status().message(), "z.yaml:")) << bad.status().message();
  EXPECT_TRUE(contains(bad.status().message(), "invalid YAML")) << bad.status().message();
  EXPECT_EQ(readTextFile("/nonexistent/file.yaml", "test file").status().code(),
            StatusCode::kNotFound);
}

}  // namespace
}  // namespace mptp

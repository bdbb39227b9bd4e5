// --set KEY=VALUE overrides of an attachment's configuration.
#include <gtest/gtest.h>

#include "mptp/task/attachment_config.h"

using mptp::task::applyOverride;
using mptp::task::loadAttachmentConfig;

TEST(AttachmentConfig, OverridesReachNestedKeysAndParseValues) {
  YAML::Node root = YAML::Load("cost_mode: mptp\nweights: {mu: 1.0, msigma: 10.0}\n");
  ASSERT_TRUE(applyOverride(root, "cost_mode=petlon").isOk());
  ASSERT_TRUE(applyOverride(root, "weights.msigma=2.5").isOk());
  ASSERT_TRUE(applyOverride(root, "roadmap.density=1.5").isOk());  // created
  ASSERT_TRUE(applyOverride(root, "doors=[a1, a2]").isOk());
  EXPECT_EQ(root["cost_mode"].as<std::string>(), "petlon");
  EXPECT_DOUBLE_EQ(root["weights"]["msigma"].as<double>(), 2.5);
  EXPECT_DOUBLE_EQ(root["weights"]["mu"].as<double>(), 1.0);  // untouched
  EXPECT_DOUBLE_EQ(root["roadmap"]["density"].as<double>(), 1.5);
  EXPECT_EQ(root["doors"].size(), 2u);
}

TEST(AttachmentConfig, BadOverridesAreReported) {
  YAML::Node root = YAML::Load("a: 1\n");
  auto s = applyOverride(root, "novalue");
  EXPECT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("KEY=VALUE"), std::string::npos);
  s = applyOverride(root, "a.b=2");  // 'a' is a number, not a map
  EXPECT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("'a' is not a map"), std::string::npos);
  auto missing = loadAttachmentConfig("/nonexistent.yaml", {});
  EXPECT_FALSE(missing.isOk());
  EXPECT_NE(missing.status().message().find("/nonexistent.yaml"), std::string::npos);
}

// The attachment API: registry, GeometricContext hashing, the table module.
#include <gtest/gtest.h>

#include <unordered_set>

#include "mptp/task/semantic_attachment.h"
#include "mptp/task/table_attachment.h"

namespace mptp {
namespace task {
namespace {

AttachmentQuery query(const std::string& fn, const std::string& a, const std::string& b, double v = 1) {
  AttachmentQuery q;
  q.action = "goto";
  q.triggers.push_back(TriggerAtom{fn, {a, b}, v});
  return q;
}

TEST(AttachmentRegistry, CreatesBuiltinTableAndRejectsUnknownNames) {
  auto t = AttachmentRegistry::instance().create("table");
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  EXPECT_EQ((*t)->name(), "table");
  EXPECT_EQ((*t)->indirectFunctions(), (std::set<std::string>{"external", "bound"}));
  EXPECT_EQ((*t)->triggerFunctions(), (std::set<std::string>{"triggered", "expanded"}));
  auto u = AttachmentRegistry::instance().create("nope");
  ASSERT_FALSE(u.isOk());
  EXPECT_EQ(u.status().code(), StatusCode::kNotFound);
  EXPECT_NE(u.status().message().find("table"), std::string::npos);
  EXPECT_FALSE(AttachmentRegistry::instance().add("table", [] { return std::unique_ptr<SemanticAttachment>(); }).isOk());
}

TEST(GeometricContext, HashAndEqualityCoverEveryField) {
  GeometricContext a;
  a.location = "c1";
  GeometricContext b = a;
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.hash(), b.hash());
  std::vector<GeometricContext> variants(6, a);
  variants[0].roadmap_node = 4;
  variants[1].mean[2] = 0.5;
  variants[2].covariance[4] = 0.1;
  variants[3].roadmap_edits.insert(RoadmapEdit::openDoor("d1"));
  variants[4].extension_key = "k";
  variants[5].extension.push_back(1.0);
  std::unordered_set<std::size_t> hashes{a.hash()};
  for (const auto& v : variants) {
    EXPECT_FALSE(v == a);
    hashes.insert(v.hash());
  }
  EXPECT_EQ(hashes.size(), 7u);
  GeometricContext z = a;
  z.mean[0] = -0.0;
  EXPECT_TRUE(z == a);
  EXPECT_EQ(z.hash(), a.hash());
}

TEST(AttachmentValues, NamedFieldsAndExtrasAnswerByTheIndirectFunctionsName) {
  AttachmentValues v;
  EXPECT_TRUE(v.has("external"));
  EXPECT_FALSE(v.has("length"));
  EXPECT_EQ(v.get("length"), 0.0);  // indirect functions default to 0
  v.set("external", 12.5);
  v.set("length", 4.0);
  v.set("clearance", 0.3);  // a domain's own extra
  EXPECT_EQ(v.external, 12.5);
  ASSERT_TRUE(v.length.has_value());
  EXPECT_EQ(*v.length, 4.0);
  EXPECT_EQ(v.extras.at("clearance"), 0.3);
  EXPECT_EQ(v.get("clearance"), 0.3);
  const std::map<std::string, double> names = v.byName();
  EXPECT_EQ(names, (std::map<std::string, double>{{"bound", 0.0}, {"clearance", 0.3}, {"external", 12.5}, {"length", 4.0}}));
  EXPECT_EQ(AttachmentValues::fromNames(names), v);
}

TEST(TableAttachment, LooksUpPairsSymmetricallyAndRecordsTheMove) {
  TableAttachment t;
  ASSERT_TRUE(t.configure(YAML::Load("{costs: {s: {c1: 3.5}, c1: {d1: 1}}, bounds: {s: {c1: 0.2}, c1: {d1: 0.1}}, symmetric: true}"),
                          "t.yaml").isOk());
  GeometricContext in;
  in.location = "s";
  in.roadmap_edits.insert(RoadmapEdit::openDoor("d9"));
  auto a = t.evaluate(query("triggered", "s", "c1"), in);
  ASSERT_TRUE(a.isOk()) << a.status().toString();
  EXPECT_DOUBLE_EQ(a->values.external, 3.5);
  EXPECT_DOUBLE_EQ(a->values.bound, 0.2);
  EXPECT_TRUE(a->feasible);
  EXPECT_EQ(a->successor.location, "c1");
  EXPECT_TRUE(a->successor.roadmap_edits.empty());  // a move clears door edits
  auto back = t.evaluate(query("triggered", "c1", "s"), a->successor);  // symmetric
  ASSERT_TRUE(back.isOk());
  EXPECT_DOUBLE_EQ(back->values.external, 3.5);
  auto door = t.evaluate(query("expanded", "c1", "d1"), a->successor);
  ASSERT_TRUE(door.isOk());
  EXPECT_EQ(door->successor.roadmap_edits, (std::set<RoadmapEdit>{RoadmapEdit::openDoor("d1")}));
  // A zero-valued trigger contributes nothing.
  auto zero = t.evaluate(query("triggered", "s", "nowhere", 0.0), in);
  ASSERT_TRUE(zero.isOk());
  EXPECT_DOUBLE_EQ(zero->values.external, 0.0);
  EXPECT_EQ(zero->successor, in);
  // lowerBound never exceeds evaluate.
  EXPECT_LE(t.lowerBound(query("triggered", "s", "c1")).external, 3.5);
}

TEST(TableAttachment, ErrorsNameThePairAndTheFile) {
  TableAttachment t;
  ASSERT_TRUE(t.configure(YAML::Load("{costs: {s: {c1: 1}}}"), "office.yaml").isOk());
  auto a = t.evaluate(query("triggered", "c1", "s"), GeometricContext{});  // not symmetric
  ASSERT_FALSE(a.isOk());
  EXPECT_EQ(a.status().code(), StatusCode::kNotFound);
  EXPECT_NE(a.status().message().find("(c1, s)"), std::string::npos);
  EXPECT_NE(a.status().message().find("office.yaml"), std::string::npos);
  EXPECT_FALSE(t.configure(YAML::Load("{cost: {}}"), "bad.yaml").isOk());
  EXPECT_FALSE(t.configure(YAML::Load("{costs: {s: {c1: abc}}}"), "bad.yaml").isOk());
  EXPECT_EQ(t.configureFromFile("/nonexistent/table.yaml").code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace task
}  // namespace mptp

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

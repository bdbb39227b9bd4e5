// Parser fixtures: valid input, invalid syntax, undefined symbols,
// unsupported constructs (test/data/pddl/err_*.pddl carry their expected
// error in a "; expect:" first line), and parse -> print -> parse round trips.
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "mptp/pddl/lexer.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/printer.h"

namespace mptp {
namespace pddl {
namespace {

const std::string kData = std::string(MPTP_SOURCE_DIR) + "/test/data/pddl/";

std::vector<std::string> listFiles(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.rfind(prefix, 0) == 0 && n.size() > 5 && n.substr(n.size() - 5) == ".pddl") out.push_back(n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string headerValue(const std::string& text, const std::string& key) {
  const std::string marker = "; " + key + ": ";
  const auto pos = text.find(marker);
  if (pos == std::string::npos) return "";
  const auto end = text.find('\n', pos);
  return text.substr(pos + marker.size(), end - pos - marker.size());
}

TEST(PddlLexer, TracksLinesColumnsAndComments) {
  auto t = tokenize("; c\n(Define  ?X 3.5)\n", "f.pddl");
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  ASSERT_EQ(t->size(), 6u);
  EXPECT_EQ((*t)[0].kind, Token::Kind::kOpen);
  EXPECT_EQ((*t)[0].loc.toString(), "f.pddl:2:1");
  EXPECT_EQ((*t)[1].text, "define");  // lower-cased
  EXPECT_EQ((*t)[2].text, "?x");
  EXPECT_EQ((*t)[2].loc.column, 10);
  EXPECT_EQ((*t)[3].kind, Token::Kind::kNumber);
  EXPECT_DOUBLE_EQ((*t)[3].number, 3.5);
  EXPECT_EQ((*t)[5].kind, Token::Kind::kEnd);
}

TEST(PddlParser, ErrorFixturesReportPositionExpectedAndFound) {
  const auto files = listFiles(kData, "err_");
  ASSERT_GE(files.size(), 20u);
  for (const auto& name : files) {
    SCOPED_TRACE(name);
    const std::string path = kData + name;
    auto text = readTextFile(path);
    ASSERT_TRUE(text.isOk());
    const std::string expect = headerValue(*text, "expect");
    ASSERT_FALSE(expect.empty()) << "fixture lacks '; expect:'";
    const std::string domain_path = headerValue(*text, "domain");
    Status status;
    if (domain_path.empty()) {
      auto d = parseDomain(*text, name);
      ASSERT_FALSE(d.isOk()) << "parsed although it must fail";
      status = d.status();
    } else {
      auto d = loadDomain(std::string(MPTP_SOURCE_DIR) + "/" + domain_path);
      ASSERT_TRUE(d.isOk()) << d.status().toString();
      auto p = parseProblem(*text, name, *d);
      ASSERT_FALSE(p.isOk()) << "parsed although it must fail";
      status = p.status();
    }
    EXPECT_EQ(status.code(), StatusCode::kInputError);
    EXPECT_NE(status.message().find(expect), std::string::npos)
        << "expected: " << expect << "\nactual:   " << status.message();
  }
}

TEST(PddlParser, EveryErrorNamesFoundToken) {
  // "expected X, found Y" for a structural error at end of file.
  auto d = parseDomain("(define (domain d) (:predicates (p))", "x.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_EQ(d.status().message(), "x.pddl:1:37: expected ')' to close the domain definition, found end of file")
      << d.status().message();
}

TEST(PddlParser, RejectsEveryUnsupportedRequirementByName) {
  for (const std::string req : {":adl", ":derived-predicates", ":timed-initial-literals", ":preferences",
                                ":constraints", ":conditional-effects", ":continuous-effects"}) {
    auto d = parseDomain("(define (domain d) (:requirements :typing " + req + "))", "r.pddl");
    ASSERT_FALSE(d.isOk()) << req;
    EXPECT_NE(d.status().message().find("r.pddl:1:43: unsupported requirement " + req), std::string::npos)
        << d.status().message();
  }
  for (const std::string req : {":strips", ":typing", ":negative-preconditions", ":equality",
                                ":durative-actions", ":duration-inequalities", ":fluents", ":numeric-fluents"}) {
    EXPECT_TRUE(isSupportedRequirement(req)) << req;
  }
}

TEST(PddlParser, ParsesTemporalFeatures) {
  auto d = loadDomain(kData + "temporal_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  EXPECT_EQ(d->name, "temporal");
  ASSERT_EQ(d->actions.size(), 3u);
  const Action& drive = d->actions[0];
  EXPECT_TRUE(drive.durative);
  ASSERT_EQ(drive.duration.size(), 2u);
  EXPECT_EQ(drive.duration[0].comparison, Comparison::kGreaterEqual);
  EXPECT_EQ(drive.duration[1].comparison, Comparison::kLessEqual);
  ASSERT_EQ(drive.conditions.size(), 4u);
  EXPECT_EQ(drive.conditions[3].time, TimeSpec::kOverAll);
  // (at ?v ?p - (either depot city))
  const PredicateDecl* at = d->findPredicate("at");
  ASSERT_NE(at, nullptr);
  EXPECT_EQ(at->parameters[1].types, (std::vector<std::string>{"depot", "city"}));
  EXPECT_TRUE(d->isSubtype("truck", "vehicle"));
  EXPECT_FALSE(d->isSubtype("vehicle", "truck"));
  const Action& refuel = d->actions[2];
  EXPECT_FALSE(refuel.durative);
  // ?duration inside an increase
  bool has_duration_effect = false;
  for (const auto& e : drive.effects) {
    if (e.kind == Effect::Kind::kNumeric && e.value.kind == Expression::Kind::kAdd &&
        e.value.operands[0].kind == Expression::Kind::kDuration) {
      has_duration_effect = true;
    }
  }
  EXPECT_TRUE(has_duration_effect);
  auto p = loadProblem(kData + "temporal_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  EXPECT_TRUE(p->metric.present);
  EXPECT_TRUE(p->metric.minimize);
  EXPECT_EQ(p->init_values.size(), 10u);
  EXPECT_DOUBLE_EQ(p->init_values[3].value, 4.5);
}

TEST(PddlParser, LargeNumbersPrintEveryDigitAndOverflowIsAnError) {
  // 64 digits: the printer's buffer once cut the text, which read back as a
  // number ten times smaller (found by the pddl fuzzer).
  const std::string digits64(60, '6');
  const double v = std::strtod((digits64 + "6999").c_str(), nullptr);
  const std::string printed = printNumber(v);
  EXPECT_EQ(std::strtod(printed.c_str(), nullptr), v) << printed;
  EXPECT_EQ(printNumber(std::strtod(printed.c_str(), nullptr)), printed);
  EXPECT_EQ(printNumber(1.7976931348623157e308).size(), 309u);
  // A literal beyond a double is refused, saying where.
  auto t = tokenize("(= (f) 1" + std::string(400, '0') + ")", "big.pddl");
  ASSERT_FALSE(t.isOk());
  EXPECT_EQ(t.status().code(), StatusCode::kInputError);
  EXPECT_NE(t.status().message().find("big.pddl:1:"), std::string::npos) << t.status().message();
  EXPECT_NE(t.status().message().find("beyond the range of a double"), std::string::npos) << t.status().message();
}

TEST(PddlParser, RoundTripParsePrintParse) {
  const std::vector<std::pair<std::string, std::string>> pairs{
      {kData + "temporal_domain.pddl", kData + "temporal_problem.pddl"},
      {kData + "tiny_domain.pddl", kData + "tiny_problem.pddl"},
      {std::string(MPTP_SOURCE_DIR) + "/pddl/office/domain.pddl", kData + "office_small.pddl"},
  };
  for (const auto& pr : pairs) {
    SCOPED_TRACE(pr.first);
    auto d1 = loadDomain(pr.first);
    ASSERT_TRUE(d1.isOk()) << d1.status().toString();
    auto p1 = loadProblem(pr.second, *d1);
    ASSERT_TRUE(p1.isOk()) << p1.status().toString();
    const std::string dtext = printDomain(*d1);
    auto d2 = parseDomain(dtext, "printed-domain");
    ASSERT_TRUE(d2.isOk()) << d2.status().toString() << "\n" << dtext;
    EXPECT_TRUE(*d1 == *d2) << dtext;
    const std::string ptext = printProblem(*p1);
    auto p2 = parseProblem(ptext, "printed-problem", *d2);
    ASSERT_TRUE(p2.isOk()) << p2.status().toString() << "\n" << ptext;
    EXPECT_TRUE(*p1 == *p2) << ptext;
    // Printing is a fixed point.
    EXPECT_EQ(printDomain(*d2), dtext);
    EXPECT_EQ(printProblem(*p2), ptext);
  }
}

TEST(PddlParser, EqualityDetectsDifferences) {
  auto d1 = loadDomain(kData + "tiny_domain.pddl");
  ASSERT_TRUE(d1.isOk());
  Domain d2 = *d1;
  EXPECT_TRUE(*d1 == d2);
  d2.actions[0].effects[2].op = AssignOp::kIncrease;
  EXPECT_FALSE(*d1 == d2);
}

TEST(PddlParser, NeverCrashesOnTruncatedInput) {
  // Every prefix of a valid domain either parses or fails with a positioned error.
  auto text = readTextFile(kData + "temporal_domain.pddl");
  ASSERT_TRUE(text.isOk());
  for (std::size_t n = 0; n < text->size(); n += 7) {
    auto d = parseDomain(text->substr(0, n), "cut.pddl");
    if (!d.isOk()) {
      EXPECT_EQ(d.status().code(), StatusCode::kInputError);
      EXPECT_EQ(d.status().message().rfind("cut.pddl:", 0), 0u) << d.status().message();
    }
  }
}

TEST(PddlParser, ANameBeginningWithADashIsNoTypeName) {
  // Found by the pddl fuzzer: "- -bject" was read as the type "-bject",
  // which printed back as PDDL that no longer parsed.
  auto d = parseDomain("(define (domain t) (:requirements :typing) (:types place - -bject))", "dash.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("dash.pddl:1:"), std::string::npos) << d.status().message();
  EXPECT_NE(d.status().message().find("a type name after '-'"), std::string::npos) << d.status().message();
  EXPECT_NE(d.status().message().find("'-bject'"), std::string::npos) << d.status().message();
}

}  // namespace
}  // namespace pddl
}  // namespace mptp

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

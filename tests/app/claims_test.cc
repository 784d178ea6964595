// Claims against a hand-made reference sweep with known numbers: a seeded metric's mean and
// Student-t interval, each verdict, ratios and differences, a single row, and every malformed
// claim refused with its file, line, column and key.
#include "app/claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "support/test_support.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

// Three seeds at noise 1 (e = 1, 2, 3: mean 2, s = 1, ±4.303/√3), one at noise 4, and a row
// that did not finish.
constexpr const char* kSummary =
    "point,status,seed,pipeline.noise_px,recon.a.error_in,recon.b.error_in,recon.c.f1\n"
    "p1,done,1,1,1,0.5,\n"
    "p2,done,2,1,2,1,\n"
    "p3,done,3,1,3,1.5,\n"
    "p4,done,1,4,6.5,0.25,\n"
    "p5,failed,2,4,,,\n";

constexpr const char* kHead = "claims:\n";

std::string Claim(const std::string& id, const std::string& body) {
  return "  - id: " + id +
         "\n    chapter: 8\n    published_in: \"Fig 8-11\"\n    claim: \"c\"\n    quote: \"q\"\n"
         "    published: \"6.33 in\"\n    published_value: 6.33\n    unit: in\n" +
         body;
}

std::vector<ClaimResult> Evaluate(const std::string& claims) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "sw/summary.csv", kSummary);
  testing::WriteText(dir.path() / "claims.yaml", kHead + claims);
  return EvaluateClaims(dir.path() / "claims.yaml");
}

std::string ErrorOf(const std::string& claims) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "sw/summary.csv", kSummary);
  testing::WriteText(dir.path() / "claims.yaml", kHead + claims);
  try {
    EvaluateClaims(dir.path() / "claims.yaml");
  } catch (const core::InputError& e) {
    std::string text = e.problems().front().ToString();
    text = text.substr(text.find("claims.yaml"));
    for (size_t at; (at = text.find(dir.path().string())) != std::string::npos;)
      text.replace(at, dir.path().string().size(), "DIR");
    return text;
  }
  return "no error";
}

TEST(ClaimsTest, MeanAndIntervalOverSeedsAndEachVerdict) {
  const auto r = Evaluate(Claim("held",
                                "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.a.error_in\n"
                                "    test: {within: [-1, 5]}\n") +
                          Claim("fails",
                                "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.a.error_in\n"
                                "    test: {at_least: 4.5}\n") +
                          Claim("straddles",
                                "    sweep: sw\n    where: {pipeline.noise_px: 1.0}\n    metric: recon.a.error_in\n"
                                "    test: {at_most: 3}\n"));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(*r[0].measure, 2.0);
  EXPECT_NEAR(*r[0].ci95, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(r[0].n, 3);
  EXPECT_EQ(r[0].verdict, Verdict::kReproduced);    // [−0.48, 4.48] inside [−1, 5]
  EXPECT_EQ(r[1].verdict, Verdict::kRefuted);       // all below 4.5
  EXPECT_EQ(r[2].verdict, Verdict::kInconclusive);  // 1.0 selects the rows written "1"; 4.48 > 3 > −0.48
  EXPECT_EQ(r[0].test, "within [-1, 5]");
  EXPECT_EQ(r[1].test, "≥ 4.5");
  EXPECT_EQ(r[0].measured, "sw (pipeline.noise_px = 1): recon.a.error_in");
}

TEST(ClaimsTest, RatioDifferenceScaleAndOneRow) {
  const auto r =
      Evaluate(Claim("ratio",
                     "    sweep: sw\n    where: {pipeline.noise_px: 4, seed: 1}\n    metric: recon.a.error_in\n"
                     "    versus: recon.b.error_in\n    combine: ratio\n    test: {at_least: 10}\n") +
               Claim("diff",
                     "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.a.error_in\n"
                     "    versus: recon.b.error_in\n    combine: difference\n    scale: 100\n    test: {at_most: 1000}\n") +
               Claim("abs",
                     "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.b.error_in\n"
                     "    versus: recon.a.error_in\n    combine: difference\n    absolute: true\n    test: {at_least: 0}\n"));
  EXPECT_DOUBLE_EQ(*r[0].measure, 26.0);  // 6.5 / 0.25, one row: no interval
  EXPECT_FALSE(r[0].ci95);
  EXPECT_EQ(r[0].n, 1);
  EXPECT_EQ(r[0].verdict, Verdict::kReproduced);
  EXPECT_EQ(r[0].measured, "sw (pipeline.noise_px = 4, seed = 1): recon.a.error_in / recon.b.error_in");
  EXPECT_DOUBLE_EQ(*r[1].measure, 100.0);  // 100 × mean(0.5, 1, 1.5)
  EXPECT_NEAR(*r[1].ci95, 100 * 4.303 * 0.5 / std::sqrt(3.0), 1e-9);
  EXPECT_DOUBLE_EQ(*r[2].measure, 1.0);  // |−0.5|, |−1|, |−1.5|
  EXPECT_EQ(r[2].measured, "sw (pipeline.noise_px = 1): |recon.b.error_in − recon.a.error_in|");
}

TEST(ClaimsTest, NothingMeasuredIsNotMeasurableNeverZero) {
  const auto r = Evaluate(
      Claim("empty", "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.c.f1\n    test: {at_least: 0.8}\n") +
      Claim("field", "    not_measurable: \"needs the harvesting hardware\"\n"));
  EXPECT_EQ(r[0].verdict, Verdict::kNotMeasurable);
  EXPECT_FALSE(r[0].measure);
  EXPECT_EQ(r[0].why_not_measurable, "no value in the 3 selected rows");
  EXPECT_EQ(r[1].verdict, Verdict::kNotMeasurable);
  EXPECT_EQ(r[1].why_not_measurable, "needs the harvesting hardware");
  EXPECT_STREQ(VerdictName(r[1].verdict), "not measurable");
}

// With crowns, each claim is measured in each crown's folder: the first's are its verdict, the
// others beside it, "not yet run" where a crown's folder lacks the sweep; a crown's folder must lie
// beside claims.yaml.
TEST(ClaimsTest, EachCrownsSweepsAreMeasuredTheSameWay) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "sw/summary.csv", kSummary);
  testing::WriteText(dir.path() / "b/sw/summary.csv",  // kSummary's rows at noise 1, recon.a doubled: mean 4
                     "point,status,seed,pipeline.noise_px,recon.a.error_in,recon.b.error_in,recon.c.f1\n"
                     "p1,done,1,1,2,0.5,\np2,done,2,1,4,1,\np3,done,3,1,6,1.5,\n");
  testing::WriteText(dir.path() / "claims.yaml",
                     std::string("crowns: {a: ., b: b, c: c}\n") + kHead +
                         Claim("held",
                               "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.a.error_in\n"
                               "    test: {within: [-1, 5]}\n"));
  const auto r = EvaluateClaims(dir.path() / "claims.yaml");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].crown, "a");
  EXPECT_DOUBLE_EQ(*r[0].measure, 2.0);
  EXPECT_EQ(r[0].verdict, Verdict::kReproduced);
  ASSERT_EQ(r[0].other_crowns.size(), 2u);
  EXPECT_EQ(r[0].other_crowns[0].crown, "b");
  EXPECT_DOUBLE_EQ(*r[0].other_crowns[0].measure, 4.0);
  EXPECT_NEAR(*r[0].other_crowns[0].ci95, 2 * 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(r[0].other_crowns[0].n, 3);
  EXPECT_EQ(r[0].other_crowns[0].verdict, Verdict::kInconclusive);  // [−0.97, 8.97] across 5
  EXPECT_FALSE(r[0].other_crowns[1].measure);
  EXPECT_EQ(r[0].other_crowns[1].verdict, Verdict::kNotMeasurable);
  EXPECT_EQ(r[0].other_crowns[1].why_not_measurable, "its sweep is not yet run on the c crown");
  testing::WriteText(dir.path() / "claims.yaml",
                     std::string("crowns: {a: ., b: ../b}\n") + kHead + Claim("x", "    not_measurable: \"n\"\n"));
  try {
    EvaluateClaims(dir.path() / "claims.yaml");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.problems().front().key, "crowns.b");
    EXPECT_EQ(e.problems().front().line, 1);
    EXPECT_NE(std::string(e.what()).find("a folder beside claims.yaml (\".\" for beside it), not a path"), std::string::npos)
        << e.what();
  }
}

TEST(ClaimsTest, MalformedClaimsAreRefusedWhereTheyAre) {
  EXPECT_EQ(ErrorOf(Claim("x", "    sweep: sw\n    metric: recon.a.error_in\n    test: {at_least: 1}\n")),
            "claims.yaml:2:5: claims[0].where: the rows it selects differ in pipeline.noise_px (1, 4): fix it");
  EXPECT_EQ(
      ErrorOf(Claim("x", "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.z\n    test: {at_least: 1}\n")),
      "claims.yaml:12:13: claims[0].metric: no column 'recon.z' in DIR/sw/summary.csv");
  EXPECT_EQ(ErrorOf(Claim(
                "x", "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.a.error_in\n    test: {near: 1}\n")),
            "claims.yaml:13:11: claims[0].test: unknown test 'near': at_least, at_most or within");
  EXPECT_EQ(
      ErrorOf(Claim("x",
                    "    sweep: sw\n    where: {pipeline.noise_px: 7}\n    metric: recon.a.error_in\n    test: {at_least: 1}\n")),
      "claims.yaml:11:12: claims[0].where: selects no finished row of DIR/sw/summary.csv");
  EXPECT_EQ(ErrorOf(Claim("x", "    sweep: ../sw\n    metric: recon.a.error_in\n    test: {at_least: 1}\n")),
            "claims.yaml:10:12: claims[0].sweep: a folder beside claims.yaml, not a path");
  EXPECT_EQ(ErrorOf(Claim("x", "    not_measurable: \"n\"\n") + Claim("x", "    not_measurable: \"n\"\n")),
            "claims.yaml:11:9: claims[1].id: 'x' given twice");
  EXPECT_EQ(
      ErrorOf(Claim(
          "x", "    sweep: sw\n    where: {pipeline.noise_px: 1}\n    metric: recon.a.error_in\n    test: {within: [3, 1]}\n")),
      "claims.yaml:13:20: claims[0].test.within: needs lo ≤ hi");
  EXPECT_EQ(ErrorOf("  - id: y\n"), "claims.yaml:2:5: claims[0].chapter: missing");
}

// The shipped claims against the shipped reference sweeps, and an independent implementation of
// the rule (results/reference/check_claims.py, Python) agreeing on every n, measure and verdict.
TEST(ClaimsTest, ShippedClaimsAgreeWithTheIndependentChecker) {
  const fs::path claims = fs::path(GROVE_SOURCE_DIR) / "results/reference/claims.yaml";
  const std::vector<ClaimResult> ours = EvaluateClaims(claims);
  std::set<int> chapters;
  int with_numbers = 0;
  for (const ClaimResult& c : ours) {
    chapters.insert(c.chapter);
    with_numbers += c.measure || c.published_value ? 1 : 0;
  }
  EXPECT_EQ(chapters, (std::set<int>{5, 6, 7, 8, 9}));
  EXPECT_GE(with_numbers, 8);

  FILE* pipe = ::popen(
      ("/usr/bin/python3 '" GROVE_SOURCE_DIR "/results/reference/check_claims.py' '" + claims.string() + "' 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) text.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << text;
  std::map<std::string, std::vector<std::string>> theirs;  // id -> n, measure, half-width, verdict words
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string id;
    std::vector<std::string> rest;
    fields >> id;
    for (std::string f; fields >> f;) rest.push_back(f);
    theirs[id] = rest;
  }
  // Each claim on its own crown, and on each other crown whose sweep is there ("id@crown").
  int on_other_crowns = 0;
  for (const ClaimResult& c : ours) {
    std::vector<std::tuple<std::string, int, std::optional<double>, std::optional<double>, Verdict>> measures = {
        {c.id, c.n, c.measure, c.ci95, c.verdict}};
    for (const ClaimResult::OnCrown& o : c.other_crowns) {
      if (o.why_not_measurable.rfind("its sweep is not yet run", 0) == 0) {
        EXPECT_FALSE(theirs.count(c.id + "@" + o.crown)) << c.id << "@" << o.crown;
        continue;
      }
      measures.emplace_back(c.id + "@" + o.crown, o.n, o.measure, o.ci95, o.verdict);
      ++on_other_crowns;
    }
    for (const auto& [id, n, measure, ci95, verdict] : measures) {
      ASSERT_TRUE(theirs.count(id)) << id << " missing from\n" << text;
      const std::vector<std::string>& t = theirs[id];
      ASSERT_GE(t.size(), 3u) << id;
      EXPECT_EQ(std::stoi(t[0]), n) << id;
      const std::string words = t.back() == "measurable" ? "not measurable" : t.back();
      EXPECT_EQ(words, VerdictName(verdict)) << id;
      if (!measure) continue;
      EXPECT_NEAR(std::stod(t[1]), *measure, 5e-4 * std::abs(*measure)) << id;
      if (ci95) {
        EXPECT_NEAR(std::stod(t[2]), *ci95, 5e-3 * *ci95) << id;
      }
    }
  }
  EXPECT_GE(on_other_crowns, 2);  // the LADAR claims, re-run on the shoots crown
}

}  // namespace
}  // namespace grove::app

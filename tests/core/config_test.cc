#include "core/config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>

namespace grove::core {
namespace {

enum class Mode { kFast, kExact };
constexpr std::array<std::string_view, 2> ChoiceNames(Mode) {
  return {"fast", "exact"};
}

struct Inner {
  double length_m = 1.0;
  Interval range_m{0.5, 2.0};
  void Visit(FieldVisitor& v) {
    v.Real("length_m", length_m, 0.0, 10.0);
    v.RealInterval("range_m", range_m, 0.0, 5.0);
  }
};

struct Options {
  int count = 3;
  bool flag = false;
  Mode mode = Mode::kFast;
  std::string name = "x";
  std::uint64_t seed = 1;
  IntInterval bumps{1, 2};
  Inner inner;
  void Visit(FieldVisitor& v) {
    v.Integer("count", count, 1, 100);
    v.Boolean("flag", flag);
    v.Choice("mode", mode);
    v.Name("name", name);
    v.Seed("seed", seed);
    v.IntegerInterval("bumps", bumps, 0, 10);
    v.Section("inner", [&](FieldVisitor& s) { inner.Visit(s); });
    v.Require(count != 13, "count", "13 is unlucky");
  }
};

std::vector<Problem> Read(const std::string& yaml, Options* out) {
  std::vector<Problem> problems;
  YamlReader reader(YAML::Load(yaml), "s.yaml", "", &problems);
  out->Visit(reader);
  reader.ReportUnknownKeys();
  return problems;
}

std::string OneProblem(const std::string& yaml) {
  Options o;
  const std::vector<Problem> p = Read(yaml, &o);
  EXPECT_EQ(p.size(), 1u) << yaml;
  return p.empty() ? "" : p[0].ToString();
}

TEST(ConfigTest, ReadsEveryFieldKind) {
  Options o;
  const auto problems = Read(
      "count: 7\nflag: true\nmode: exact\nname: run-1\nseed: 18446744073709551615\nbumps: [2, 5]\n"
      "inner: {length_m: 2.5, range_m: 1.5}\n",
      &o);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(o.count, 7);
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.mode, Mode::kExact);
  EXPECT_EQ(o.name, "run-1");
  EXPECT_EQ(o.seed, 18446744073709551615ULL);
  EXPECT_EQ(o.bumps.min, 2);
  EXPECT_EQ(o.bumps.max, 5);
  EXPECT_EQ(o.inner.length_m, 2.5);
  EXPECT_EQ(o.inner.range_m.min, 1.5);  // one number stands for both ends
  EXPECT_EQ(o.inner.range_m.max, 1.5);
}

TEST(ConfigTest, AbsentKeysKeepDefaults) {
  Options o;
  EXPECT_TRUE(Read("{}", &o).empty());
  EXPECT_EQ(o.count, 3);
  EXPECT_EQ(o.inner.range_m.max, 2.0);
}

TEST(ConfigTest, ProblemsNameFileLineColumnKeyAndRange) {
  EXPECT_EQ(OneProblem("count: 0\n"), "s.yaml:1:8: count: value 0 is out of range [1, 100]");
  EXPECT_EQ(OneProblem("count: 2.5\n"), "s.yaml:1:8: count: expected an integer, got '2.5'");
  EXPECT_EQ(OneProblem("inner:\n  length_m: abc\n"), "s.yaml:2:13: inner.length_m: expected a number, got 'abc'");
  EXPECT_EQ(OneProblem("inner:\n  length_m: -1\n"), "s.yaml:2:13: inner.length_m: value -1 is out of range [0, 10]");
  EXPECT_EQ(OneProblem("inner: {length_m: .nan}\n"), "s.yaml:1:19: inner.length_m: value must be a finite number");
  EXPECT_EQ(OneProblem("flag: yes\n"), "s.yaml:1:7: flag: expected true or false, got 'yes'");
  EXPECT_EQ(OneProblem("mode: exakt\n"), "s.yaml:1:7: mode: 'exakt' is not one of: fast, exact (did you mean 'exact'?)");
  EXPECT_EQ(OneProblem("name: a/b\n"), "s.yaml:1:7: name: 'a/b' may contain only letters, digits, '_', '-' and '.'");
  EXPECT_EQ(OneProblem("seed: -1\n"), "s.yaml:1:7: seed: expected an integer in [0, 18446744073709551615], got '-1'");
  EXPECT_EQ(OneProblem("bumps: [5, 2]\n"), "s.yaml:1:8: bumps: interval [lo, hi] needs lo <= hi");
  EXPECT_EQ(OneProblem("bumps: [1, 2, 3]\n"), "s.yaml:1:8: bumps: expected [lo, hi] (a list of two numbers) or one number");
  EXPECT_EQ(OneProblem("inner: 3\n"), "s.yaml:1:8: inner: expected a mapping of keys to values");
  EXPECT_EQ(OneProblem("count: [1]\n"), "s.yaml:1:8: count: expected an integer, got a list");
  EXPECT_EQ(OneProblem("count:\n"), "s.yaml:1:1: count: missing value; expected an integer");
  EXPECT_EQ(OneProblem("count: 13\n"), "s.yaml:1:8: count: 13 is unlucky");
}

TEST(ConfigTest, UnknownKeysSuggestTheNearestKnownOne) {
  EXPECT_EQ(OneProblem("coutn: 4\n"), "s.yaml:1:1: coutn: unknown key 'coutn' (did you mean 'count'?)");
  EXPECT_EQ(OneProblem("inner:\n  lenght_m: 4\n"),
            "s.yaml:2:3: inner.lenght_m: unknown key 'lenght_m' (did you mean 'length_m'?)");
  EXPECT_EQ(OneProblem("inner:\n  zzz: 4\n"), "s.yaml:2:3: inner.zzz: unknown key 'zzz'; allowed keys here: length_m, range_m");
}

TEST(ConfigTest, EveryProblemIsReported) {
  Options o;
  EXPECT_EQ(Read("count: 0\nflag: 2\ninner: {length_m: 99}\nbogus: 1\n", &o).size(), 4u);
}

TEST(ConfigTest, WriterOutputReadsBackToTheSameValues) {
  Options o;
  o.count = 42;
  o.flag = true;
  o.mode = Mode::kExact;
  o.seed = 123456789012345ULL;
  o.inner.length_m = 0.1;
  o.inner.range_m = {0.25, 4.75};
  YAML::Emitter out;
  out << YAML::BeginMap;
  YamlWriter writer(&out);
  o.Visit(writer);
  out << YAML::EndMap;
  Options back;
  back.count = 1;
  EXPECT_TRUE(Read(out.c_str(), &back).empty()) << out.c_str();
  EXPECT_EQ(back.count, 42);
  EXPECT_TRUE(back.flag);
  EXPECT_EQ(back.mode, Mode::kExact);
  EXPECT_NE(std::string(out.c_str()).find("mode: exact\n"), std::string::npos) << "written by its name";
  EXPECT_EQ(back.seed, 123456789012345ULL);
  EXPECT_EQ(back.inner.length_m, 0.1);
  EXPECT_EQ(back.inner.range_m.max, 4.75);
}

TEST(ConfigTest, ValidatorChecksOptionsBuiltInCode) {
  Options o;
  o.count = 500;
  o.mode = static_cast<Mode>(2);  // no such value
  o.inner.range_m = {3.0, 1.0};
  std::vector<Problem> problems;
  Validator v(&problems);
  o.Visit(v);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].ToString(), "count: value 500 is out of range [1, 100]");
  EXPECT_EQ(problems[1].ToString(), "mode: '2' is not one of: fast, exact");
  EXPECT_EQ(problems[2].ToString(), "inner.range_m: interval [lo, hi] needs lo <= hi");
  EXPECT_EQ(o.mode, static_cast<Mode>(2)) << "the Validator changes nothing";
  EXPECT_EQ(NameOf(Mode::kExact), "exact");
  EXPECT_EQ(NameOf(static_cast<Mode>(2)), "");
}

TEST(ConfigTest, FormatRealIsShortestRoundTrip) {
  EXPECT_EQ(FormatReal(0.1), "0.1");
  EXPECT_EQ(FormatReal(4.0), "4");
  EXPECT_EQ(FormatReal(-82.35), "-82.35");
  EXPECT_EQ(FormatReal(100000.0), "100000");
  EXPECT_EQ(FormatReal(1e-6), "0.000001");
  EXPECT_EQ(FormatReal(1e300), "1e+300");
  EXPECT_EQ(EditDistance("rows", "rowz"), 1);
  EXPECT_EQ(EditDistance("", "abc"), 3);
}

}  // namespace
}  // namespace grove::core

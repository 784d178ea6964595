// Options structs list their fields once, in `Visit(FieldVisitor&)`; the visitors below read them
// from YAML (with file/line/key errors), write them back resolved, or validate them in memory.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.h"

namespace YAML {
class Node;
class Emitter;
}  // namespace YAML

namespace grove::core {

// A closed range [min, max] drawn from per item (e.g. a tree's height).
struct Interval {
  double min = 0.0;
  double max = 0.0;
  double Lerp(double t) const { return min + t * (max - min); }
};

struct IntInterval {
  int min = 0;
  int max = 0;
};

// A choice field is an enum whose header also declares, for argument-dependent lookup,
//   constexpr std::array<std::string_view, N> ChoiceNames(Enum) { return {"a", "b", …}; }
// the names YAML spells its values 0, 1, … with (the one place a choice is spelled).
template <typename Enum>
concept NamedChoice = std::is_enum_v<Enum> && requires(Enum e) {
  ChoiceNames(e).size();
};

// The name of a choice's value; "" for a value outside the enum's names.
template <NamedChoice Enum>
constexpr std::string_view NameOf(Enum value) {
  const auto names = ChoiceNames(Enum{});
  const auto i = static_cast<std::size_t>(value);
  return i < names.size() ? names[i] : std::string_view();
}

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;

  // Each field: its key, the value to read into or write from, and its allowed range.
  virtual void Real(std::string_view key, double& value, double min, double max) = 0;
  virtual void Integer(std::string_view key, int& value, int min, int max) = 0;
  virtual void Seed(std::string_view key, std::uint64_t& value) = 0;
  virtual void Boolean(std::string_view key, bool& value) = 0;
  // Free text matching [A-Za-z0-9_.-]+ (it may become a folder name).
  virtual void Name(std::string_view key, std::string& value) = 0;
  // A file's path as written (empty: none given); relative paths are the reader's to resolve.
  virtual void Path(std::string_view key, std::string& value) = 0;
  virtual void Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) = 0;
  // A choice held as an enum: read, written and checked by its name.
  template <NamedChoice Enum>
  void Choice(std::string_view key, Enum& value) {
    const auto names = ChoiceNames(Enum{});
    std::string name(NameOf(value));
    if (name.empty()) name = std::to_string(static_cast<long long>(value));  // out of range: Validate says so
    Choice(key, name, names);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) value = static_cast<Enum>(i);
    }
  }
  // [lo, hi] with min <= lo <= hi <= max; a single number means lo = hi.
  virtual void RealInterval(std::string_view key, Interval& value, double min, double max) = 0;
  virtual void IntegerInterval(std::string_view key, IntInterval& value, int min, int max) = 0;
  // A nested mapping, its fields listed by `fields`.
  virtual void Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) = 0;
  // A check across fields; reported at `key` of the current section when `ok` is false.
  virtual void Require(bool ok, std::string_view key, std::string_view message) = 0;
  // True while values are being read in: a preset read first may then fill the defaults of
  // the fields after it, which the file can still override.
  virtual bool Reading() const { return false; }
};

// `text` parsed as YAML; InputError "FILE:LINE:COL: YAML syntax error: …" when it is not YAML.
YAML::Node LoadYaml(const std::string& text, const std::string& file);

// `text` as a single-quoted YAML scalar (quotes doubled), for a hand-written YAML line.
std::string YamlQuoted(std::string_view text);

// Reads a mapping node; collects every problem instead of stopping at the first.
class YamlReader final : public FieldVisitor {
 public:
  // `path` is the dotted key path of `node` ("" at the top).
  YamlReader(const YAML::Node& node, std::string file, std::string path, std::vector<Problem>* problems);
  ~YamlReader() override;

  void Real(std::string_view key, double& value, double min, double max) override;
  void Integer(std::string_view key, int& value, int min, int max) override;
  void Seed(std::string_view key, std::uint64_t& value) override;
  void Boolean(std::string_view key, bool& value) override;
  void Name(std::string_view key, std::string& value) override;
  void Path(std::string_view key, std::string& value) override;
  void Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) override;
  using FieldVisitor::Choice;
  void RealInterval(std::string_view key, Interval& value, double min, double max) override;
  void IntegerInterval(std::string_view key, IntInterval& value, int min, int max) override;
  void Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) override;
  void Require(bool ok, std::string_view key, std::string_view message) override;
  bool Reading() const override { return true; }

  // Reports keys of this mapping that no field read, with a "did you mean" suggestion.
  void ReportUnknownKeys();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes every field (defaults included) as YAML.
class YamlWriter final : public FieldVisitor {
 public:
  explicit YamlWriter(YAML::Emitter* out) : out_(out) {}

  void Real(std::string_view key, double& value, double min, double max) override;
  void Integer(std::string_view key, int& value, int min, int max) override;
  void Seed(std::string_view key, std::uint64_t& value) override;
  void Boolean(std::string_view key, bool& value) override;
  void Name(std::string_view key, std::string& value) override;
  void Path(std::string_view key, std::string& value) override;
  void Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) override;
  using FieldVisitor::Choice;
  void RealInterval(std::string_view key, Interval& value, double min, double max) override;
  void IntegerInterval(std::string_view key, IntInterval& value, int min, int max) override;
  void Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) override;
  void Require(bool, std::string_view, std::string_view) override {}

 private:
  YAML::Emitter* out_;
};

// Checks values already in memory (options built in code) against the same ranges.
class Validator final : public FieldVisitor {
 public:
  explicit Validator(std::vector<Problem>* problems, std::string path = "") : problems_(problems), path_(std::move(path)) {}

  void Real(std::string_view key, double& value, double min, double max) override;
  void Integer(std::string_view key, int& value, int min, int max) override;
  void Seed(std::string_view, std::uint64_t&) override {}
  void Boolean(std::string_view, bool&) override {}
  void Name(std::string_view key, std::string& value) override;
  void Path(std::string_view key, std::string& value) override;
  void Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) override;
  using FieldVisitor::Choice;
  void RealInterval(std::string_view key, Interval& value, double min, double max) override;
  void IntegerInterval(std::string_view key, IntInterval& value, int min, int max) override;
  void Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) override;
  void Require(bool ok, std::string_view key, std::string_view message) override;

 private:
  void Fail(std::string_view key, std::string message);
  std::vector<Problem>* problems_;
  std::string path_;
};

// Options built in code checked against the ranges and cross-field checks their Visit() declares,
// the same the YAML reader applies: InputError naming `section`.key and its allowed range for
// every problem. Each top-level options struct's Validate() calls it with its place in a scenario,
// and the code that uses the options calls Validate() on entry (as Ceres' Solver::Options::IsValid).
template <typename Options>
void ValidateOptions(const Options& options, std::string_view section) {
  Options copy = options;  // Visit() takes its fields by reference; the Validator changes none
  std::vector<Problem> problems;
  Validator validator(&problems, std::string(section));
  copy.Visit(validator);
  if (!problems.empty()) throw InputError(std::move(problems));
}

// Shortest text that reads back as the same double, in plain decimals while they take at most 20
// characters ("0.1", "4", "0.000001"), else with an exponent ("1e+300").
std::string FormatReal(double value);

// Edit distance between two keys, for "did you mean" suggestions.
int EditDistance(std::string_view a, std::string_view b);

}  // namespace grove::core

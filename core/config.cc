#include "core/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <set>

namespace grove::core {
namespace {

std::string JoinPath(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string JoinChoices(std::span<const std::string_view> allowed) {
  std::string text;
  for (std::string_view a : allowed) {
    if (!text.empty()) text += ", ";
    text += a;
  }
  return text;
}

// The closest candidate within a small edit distance, or "".
std::string NearestName(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = std::max<int>(2, static_cast<int>(word.size()) / 3) + 1;
  for (const std::string& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

// Range checks shared by the YAML reader and the in-memory validator; nullopt when fine.
std::optional<std::string> CheckReal(double value, double min, double max) {
  if (!std::isfinite(value)) return "value must be a finite number";
  if (value < min || value > max) {
    return "value " + FormatReal(value) + " is out of range [" + FormatReal(min) + ", " + FormatReal(max) + "]";
  }
  return std::nullopt;
}

std::optional<std::string> CheckInteger(long long value, long long min, long long max) {
  if (value < min || value > max) {
    return "value " + std::to_string(value) + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  }
  return std::nullopt;
}

template <class T>
std::optional<std::string> CheckOrder(T lo, T hi) {
  if (lo > hi) return "interval [lo, hi] needs lo <= hi";
  return std::nullopt;
}

}  // namespace

namespace {

std::optional<std::string> CheckPath(const std::string& value) {
  if (value.size() > 4096) return "a path may have at most 4096 characters";
  for (char c : value) {
    if (c == '\0' || c == '\n' || c == '\r') return "a path may not hold a NUL or a line break";
  }
  return std::nullopt;
}

std::optional<std::string> CheckName(const std::string& value) {
  if (value.empty() || value.size() > 64) return "a name needs 1 to 64 characters";
  for (char c : value) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!ok) return "'" + value + "' may contain only letters, digits, '_', '-' and '.'";
  }
  if (value == "." || value == "..") return "'" + value + "' is not a valid name";
  return std::nullopt;
}

std::optional<std::string> CheckChoice(const std::string& value, std::span<const std::string_view> allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return std::nullopt;
  std::vector<std::string> names(allowed.begin(), allowed.end());
  std::string text = "'" + value + "' is not one of: " + JoinChoices(allowed);
  const std::string near = NearestName(value, names);
  if (!near.empty()) text += " (did you mean '" + near + "'?)";
  return text;
}

std::optional<double> ParseReal(const std::string& text) {
  if (text.empty()) return std::nullopt;
  // YAML's spellings of the non-finite numbers, so they get the "finite" message.
  for (const char* nan : {".nan", ".NaN", ".NAN"}) {
    if (text == nan) return std::numeric_limits<double>::quiet_NaN();
  }
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    if (text == inf) return std::numeric_limits<double>::infinity();
  }
  for (const char* inf : {"-.inf", "-.Inf", "-.INF"}) {
    if (text == inf) return -std::numeric_limits<double>::infinity();
  }
  // Decimal only: strtod would also take hex, "inf", "nan" and leading blanks.
  if (text.find_first_not_of("0123456789+-.eE") != std::string::npos) return std::nullopt;
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end != begin + text.size()) return std::nullopt;
  return v;
}

std::optional<long long> ParseInteger(const std::string& text) {
  long long v = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct YamlReader::Impl {
  YAML::Node node;
  std::string file;
  std::string path;
  std::vector<Problem>* problems;
  std::set<std::string> seen;
  YAML::Mark last_key_mark;  // where the key found by the last Lookup stands

  void Report(const YAML::Mark& mark, std::string_view key, std::string message) {
    Problem p;
    p.file = file;
    if (!mark.is_null()) {
      p.line = mark.line + 1;
      p.column = mark.column + 1;
    }
    p.key = JoinPath(path, key);
    p.message = std::move(message);
    problems->push_back(std::move(p));
  }

  // The value at `key`, or an undefined node when absent. Marks the key as read.
  YAML::Node Lookup(std::string_view key) {
    seen.insert(std::string(key));
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        last_key_mark = it->first.Mark();
        return it->second;
      }
    }
    return YAML::Node(YAML::NodeType::Undefined);
  }

  // The scalar text at `key`; nullopt when absent or (after reporting) not a scalar.
  std::optional<std::string> Scalar(std::string_view key, YAML::Node* value_out, std::string_view expected) {
    YAML::Node v = Lookup(key);
    if (!v.IsDefined()) return std::nullopt;
    *value_out = v;
    if (v.IsNull()) {
      Report(last_key_mark, key, "missing value; expected " + std::string(expected));
      return std::nullopt;
    }
    if (!v.IsScalar()) {
      Report(v.Mark(), key, "expected " + std::string(expected) + ", got a " + (v.IsMap() ? "mapping" : "list"));
      return std::nullopt;
    }
    return v.Scalar();
  }

  std::optional<double> RealAt(const YAML::Node& v, std::string_view key) {
    const std::optional<double> x = ParseReal(v.Scalar());
    if (!x) Report(v.Mark(), key, "expected a number, got '" + v.Scalar() + "'");
    return x;
  }

  std::optional<long long> IntegerAt(const YAML::Node& v, std::string_view key, int min, int max) {
    const std::string& text = v.Scalar();
    const std::optional<long long> x = ParseInteger(text);
    const size_t digits = text.find_first_not_of("+-") == 1 ? 1 : 0;  // after one sign, if any
    if (!x && text.size() > digits && text.find_first_not_of("0123456789", digits) == std::string::npos) {
      Report(v.Mark(), key, "value " + text + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    } else if (!x) {
      Report(v.Mark(), key, "expected an integer, got '" + text + "'");
    }
    return x;
  }

  // A two-element list, or one scalar standing for both ends.
  std::optional<std::pair<YAML::Node, YAML::Node>> IntervalNodes(std::string_view key, YAML::Node* value_out) {
    YAML::Node v = Lookup(key);
    if (!v.IsDefined()) return std::nullopt;
    *value_out = v;
    if (v.IsScalar()) return std::make_pair(v, v);
    if (v.IsSequence() && v.size() == 2 && v[0].IsScalar() && v[1].IsScalar()) {
      return std::make_pair(v[0], v[1]);
    }
    Report(v.Mark(), key, "expected [lo, hi] (a list of two numbers) or one number");
    return std::nullopt;
  }
};

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path, std::vector<Problem>* problems)
    : impl_(std::make_unique<Impl>()) {
  impl_->node = node;
  impl_->file = std::move(file);
  impl_->path = std::move(path);
  impl_->problems = problems;
}

YamlReader::~YamlReader() = default;

void YamlReader::Real(std::string_view key, double& value, double min, double max) {
  YAML::Node v;
  if (!impl_->Scalar(key, &v, "a number")) return;
  const std::optional<double> x = impl_->RealAt(v, key);
  if (!x) return;
  if (auto bad = CheckReal(*x, min, max)) return impl_->Report(v.Mark(), key, *bad);
  value = *x;
}

void YamlReader::Integer(std::string_view key, int& value, int min, int max) {
  YAML::Node v;
  if (!impl_->Scalar(key, &v, "an integer")) return;
  const std::optional<long long> x = impl_->IntegerAt(v, key, min, max);
  if (!x) return;
  if (auto bad = CheckInteger(*x, min, max)) return impl_->Report(v.Mark(), key, *bad);
  value = static_cast<int>(*x);
}

void YamlReader::Seed(std::string_view key, std::uint64_t& value) {
  YAML::Node v;
  const std::optional<std::string> text = impl_->Scalar(key, &v, "an integer");
  if (!text) return;
  std::uint64_t x = 0;
  auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), x);
  if (ec != std::errc() || ptr != text->data() + text->size() || text->empty()) {
    return impl_->Report(v.Mark(), key, "expected an integer in [0, 18446744073709551615], got '" + *text + "'");
  }
  value = x;
}

void YamlReader::Boolean(std::string_view key, bool& value) {
  YAML::Node v;
  const std::optional<std::string> text = impl_->Scalar(key, &v, "true or false");
  if (!text) return;
  if (*text == "true") {
    value = true;
  } else if (*text == "false") {
    value = false;
  } else {
    impl_->Report(v.Mark(), key, "expected true or false, got '" + *text + "'");
  }
}

void YamlReader::Name(std::string_view key, std::string& value) {
  YAML::Node v;
  const std::optional<std::string> text = impl_->Scalar(key, &v, "a name");
  if (!text) return;
  if (auto bad = CheckName(*text)) return impl_->Report(v.Mark(), key, *bad);
  value = *text;
}

void YamlReader::Path(std::string_view key, std::string& value) {
  YAML::Node v;
  const std::optional<std::string> text = impl_->Scalar(key, &v, "a file's path");
  if (!text) return;
  if (auto bad = CheckPath(*text)) return impl_->Report(v.Mark(), key, *bad);
  value = *text;
}

void YamlReader::Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) {
  YAML::Node v;
  const std::optional<std::string> text = impl_->Scalar(key, &v, "one of: " + JoinChoices(allowed));
  if (!text) return;
  if (auto bad = CheckChoice(*text, allowed)) return impl_->Report(v.Mark(), key, *bad);
  value = *text;
}

void YamlReader::RealInterval(std::string_view key, Interval& value, double min, double max) {
  YAML::Node v;
  const auto ends = impl_->IntervalNodes(key, &v);
  if (!ends) return;
  const std::optional<double> lo = impl_->RealAt(ends->first, key);
  const std::optional<double> hi = impl_->RealAt(ends->second, key);
  if (!lo || !hi) return;
  for (double x : {*lo, *hi}) {
    if (auto bad = CheckReal(x, min, max)) return impl_->Report(v.Mark(), key, *bad);
  }
  if (auto bad = CheckOrder(*lo, *hi)) return impl_->Report(v.Mark(), key, *bad);
  value = {*lo, *hi};
}

void YamlReader::IntegerInterval(std::string_view key, IntInterval& value, int min, int max) {
  YAML::Node v;
  const auto ends = impl_->IntervalNodes(key, &v);
  if (!ends) return;
  const std::optional<long long> lo = impl_->IntegerAt(ends->first, key, min, max);
  const std::optional<long long> hi = impl_->IntegerAt(ends->second, key, min, max);
  if (!lo || !hi) return;
  for (long long x : {*lo, *hi}) {
    if (auto bad = CheckInteger(x, min, max)) return impl_->Report(v.Mark(), key, *bad);
  }
  if (auto bad = CheckOrder(*lo, *hi)) return impl_->Report(v.Mark(), key, *bad);
  value = {static_cast<int>(*lo), static_cast<int>(*hi)};
}

void YamlReader::Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) {
  YAML::Node v = impl_->Lookup(key);
  const bool present = v.IsDefined() && !v.IsNull();
  if (present && !v.IsMap()) {
    impl_->Report(v.Mark(), key, "expected a mapping of keys to values");
    return;
  }
  YamlReader child(present ? v : YAML::Node(YAML::NodeType::Map), impl_->file, JoinPath(impl_->path, key), impl_->problems);
  fields(child);
  child.ReportUnknownKeys();
}

void YamlReader::Require(bool ok, std::string_view key, std::string_view message) {
  if (ok) return;
  // A dotted key (a field of a subsection) is found by walking the maps, without marking it seen.
  YAML::Node v;
  v.reset(impl_->node);  // (yaml-cpp: operator= would assign into the tree; reset rebinds)
  for (size_t begin = 0; v.IsDefined();) {
    const size_t dot = key.find('.', begin);
    const std::string part(key.substr(begin, dot == std::string_view::npos ? std::string_view::npos : dot - begin));
    YAML::Node next(YAML::NodeType::Undefined);
    if (v.IsMap()) {
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == part) next.reset(it->second);
      }
    }
    v.reset(next);
    if (dot == std::string_view::npos) break;
    begin = dot + 1;
  }
  impl_->Report(v.IsDefined() ? v.Mark() : impl_->node.Mark(), key, std::string(message));
}

void YamlReader::ReportUnknownKeys() {
  if (!impl_->node.IsMap()) return;
  const std::vector<std::string> known(impl_->seen.begin(), impl_->seen.end());
  for (auto it = impl_->node.begin(); it != impl_->node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (impl_->seen.count(key)) continue;
    std::string message = "unknown key '" + key + "'";
    const std::string near = NearestName(key, known);
    if (!near.empty()) {
      message += " (did you mean '" + near + "'?)";
    } else {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      message += "; allowed keys here: " + list;
    }
    Problem p;
    p.file = impl_->file;
    p.line = it->first.Mark().line + 1;
    p.column = it->first.Mark().column + 1;
    p.key = JoinPath(impl_->path, key);
    p.message = std::move(message);
    impl_->problems->push_back(std::move(p));
  }
}

// ---------------------------------------------------------------------------------------------

void Validator::Fail(std::string_view key, std::string message) {
  Problem p;
  p.key = JoinPath(path_, key);
  p.message = std::move(message);
  problems_->push_back(std::move(p));
}

void Validator::Real(std::string_view key, double& value, double min, double max) {
  if (auto bad = CheckReal(value, min, max)) Fail(key, *bad);
}

void Validator::Integer(std::string_view key, int& value, int min, int max) {
  if (auto bad = CheckInteger(value, min, max)) Fail(key, *bad);
}

void Validator::Name(std::string_view key, std::string& value) {
  if (auto bad = CheckName(value)) Fail(key, *bad);
}

void Validator::Path(std::string_view key, std::string& value) {
  if (auto bad = CheckPath(value)) Fail(key, *bad);
}

void Validator::Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) {
  if (auto bad = CheckChoice(value, allowed)) Fail(key, *bad);
}

void Validator::RealInterval(std::string_view key, Interval& value, double min, double max) {
  for (double x : {value.min, value.max}) {
    if (auto bad = CheckReal(x, min, max)) return Fail(key, *bad);
  }
  if (auto bad = CheckOrder(value.min, value.max)) Fail(key, *bad);
}

void Validator::IntegerInterval(std::string_view key, IntInterval& value, int min, int max) {
  for (int x : {value.min, value.max}) {
    if (auto bad = CheckInteger(x, min, max)) return Fail(key, *bad);
  }
  if (auto bad = CheckOrder(value.min, value.max)) Fail(key, *bad);
}

void Validator::Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) {
  Validator child(problems_, JoinPath(path_, key));
  fields(child);
}

void Validator::Require(bool ok, std::string_view key, std::string_view message) {
  if (!ok) Fail(key, std::string(message));
}

// ---------------------------------------------------------------------------------------------

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace grove::core

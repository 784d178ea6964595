#include "app/claims.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "core/csv.h"
#include "core/error.h"
#include "core/config.h"
#include "core/file_io.h"
#include "core/statistics.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(x)) return std::nullopt;
  return x;
}

// A claims.yaml reader that names where each problem is.
struct Reader {
  std::string file;
  core::InputError Error(const YAML::Node& at, const std::string& key, const std::string& message) const {
    return core::InputError(core::Problem{file, at.Mark().line + 1, at.Mark().column + 1, key, message});
  }
  std::string Text(const YAML::Node& claim, const char* name, const std::string& key, bool required = true) const {
    const YAML::Node n = claim[name];
    if (!n) {
      if (required) throw Error(claim, key + "." + name, "missing");
      return "";
    }
    if (!n.IsScalar()) throw Error(n, key + "." + name, "expected text");
    return n.Scalar();
  }
  double Number(const YAML::Node& n, const std::string& key) const {
    const auto x = n.IsScalar() ? ParseNumber(n.Scalar()) : std::nullopt;
    if (!x) throw Error(n, key, "expected a finite number");
    return *x;
  }
};

// The region where the claim holds: [lo, hi], and its words.
struct Region {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  std::string text;
};

std::string Format(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", x);
  return text;
}

Region ReadTest(const Reader& r, const YAML::Node& claim, const std::string& key) {
  const YAML::Node t = claim["test"];
  if (!t) throw r.Error(claim, key + ".test", "missing: {at_least: x}, {at_most: x} or {within: [lo, hi]}");
  if (!t.IsMap() || t.size() != 1)
    throw r.Error(t, key + ".test", "expected one of {at_least: x}, {at_most: x}, {within: [lo, hi]}");
  const std::string kind = t.begin()->first.Scalar();
  const YAML::Node v = t.begin()->second;
  Region region;
  if (kind == "at_least") {
    region.lo = r.Number(v, key + ".test.at_least");
    region.text = "≥ " + Format(region.lo);
  } else if (kind == "at_most") {
    region.hi = r.Number(v, key + ".test.at_most");
    region.text = "≤ " + Format(region.hi);
  } else if (kind == "within") {
    if (!v.IsSequence() || v.size() != 2) throw r.Error(v, key + ".test.within", "expected [lo, hi]");
    region.lo = r.Number(v[0], key + ".test.within[0]");
    region.hi = r.Number(v[1], key + ".test.within[1]");
    if (!(region.lo <= region.hi)) throw r.Error(v, key + ".test.within", "needs lo ≤ hi");
    region.text = "within [" + Format(region.lo) + ", " + Format(region.hi) + "]";
  } else {
    throw r.Error(t, key + ".test", "unknown test '" + kind + "': at_least, at_most or within");
  }
  return region;
}

bool SameValue(const std::string& cell, const YAML::Node& wanted) {
  const std::string& w = wanted.Scalar();
  const auto a = ParseNumber(cell), b = ParseNumber(w);
  if (a && b) return *a == *b;
  return cell == w;
}

// The measure of one claim from its sweep's summary.csv.
void Measure(const Reader& r, const YAML::Node& claim, const std::string& key, const fs::path& root, ClaimResult* out) {
  const std::string sweep = r.Text(claim, "sweep", key);
  const std::string metric = r.Text(claim, "metric", key);
  const std::string versus = r.Text(claim, "versus", key, false);
  const std::string combine = r.Text(claim, "combine", key, false);
  if (!versus.empty() && combine != "ratio" && combine != "difference") {
    throw r.Error(claim["combine"] ? claim["combine"] : claim, key + ".combine", "with versus: ratio or difference");
  }
  if (versus.empty() && !combine.empty()) throw r.Error(claim["combine"], key + ".combine", "needs versus");
  const double scale = claim["scale"] ? r.Number(claim["scale"], key + ".scale") : 1.0;
  const std::string absolute = r.Text(claim, "absolute", key, false);
  if (!absolute.empty() && absolute != "true" && absolute != "false") {
    throw r.Error(claim["absolute"], key + ".absolute", "expected true or false");
  }
  if (sweep.find('/') != std::string::npos || sweep.find("..") != std::string::npos) {
    throw r.Error(claim["sweep"], key + ".sweep", "a folder beside claims.yaml, not a path");
  }
  const fs::path summary = root / sweep / "summary.csv";
  if (!fs::is_regular_file(summary)) throw r.Error(claim["sweep"], key + ".sweep", "no " + summary.string());
  const core::CsvTable table = core::ReadCsv(summary);
  const auto column = [&](const std::string& name, const char* field) {
    const auto c = table.Column(name);
    if (!c) throw r.Error(claim[field], key + "." + field, "no column '" + name + "' in " + summary.string());
    return *c;
  };
  const size_t m = column(metric, "metric");
  const bool has_versus = !versus.empty();
  const size_t v = has_versus ? column(versus, "versus") : 0;
  // The rows `where` selects.
  std::vector<size_t> rows;
  std::map<size_t, const YAML::Node> fixed;
  const YAML::Node where = claim["where"];
  if (where && !where.IsMap()) throw r.Error(where, key + ".where", "expected a map of swept parameter: value");
  std::string selection;
  if (where) {
    for (const auto& kv : where) {
      const std::string name = kv.first.Scalar();
      if (!kv.second.IsScalar()) throw r.Error(kv.second, key + ".where." + name, "expected one value");
      const auto c = table.Column(name);
      if (!c) throw r.Error(kv.first, key + ".where." + name, "no column '" + name + "' in " + summary.string());
      fixed.emplace(*c, kv.second);
      selection += (selection.empty() ? "" : ", ") + name + " = " + kv.second.Scalar();
    }
  }
  const std::optional<size_t> status = table.Column("status");
  for (size_t i = 0; i < table.rows.size(); ++i) {
    bool keep = !status || table.rows[i][*status] == "done";
    for (const auto& [c, value] : fixed) keep = keep && SameValue(table.rows[i][c], value);
    if (keep) rows.push_back(i);
  }
  std::string expression = metric;
  if (!versus.empty()) expression += (combine == "ratio" ? " / " : " − ") + versus;
  if (absolute == "true") expression = "|" + expression + "|";
  out->measured = sweep + (selection.empty() ? "" : " (" + selection + ")") + ": " + expression;
  if (scale != 1.0) out->measured += " × " + Format(scale);
  if (rows.empty()) throw r.Error(where ? where : claim, key + ".where", "selects no finished row of " + summary.string());
  // Left free, only the seed may differ: a claim's number comes from one setting.
  const std::optional<size_t> seed = table.Column("seed");
  for (size_t c = 2; c < table.header.size(); ++c) {
    if (fixed.count(c) || (seed && c == *seed)) continue;
    const std::string& name = table.header[c];
    if (name.find('.') == std::string::npos) continue;
    const bool is_parameter = name.rfind("grove.", 0) == 0 || name.rfind("sensors.", 0) == 0 || name.rfind("platform.", 0) == 0 ||
                              name.rfind("pipeline.", 0) == 0 || name.rfind("scan.", 0) == 0;
    if (!is_parameter) continue;
    std::set<std::string> values;
    for (size_t i : rows) values.insert(table.rows[i][c]);
    if (values.size() > 1) {
      std::string list;
      for (const std::string& x : values) list += (list.empty() ? "" : ", ") + x;
      throw r.Error(where ? where : claim, key + ".where", "the rows it selects differ in " + name + " (" + list + "): fix it");
    }
  }
  std::vector<double> x;
  for (size_t i : rows) {
    const auto a = ParseNumber(table.rows[i][m]);
    const auto b = has_versus ? ParseNumber(table.rows[i][v]) : std::optional<double>(1.0);
    if (!a || !b) continue;
    if (has_versus && combine == "ratio" && *b == 0.0) continue;
    const double value = !has_versus ? *a : combine == "ratio" ? *a / *b : *a - *b;
    x.push_back(scale * (absolute == "true" ? std::abs(value) : value));
  }
  if (x.empty()) {
    out->why_not_measurable = "no value in the " + std::to_string(rows.size()) + " selected rows";
    return;
  }
  const core::MeanInterval mi = *core::TryMeanInterval(x);
  out->measure = mi.mean;
  out->ci95 = mi.ci95;
  out->n = static_cast<int>(mi.n);
}

Verdict Judge(const ClaimResult& c, const Region& region) {
  if (!c.measure) return Verdict::kNotMeasurable;
  const double half = c.ci95.value_or(0.0);
  const double lo = *c.measure - half, hi = *c.measure + half;
  if (lo >= region.lo && hi <= region.hi) return Verdict::kReproduced;
  if (hi < region.lo || lo > region.hi) return Verdict::kRefuted;
  return Verdict::kInconclusive;
}

}  // namespace

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kReproduced:
      return "reproduced";
    case Verdict::kRefuted:
      return "refuted";
    case Verdict::kInconclusive:
      return "inconclusive";
    case Verdict::kNotMeasurable:
      break;
  }
  return "not measurable";
}

std::vector<ClaimResult> EvaluateClaims(const fs::path& claims_yaml) {
  const Reader r{claims_yaml.string()};
  YAML::Node root;
  try {
    root = core::LoadYaml(core::ReadFile(claims_yaml, core::kMaxYamlBytes), r.file);
  } catch (const YAML::Exception& e) {
    throw core::InputError(core::Problem{r.file, e.mark.line + 1, e.mark.column + 1, "", "YAML: " + e.msg});
  }
  const YAML::Node list = root["claims"];
  if (!list || !list.IsSequence()) throw r.Error(root, "claims", "expected a list of claims");
  // The crowns' sweep folders, the first the claims' own.
  std::vector<std::pair<std::string, fs::path>> crowns;
  if (const YAML::Node c = root["crowns"]) {
    if (!c.IsMap() || c.size() == 0) throw r.Error(c, "crowns", "expected a map of crown: folder beside claims.yaml");
    for (const auto& kv : c) {
      const std::string name = kv.first.Scalar(), folder = kv.second.IsScalar() ? kv.second.Scalar() : "";
      if (folder.empty() || folder.find('/') != std::string::npos || folder == "..") {
        throw r.Error(kv.second, "crowns." + name, "a folder beside claims.yaml (\".\" for beside it), not a path");
      }
      crowns.emplace_back(name, claims_yaml.parent_path() / folder);
    }
  }
  const fs::path first = crowns.empty() ? claims_yaml.parent_path() : crowns.front().second;
  std::vector<ClaimResult> results;
  std::set<std::string> ids;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node claim = list[i];
    const std::string key = "claims[" + std::to_string(i) + "]";
    if (!claim.IsMap()) throw r.Error(claim, key, "expected a map");
    ClaimResult c;
    c.id = r.Text(claim, "id", key);
    if (!ids.insert(c.id).second) throw r.Error(claim["id"], key + ".id", "'" + c.id + "' given twice");
    if (!claim["chapter"]) throw r.Error(claim, key + ".chapter", "missing");
    c.chapter = static_cast<int>(r.Number(claim["chapter"], key + ".chapter"));
    c.published_in = r.Text(claim, "published_in", key);
    c.claim = r.Text(claim, "claim", key);
    c.quote = r.Text(claim, "quote", key);
    c.published = r.Text(claim, "published", key);
    c.unit = r.Text(claim, "unit", key, false);
    c.conditions = r.Text(claim, "conditions", key, false);
    if (claim["published_value"] && !claim["published_value"].IsNull()) {
      c.published_value = r.Number(claim["published_value"], key + ".published_value");
    }
    const std::string not_measurable = r.Text(claim, "not_measurable", key, false);
    if (!not_measurable.empty()) {
      c.why_not_measurable = not_measurable;
      if (claim["test"]) c.test = ReadTest(r, claim, key).text;
      results.push_back(std::move(c));
      continue;
    }
    const Region region = ReadTest(r, claim, key);
    c.test = region.text;
    c.test_reason = r.Text(claim, "test_reason", key, false);
    Measure(r, claim, key, first, &c);
    c.verdict = Judge(c, region);
    if (!crowns.empty()) c.crown = crowns.front().first;
    for (size_t k = 1; k < crowns.size(); ++k) {
      ClaimResult::OnCrown on;
      on.crown = crowns[k].first;
      if (fs::is_regular_file(crowns[k].second / r.Text(claim, "sweep", key) / "summary.csv")) {
        ClaimResult there;
        Measure(r, claim, key, crowns[k].second, &there);
        on.measure = there.measure, on.ci95 = there.ci95, on.n = there.n;
        on.verdict = Judge(there, region);
        on.why_not_measurable = there.why_not_measurable;
      } else {
        on.why_not_measurable = "its sweep is not yet run on the " + on.crown + " crown";
      }
      c.other_crowns.push_back(std::move(on));
    }
    results.push_back(std::move(c));
  }
  return results;
}

}  // namespace grove::app

#include "app/report_claims.h"

#include <cstdio>
#include <map>

namespace grove::app {
namespace {

std::string Measured(const ClaimResult& c) {
  if (!c.measure) return "n/a";
  char text[96];
  if (c.ci95) {
    std::snprintf(text, sizeof(text), "%.4g ± %.2g %s (n = %d)", *c.measure, *c.ci95, c.unit.c_str(), c.n);
  } else {
    std::snprintf(text, sizeof(text), "%.4g %s (n = %d, no interval)", *c.measure, c.unit.c_str(), c.n);
  }
  return text;
}

// A measure on another crown: its value and verdict, or why there is none.
std::string OnCrown(const ClaimResult::OnCrown& o, const std::string& unit) {
  if (!o.measure) return o.why_not_measurable.empty() ? "not measurable" : o.why_not_measurable;
  ClaimResult c;
  c.measure = o.measure, c.ci95 = o.ci95, c.n = o.n, c.unit = unit;
  return Measured(c) + ": " + VerdictName(o.verdict);
}

std::string VerdictCounts(const std::vector<ClaimResult>& claims) {
  std::map<Verdict, int> counts;
  for (const ClaimResult& c : claims) ++counts[c.verdict];
  std::string text;
  for (Verdict v : {Verdict::kReproduced, Verdict::kRefuted, Verdict::kInconclusive, Verdict::kNotMeasurable}) {
    text += (text.empty() ? "" : ", ") + std::to_string(counts[v]) + " " + VerdictName(v);
  }
  return text;
}

}  // namespace

// The report's summary of the claims: one row each, the details on the claims page.
Section ClaimsSummary(const std::vector<ClaimResult>& claims, const std::filesystem::path& yaml) {
  Section s;
  s.title = "Dissertation claims";
  s.facts = {{"claims", yaml.string()}, {"verdicts", VerdictCounts(claims)}};
  Table t;
  t.header = {"claim", "chapter", "published", "testbed: mean ± 95 % (n)", "verdict"};
  const std::string first = claims.empty() || claims.front().crown.empty() ? "" : " (" + claims.front().crown + " crown)";
  if (!first.empty()) t.header[3] += first, t.header[4] += first;
  if (!claims.empty()) {
    for (const ClaimResult::OnCrown& o : claims.front().other_crowns) t.header.push_back("on the " + o.crown + " crown");
  }
  for (const ClaimResult& c : claims) {
    t.rows.push_back(
        {c.id, std::to_string(c.chapter) + " (" + c.published_in + ")", c.published, Measured(c), VerdictName(c.verdict)});
    for (size_t k = 0; k + 5 < t.header.size(); ++k) {
      t.rows.back().push_back(k < c.other_crowns.size() ? OnCrown(c.other_crowns[k], c.unit) : "not measurable");
    }
  }
  s.tables.emplace_back(
      "Each claim of chapters 5–9 beside what the testbed measured (claims.md: the quotes, the tests and the conditions)",
      std::move(t));
  s.result_folder = false;
  return s;
}

// The claims page: one section a claim.
std::vector<Section> ClaimsPage(const std::vector<ClaimResult>& claims, const std::filesystem::path& yaml) {
  std::vector<Section> sections;
  Section head;
  head.title = "Summary";
  head.facts = {{"claims", yaml.string()}, {"verdicts", VerdictCounts(claims)}};
  head.after =
      "Verdict: reproduced when the testbed's 95 % interval (over the seeds; the value itself for one run) lies inside the "
      "claim's "
      "test, refuted when it lies outside, inconclusive when it straddles the edge; not measurable when the testbed has no value "
      "for it. "
      "Each test was written from the claim's own words.";
  head.result_folder = false;
  sections.push_back(std::move(head));
  for (const ClaimResult& c : claims) {
    Section s;
    s.title = c.id + " — " + VerdictName(c.verdict);
    s.facts = {{"chapter", std::to_string(c.chapter) + ", " + c.published_in},
               {"claim", c.claim},
               {"quote", c.quote},
               {"published", c.published}};
    if (c.verdict == Verdict::kNotMeasurable && !c.measure) {
      s.facts.emplace_back("not measurable", c.why_not_measurable);
    } else {
      s.facts.emplace_back("measured", c.measured);
      s.facts.emplace_back(c.crown.empty() ? "testbed" : "testbed, " + c.crown + " crown", Measured(c));
      for (const ClaimResult::OnCrown& o : c.other_crowns) {
        s.facts.emplace_back("testbed, " + o.crown + " crown", OnCrown(o, c.unit));
      }
      s.facts.emplace_back("test", c.test + (c.unit.empty() ? "" : " " + c.unit));
      if (!c.test_reason.empty()) s.facts.emplace_back("why this test", c.test_reason);
    }
    if (!c.conditions.empty()) s.facts.emplace_back("conditions", c.conditions);
    s.result_folder = false;
    sections.push_back(std::move(s));
  }
  return sections;
}

}  // namespace grove::app

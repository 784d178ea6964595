// The dissertation's claims beside the testbed's figures: results/reference/claims.yaml names,
// for each claim, the published figure and what the testbed measured for it (a reference sweep's
// summary.csv, the rows it selects, a metric, possibly against a second one); EvaluateClaims
// takes that measure's mean and 95 % interval over the seeds and gives a verdict.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grove::app {

enum class Verdict { kReproduced, kRefuted, kInconclusive, kNotMeasurable };

// "reproduced", "refuted", "inconclusive", "not measurable".
const char* VerdictName(Verdict v);

struct ClaimResult {
  std::string id, published_in, claim, quote, published, unit, test, test_reason, conditions;
  int chapter = 0;
  std::optional<double> published_value;
  // The testbed's measure: the mean over the selected rows (one per seed), its 95 % half-width
  // (none for one row) and the rows' count; none when not measurable.
  std::optional<double> measure, ci95;
  int n = 0;
  std::string measured;  // what was measured: sweep, rows, metric
  Verdict verdict = Verdict::kNotMeasurable;
  std::string why_not_measurable;
  // The same measure on the reference sweeps of the other crown structures claims.yaml's `crowns:`
  // lists (the first is the one above): none measured where that crown's sweep is not there yet.
  struct OnCrown {
    std::string crown;
    std::optional<double> measure, ci95;
    int n = 0;
    Verdict verdict = Verdict::kNotMeasurable;
    std::string why_not_measurable;
  };
  std::string crown;  // the first crown's name; empty when claims.yaml lists none
  std::vector<OnCrown> other_crowns;
};

// Every claim of `claims_yaml`, whose sweeps are folders beside it (with `crowns: {name: folder,
// …}`, each crown's sweeps are in its folder beside it, "." for beside it). Throws core::InputError
// naming the file, line, column and key of a malformed claim, or of rows it selects that differ
// in more than the seed.
std::vector<ClaimResult> EvaluateClaims(const std::filesystem::path& claims_yaml);

}  // namespace grove::app

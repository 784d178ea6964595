#include "app/report.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>

#include "app/claims.h"
#include "app/report_viewer.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/recording.h"
#include "core/file_io.h"
#include "core/version.h"
#include "eval/metrics_json.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

// A table of headline measures: each column a dotted key with one '*' standing for the row (a
// method, a tracker, a detector).
struct TableSpec {
  std::string title;
  std::vector<std::pair<std::string, std::string>> columns;  // label, key pattern
};

const std::vector<TableSpec>& HeadlineTables() {
  static const std::vector<TableSpec> tables = {
      {"3-D reconstruction (error against the truth; share > 1 in: the outliers; the truth control: the same method on exact "
       "matches)",
       {{"median error (m)", "recon.*.median_error_m"},
        {"p95 error (m)", "recon.*.p95_error_m"},
        {"share > 1 in", "recon.*.outlier_share"},
        {"n", "recon.*.points"},
        {"truth control: median (m)", "recon_control.*.median_error_m"},
        {"truth control: share > 1 in", "recon_control.*.outlier_share"},
        {"RMS, best 95 % (m)", "recon.*.trimmed_rms_error_m"},
        {"reprojection, 2nd view, median (px)", "recon.*.reprojection_second_median_px"},
        {"views per point, median", "recon.*.median_views"},
        {"matches", "recon.*.matches"}}},
      {"Feature matching (each front end against the true correspondences)",
       {{"within 2 px", "recon_matches.*.within_2px"},
        {"within 1 px", "recon_matches.*.within_1px"},
        {"within 5 px", "recon_matches.*.within_5px"},
        {"median error (px)", "recon_matches.*.median_error_px"},
        {"matches", "recon_matches.*.matches"},
        {"corners with a visible correspondence", "recon_matches.*.corners_visible"},
        {"recall of the 12-px truth grid", "recon_matches.*.recall_2px"}}},
      {"Canopy volume against each tree's true hull (fully seen: ≥ 90 % of 12 sectors around the trunk hold returns; a partly "
       "seen tree's hull misses its unseen side)",
       {{"fully seen: median error (%)", "volumetry.volume_errors.*.median_pct"},
        {"|p95| (%)", "volumetry.volume_errors.*.p95_abs_pct"},
        {"within ±10 %", "volumetry.volume_errors.*.within_10pct_share"},
        {"n", "volumetry.volume_errors.*.n"},
        {"partly seen: median error (%)", "volumetry.volume_errors_partly_seen.*.median_pct"},
        {"n", "volumetry.volume_errors_partly_seen.*.n"},
        {"total volume (m³)", "volumetry.total_volume_m3.*"}}},
      {"Hedgerows (the canopy as continuous rows, per row as measured)",
       {{"length (m)", "hedgerow.rows.*.length_m"},
        {"continuity", "hedgerow.rows.*.continuity"},
        {"height (m)", "hedgerow.rows.*.height_m"},
        {"width (m)", "hedgerow.rows.*.width_m"},
        {"cross-section (m²)", "hedgerow.rows.*.cross_section_m2"},
        {"volume (m³)", "hedgerow.rows.*.volume_m3"},
        {"TRV (m³/ha)", "hedgerow.rows.*.trv_m3_per_ha"}}},
      {"Feature tracking",
       {{"median error (px)", "tracking.*.median_error_px"},
        {"p95 error (px)", "tracking.*.p95_error_px"},
        {"drift (px)", "tracking.*.drift_px"},
        {"error growth (px/frame)", "tracking.*.error_growth_px_per_frame"},
        {"held through occlusion", "tracking.*.held_fraction"},
        {"features", "tracking.*.features"},
        {"rejected: forward–backward", "tracking.*.rejects.forward_backward"},
        {"rejected: patch residual", "tracking.*.rejects.residual"},
        {"rejected: step", "tracking.*.rejects.step"}}},
      {"Feature tracking on the common pairs (the same nodes in the same frames for every node tracker; the as-printed variants "
       "apart)",
       {{"median error (px)", "tracking_common.*.median_error_px"},
        {"p95 error (px)", "tracking_common.*.p95_error_px"},
        {"drift (px)", "tracking_common.*.drift_px"},
        {"error growth (px/frame)", "tracking_common.*.error_growth_px_per_frame"},
        {"features", "tracking_common.*.features"}}},
      {"Fruit detection (one to one; chance_*: as many detections per frame, uniform)",
       {{"F1", "detection.*.all.f1"},
        {"precision", "detection.*.all.precision"},
        {"recall, ripe", "detection.*.all.ripe.recall"},
        {"recall, unripe", "detection.*.all.unripe.recall"},
        {"visible, ripe", "detection.*.all.ripe.visible"},
        {"visible, unripe", "detection.*.all.unripe.visible"},
        {"F1, front-lit", "detection.*.front_lit.f1"},
        {"F1, backlit", "detection.*.backlit.f1"}}},
      {"Mosaicing",
       {{"SSIM", "mosaic.*.ssim"},
        {"PSNR (dB)", "mosaic.*.psnr_db"},
        {"seam discord", "mosaic.*.seam_discord"},
        {"drift (px/10 m)", "mosaic.*.drift_px_per_10m"},
        {"registration", "mosaic.*.registration"}}},
  };
  return tables;
}

// Headline numbers that stand alone.
const std::vector<std::pair<std::string, std::string>>& HeadlineScalars() {
  static const std::vector<std::pair<std::string, std::string>> scalars = {
      {"tree height error (m)", "volumetry.height_error_m"},
      {"trees", "volumetry.trees"},
      {"trees found", "volumetry.trees_found"},
      {"trees merged", "volumetry.trees_merged"},
      {"trees split", "volumetry.trees_split"},
      {"canopies", "volumetry.canopies"},
      {"median canopy height (m)", "volumetry.height_m.median"},
      {"median canopy width (m)", "volumetry.width_m.median"},
      {"vehicle path ATE, raw (m)", "volumetry.path_ate_m.raw"},
      {"vehicle path ATE, spline (m)", "volumetry.path_ate_m.spline"},
      {"camera frames", "camera.frames"},
      {"camera range to the canopy, median (m)", "camera.median_canopy_range_m"},
      {"camera baseline between frames, median (m)", "camera.median_baseline_m"},
      {"parallax between frames (°)", "camera.parallax_deg"},
      {"ground returns", "real.ground_points"},
      {"ground RMS (m)", "real.ground_rms_m"},
      {"ground tilt (°)", "real.ground_tilt_deg"},
      {"trunk tilt, median (°)", "real.trunk_tilt_deg"},
      {"agreement of the two halves (m)", "real.halves_agreement_m"},
      {"agreement of the passes (m)", "real.pass_agreement_m"},
  };
  return scalars;
}

// The row `key` belongs to under `pattern`, if it does.
std::optional<std::string> MatchRow(const std::string& pattern, const std::string& key) {
  const size_t star = pattern.find('*');
  const std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
  if (key.size() < head.size() + tail.size() || key.compare(0, head.size(), head) != 0 ||
      key.compare(key.size() - tail.size(), tail.size(), tail) != 0) {
    return std::nullopt;
  }
  const std::string row = key.substr(head.size(), key.size() - head.size() - tail.size());
  if (row.empty() || row.find('.') != std::string::npos) return std::nullopt;
  return row;
}

std::string Number(const std::string& value) {
  if (value == "null") return "n/a";  // not measured
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') return value;  // text: a status
  // A count as it is (12099, not 1.21e+04); a measure to four significant digits.
  if (value.find_first_not_of("-0123456789") == std::string::npos) return value;
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", x);
  return text;
}

// The document, before it is Markdown or HTML.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
struct Section {
  std::string title;
  std::vector<std::pair<std::string, std::string>> facts;  // label, value
  std::vector<std::pair<std::string, Table>> tables;       // caption, table
  std::vector<std::string> notes;                          // what drives the numbers, a sentence per stage
  std::vector<std::pair<fs::path, std::string>> figures;   // relative to the report, with its caption
  std::string view_html;                                   // a run's 3-D view (report_viewer.h)
  std::string after;                                       // closing paragraph (plain text)
  bool result_folder = true;                               // a run or sweep (else a page's own section)
};

using Metrics = std::vector<std::pair<std::string, std::string>>;

std::string Lookup(const Metrics& m, const std::string& key) {
  for (const auto& [k, v] : m) {
    if (k == key) return v;
  }
  return "";
}

// The headline tables of one run's metrics: one row per method, those with a value.
std::vector<std::pair<std::string, Table>> RunTables(const Metrics& metrics) {
  std::vector<std::pair<std::string, Table>> tables;
  for (const TableSpec& spec : HeadlineTables()) {
    std::vector<std::string> rows;
    std::map<std::string, std::map<size_t, std::string>> cells;
    for (const auto& [key, value] : metrics) {
      for (size_t c = 0; c < spec.columns.size(); ++c) {
        if (const auto row = MatchRow(spec.columns[c].second, key)) {
          if (std::find(rows.begin(), rows.end(), *row) == rows.end()) rows.push_back(*row);
          cells[*row][c] = Number(value);
        }
      }
    }
    if (rows.empty()) continue;
    Table t;
    t.header.push_back("");
    for (const auto& [label, pattern] : spec.columns) t.header.push_back(label);
    for (const std::string& row : rows) {
      t.rows.push_back({row});
      for (size_t c = 0; c < spec.columns.size(); ++c) {
        const auto it = cells[row].find(c);
        t.rows.back().push_back(it == cells[row].end() ? "n/a" : it->second);
      }
    }
    tables.emplace_back(spec.title, std::move(t));
  }
  Table scalars;
  scalars.header = {"", "value"};
  for (const auto& [label, key] : HeadlineScalars()) {
    if (const std::string v = Lookup(metrics, key); !v.empty()) scalars.rows.push_back({label, Number(v)});
  }
  if (!scalars.rows.empty()) tables.emplace_back("Other headline numbers", std::move(scalars));
  return tables;
}

bool IsMetricKey(const std::string& key) {
  for (const char* family : {"camera.", "recon.", "recon_control.", "recon_matches.", "volumetry.", "tracking.",
                             "tracking_common.", "detection.", "mosaic.", "real.", "hedgerow.", "interest_points."}) {
    if (key.rfind(family, 0) == 0) return true;
  }
  return false;
}

// What a run folder's scenario.yaml says of it.
std::vector<std::pair<std::string, std::string>> ScenarioFacts(const fs::path& run) {
  std::vector<std::pair<std::string, std::string>> facts;
  const fs::path file = core::PathOf(run, core::files::kScenario);
  if (!fs::exists(file)) return facts;
  try {
    const YAML::Node s = YAML::Load(core::ReadFile(file));
    if (s["name"]) facts.emplace_back("scenario", s["name"].as<std::string>());
    if (s["seed"]) facts.emplace_back("seed", s["seed"].as<std::string>());
    if (s["platform"] && s["platform"]["type"]) facts.emplace_back("platform", s["platform"]["type"].as<std::string>());
  } catch (const YAML::Exception& e) {
    throw core::InputError(core::Problem{file.string(), e.mark.line + 1, e.mark.column + 1, "", e.msg});
  }
  return facts;
}

// figures/*.png with their captions (figures/captions.json from 'grove figures'; else the name).
std::vector<std::pair<fs::path, std::string>> Figures(const fs::path& folder, const fs::path& out_dir) {
  std::vector<std::pair<fs::path, std::string>> figures;
  if (!fs::is_directory(folder / "figures")) return figures;
  Metrics captions;
  const fs::path captions_file = folder / "figures/captions.json";
  if (fs::is_regular_file(captions_file)) captions = eval::FlattenMetrics(core::ReadFile(captions_file), captions_file.string());
  for (const auto& entry : fs::directory_iterator(folder / "figures")) {
    if (entry.path().extension() != ".png") continue;
    const std::string caption = Lookup(captions, entry.path().stem().string());
    figures.emplace_back(fs::relative(fs::absolute(entry.path()), out_dir),
                         caption.empty() ? entry.path().stem().string() : caption);
  }
  std::sort(figures.begin(), figures.end());
  return figures;
}

std::optional<double> NumberOf(const Metrics& m, const std::string& key) {
  const std::string v = Lookup(m, key);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || v == "null" || *end != '\0' || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::string Fixed(double x, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, x);
  return text;
}

std::string Significant(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", x);
  return text;
}

// One sentence per stage on what drives its numbers, taken from the run's own metrics.
std::vector<std::string> StageNotes(const Metrics& m) {
  std::vector<std::string> notes;
  const auto n = [&](const std::string& key) { return NumberOf(m, key); };
  if (const auto frames = n("camera.frames")) {
    std::string text = "Camera: " + Fixed(*frames, 0) + " frames";
    const auto range = n("camera.median_canopy_range_m"), baseline = n("camera.median_baseline_m"),
               parallax = n("camera.parallax_deg");
    if (range) text += ", the canopy at a median " + Fixed(*range, 2) + " m";
    if (baseline) text += ", " + Fixed(*baseline, 3) + " m moved between frames";
    if (parallax) {
      text += " (a parallax of " + Fixed(*parallax, 1) +
              "° between two views: the smaller, the more a pixel of matching error costs in depth)";
    }
    notes.push_back(text + ".");
  }
  // The reconstruction: the real front end against the truth control, the best of each.
  std::optional<double> best_real, best_control;
  std::string best_real_method;
  for (const auto& [key, value] : m) {
    if (const auto row = MatchRow("recon.*.median_error_m", key)) {
      const auto x = NumberOf(m, key);
      if (x && (!best_real || *x < *best_real)) best_real = x, best_real_method = *row;
    }
    if (MatchRow("recon_control.*.median_error_m", key)) {
      const auto x = NumberOf(m, key);
      if (x && (!best_control || *x < *best_control)) best_control = x;
    }
  }
  if (best_real) {
    std::string text = "Reconstruction: the best median error on the real front end is " + Significant(1000.0 * *best_real) +
                       " mm (" + best_real_method + ")";
    if (best_control) {
      text += "; with exact correspondences (the truth control) the same methods reach " + Significant(1000.0 * *best_control) +
              " mm";
      // The blame goes to the matches only where the control is far better; else the geometry shares it.
      text += *best_control < 0.1 * *best_real ? ", so what is left comes from the matches, not from the triangulation"
                                               : ", so the poses and the views' geometry, not only the matches, limit it";
    }
    notes.push_back(text + ". The share over 1 in counts each point's error against the true surface point it was matched on.");
  }
  if (const auto trees = n("volumetry.trees"), fully = n("volumetry.canopies_scored"),
      partly = n("volumetry.canopies_partly_seen");
      trees && fully && partly) {
    std::string text = "Volumetry: " + Fixed(*trees, 0) + " trees, " + Fixed(*fully, 0) +
                       " seen from enough sides to score (≥ 90 % of 12 sectors around the trunk hold returns), " +
                       Fixed(*partly, 0) + " partly";
    if (const auto passes = n("real.passes")) text += ", in " + Fixed(*passes, 0) + (*passes == 1 ? " pass" : " passes");
    if (*partly > 0 && *fully == 0) {
      text +=
          ": every tree was scanned from one side only, so its hull misses the far half and the volume error measures the "
          "coverage, not the method";
    }
    notes.push_back(text + ".");
  }
  if (const auto ground = n("real.ground_points"); ground && *ground == 0) {
    notes.push_back("Ground: no return lay within 0.15 m of the ground plane, so its RMS and tilt are not measured (n/a).");
  }
  for (const auto& [key, value] : m) {
    if (MatchRow("tracking.*.features", key)) {
      notes.push_back("Tracking: " + value +
                      " features a tracker; each error is against the feature's true position in the frames where it "
                      "stays visible, and the common-pairs table holds every node tracker to the same nodes and frames.");
      break;
    }
  }
  if (const auto ripe = n("detection.shape.all.ripe.visible"), unripe = n("detection.shape.all.unripe.visible"); ripe && unripe) {
    notes.push_back(
        "Fruit detection: " + Fixed(*ripe + *unripe, 0) +
        " visible fruit instances (≥ 30 % of the disk in view) over the frames; each "
        "chance_* row places as many detections per frame uniformly: a detector is worth its F1 above its chance row.");
  }
  return notes;
}

Section RunSection(const fs::path& run, const fs::path& out_dir) {
  Section s;
  s.facts = ScenarioFacts(run);
  s.title = (s.facts.empty() ? run.filename().string() : s.facts.front().second) + " — run";
  s.facts.emplace_back("folder", run.string());
  const fs::path file = core::PathOf(run, core::files::kMetrics);  // none when no stage ran (an arm run's frames alone)
  const Metrics metrics = fs::exists(file) ? eval::FlattenMetrics(core::ReadFile(file), file.string()) : Metrics{};
  s.notes = StageNotes(metrics);
  s.tables = RunTables(metrics);
  s.figures = Figures(run, out_dir);
  return s;
}

Section SweepSection(const fs::path& sweep, const fs::path& out_dir) {
  const fs::path file = sweep / "summary.csv";
  const std::string text = core::ReadFile(file);
  core::LineCursor lines(text);
  std::string_view line;
  std::vector<std::vector<std::string>> rows;
  while (lines.Next(&line)) {
    if (!line.empty()) rows.push_back(core::CsvFields(line));
  }
  if (rows.empty() || rows[0].size() < 2 || rows[0][0] != "point" || rows[0][1] != "status") {
    throw core::InputError(core::Problem{file.string(), 1, 1, "", "not a summary.csv of 'grove sweep' (point,status,…)"});
  }
  for (size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != rows[0].size()) {
      throw core::InputError(
          core::Problem{file.string(), static_cast<int>(r + 1), 0, "",
                        "has " + std::to_string(rows[r].size()) + " fields, the header " + std::to_string(rows[0].size())});
    }
  }
  const std::vector<std::string>& header = rows[0];
  std::vector<size_t> params;
  for (size_t c = 2; c < header.size() && !IsMetricKey(header[c]); ++c) params.push_back(c);
  Section s;
  int done = 0;
  for (size_t r = 1; r < rows.size(); ++r) done += rows[r][1] == "done" ? 1 : 0;
  for (size_t r = 1; r < rows.size() && s.facts.empty(); ++r) {
    if (rows[r][1] == "done") s.facts = ScenarioFacts(sweep / rows[r][0]);
  }
  s.title = (s.facts.empty() ? sweep.filename().string() : s.facts.front().second) + " — sweep";
  s.facts.emplace_back("folder", sweep.string());
  s.facts.emplace_back("points", std::to_string(done) + " done of " + std::to_string(rows.size() - 1));
  std::string swept;
  for (size_t c : params) swept += (swept.empty() ? "" : ", ") + header[c];
  if (!swept.empty()) s.facts.emplace_back("swept", swept);

  // One column per method and table: the table's first measure (the headline of headlines).
  std::vector<std::pair<std::string, size_t>> columns;
  for (const TableSpec& spec : HeadlineTables()) {
    for (size_t c = 2; c < header.size(); ++c) {
      if (const auto row = MatchRow(spec.columns.front().second, header[c])) {
        columns.emplace_back(*row + ": " + spec.columns.front().first, c);
      }
    }
  }
  for (const auto& [label, key] : HeadlineScalars()) {
    const auto it = std::find(header.begin(), header.end(), key);
    if (it != header.end()) columns.emplace_back(label, static_cast<size_t>(it - header.begin()));
  }
  Table t;
  for (size_t c : params) t.header.push_back(header[c]);
  for (const auto& [label, c] : columns) t.header.push_back(label);
  for (size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::string> row;
    for (size_t c : params) row.push_back(rows[r][c]);
    for (const auto& [label, c] : columns) row.push_back(rows[r][c].empty() ? "–" : Number(rows[r][c]));
    t.rows.push_back(std::move(row));
  }
  s.tables.emplace_back("Headline numbers by point (every metric is in summary.csv)", std::move(t));
  s.figures = Figures(sweep, out_dir);
  return s;
}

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

std::string VerdictCounts(const std::vector<ClaimResult>& claims) {
  std::map<Verdict, int> counts;
  for (const ClaimResult& c : claims) ++counts[c.verdict];
  std::string text;
  for (Verdict v : {Verdict::kReproduced, Verdict::kRefuted, Verdict::kInconclusive, Verdict::kNotMeasurable}) {
    text += (text.empty() ? "" : ", ") + std::to_string(counts[v]) + " " + VerdictName(v);
  }
  return text;
}

// The report's summary of the claims: one row each, the details on the claims page.
Section ClaimsSummary(const std::vector<ClaimResult>& claims, const fs::path& yaml) {
  Section s;
  s.title = "Dissertation claims";
  s.facts = {{"claims", yaml.string()}, {"verdicts", VerdictCounts(claims)}};
  Table t;
  t.header = {"claim", "chapter", "published", "testbed: mean ± 95 % (n)", "verdict"};
  for (const ClaimResult& c : claims) {
    t.rows.push_back(
        {c.id, std::to_string(c.chapter) + " (" + c.published_in + ")", c.published, Measured(c), VerdictName(c.verdict)});
  }
  s.tables.emplace_back(
      "Each claim of chapters 5–9 beside what the testbed measured (claims.md: the quotes, the tests and the conditions)",
      std::move(t));
  s.result_folder = false;
  return s;
}

// The claims page: one section a claim.
std::vector<Section> ClaimsPage(const std::vector<ClaimResult>& claims, const fs::path& yaml) {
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
      s.facts.emplace_back("testbed", Measured(c));
      s.facts.emplace_back("test", c.test + (c.unit.empty() ? "" : " " + c.unit));
      if (!c.test_reason.empty()) s.facts.emplace_back("why this test", c.test_reason);
    }
    if (!c.conditions.empty()) s.facts.emplace_back("conditions", c.conditions);
    s.result_folder = false;
    sections.push_back(std::move(s));
  }
  return sections;
}

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string Markdown(const std::vector<Section>& sections, const std::string& title) {
  std::ostringstream md;
  md << "# " << title << "\n\nMade by `grove report` (grove " << core::kVersion << ") from the run and sweep folders alone.\n";
  for (const Section& s : sections) {
    md << "\n## " << s.title << "\n\n";
    for (const auto& [label, value] : s.facts) md << "- " << label << ": `" << value << "`\n";
    if (!s.notes.empty()) md << "\n*What drives these numbers*\n\n";
    for (const std::string& note : s.notes) md << "- " << note << "\n";
    for (const auto& [caption, t] : s.tables) {
      md << "\n**" << caption << "**\n\n|";
      for (const std::string& h : t.header) md << " " << MarkdownCell(h) << " |";
      md << "\n|";
      for (size_t c = 0; c < t.header.size(); ++c) md << (c == 0 ? " --- |" : " ---: |");
      md << "\n";
      for (const auto& row : t.rows) {
        md << "|";
        for (const std::string& cell : row) md << " " << MarkdownCell(cell) << " |";
        md << "\n";
      }
    }
    if (s.tables.empty() && s.result_folder) md << "\nNo headline metrics in this folder.\n";
    for (const auto& [f, caption] : s.figures)
      md << "\n![" << f.stem().string() << "](" << f.string() << ")\n\n*" << caption << "*\n";
    if (!s.after.empty()) md << "\n" << s.after << "\n";
  }
  return md.str();
}

std::string Html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string HtmlPage(const std::vector<Section>& sections, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << Html(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em}"
    << "table{border-collapse:collapse;margin:.5em 0}th,td{border:1px solid #ccc;padding:.2em .5em}"
    << "td{text-align:right}td:first-child{text-align:left}figure{display:inline-block;vertical-align:top;margin:.5em;max-width:"
       "34em}"
    << "figcaption{font-size:.85em;color:#333}td.text{text-align:left;max-width:28em}"
    << "img{max-width:34em}code{background:#f4f4f4}</style>\n</head>\n<body>\n"
    << "<h1>" << Html(title) << "</h1>\n<p>Made by <code>grove report</code> (grove " << core::kVersion
    << ") from the run and sweep folders alone.</p>\n";
  for (const Section& s : sections) {
    h << "<h2>" << Html(s.title) << "</h2>\n<ul>\n";
    for (const auto& [label, value] : s.facts) h << "<li>" << Html(label) << ": <code>" << Html(value) << "</code></li>\n";
    h << "</ul>\n";
    if (!s.notes.empty()) h << "<p><em>What drives these numbers</em></p>\n<ul class=\"notes\">\n";
    for (const std::string& note : s.notes) h << "<li>" << Html(note) << "</li>\n";
    if (!s.notes.empty()) h << "</ul>\n";
    for (const auto& [caption, t] : s.tables) {
      h << "<table>\n<caption>" << Html(caption) << "</caption>\n<tr>";
      for (const std::string& c : t.header) h << "<th>" << Html(c) << "</th>";
      h << "</tr>\n";
      for (const auto& row : t.rows) {
        h << "<tr>";
        for (const std::string& cell : row) h << "<td>" << Html(cell) << "</td>";
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
    if (s.tables.empty() && s.result_folder) h << "<p>No headline metrics in this folder.</p>\n";
    for (const auto& [f, caption] : s.figures) {
      h << "<figure><img src=\"" << Html(f.string()) << "\" alt=\"" << Html(f.stem().string()) << "\"><figcaption>"
        << Html(caption) << "</figcaption></figure>\n";
    }
    if (!s.after.empty()) h << "<p>" << Html(s.after) << "</p>\n";
    h << s.view_html;
  }
  h << "</body>\n</html>\n";
  return h.str();
}

void Collect(const fs::path& dir, int depth, std::vector<fs::path>* found) {
  if (fs::exists(dir / "summary.csv") || core::Has(dir, core::files::kMetrics) || core::Has(dir, core::files::kScenario)) {
    found->push_back(dir);
    return;
  }
  if (depth == 0) return;
  std::vector<fs::path> children;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && entry.path().filename().string().rfind(".", 0) != 0) children.push_back(entry.path());
  }
  std::sort(children.begin(), children.end());
  for (const fs::path& child : children) Collect(child, depth - 1, found);
}

}  // namespace

std::vector<fs::path> FindResultFolders(const std::vector<fs::path>& dirs) {
  std::vector<fs::path> found;
  std::vector<core::Problem> problems;
  for (const fs::path& dir : dirs) {
    if (!fs::is_directory(dir)) {
      problems.push_back(core::Problem{dir.string(), 0, 0, "", "is not a folder"});
      continue;
    }
    const size_t before = found.size();
    Collect(dir, /*depth=*/4, &found);
    if (found.size() == before) {
      problems.push_back(core::Problem{dir.string(), 0, 0, "",
                                       "holds no run folder (metrics.json, scenario.yaml) or sweep folder (summary.csv)"});
    }
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
  return found;
}

ReportFiles WriteReport(const std::vector<fs::path>& folders, const fs::path& out_dir, const std::optional<fs::path>& claims) {
  ReportFiles r;
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  std::vector<Section> sections;
  std::string claims_md, claims_html;  // read first: a malformed claim leaves nothing behind
  if (claims) {
    const std::vector<ClaimResult> results = EvaluateClaims(*claims);
    r.claims = static_cast<int>(results.size());
    sections.push_back(ClaimsSummary(results, *claims));
    const std::vector<Section> page = ClaimsPage(results, *claims);
    claims_md = Markdown(page, "Dissertation claims, as the testbed measures them");
    claims_html = HtmlPage(page, "Dissertation claims, as the testbed measures them");
  }
  for (const fs::path& folder : folders) {
    const bool sweep = fs::exists(folder / "summary.csv");
    sections.push_back(sweep ? SweepSection(folder, out) : RunSection(folder, out));
    ++(sweep ? r.sweeps : r.runs);
  }
  const std::vector<std::string> views = WriteRunViewers(folders, out);  // once every folder was read
  const size_t first = claims ? 1 : 0;                                   // the claims' summary opens the report
  for (size_t i = 0; i < views.size(); ++i) sections[first + i].view_html = views[i];
  r.markdown = out_dir / "report.md", r.html = out_dir / "report.html";
  const std::string title = "Virtual Grove results";
  const std::string markdown = Markdown(sections, title), html = HtmlPage(sections, title);  // all made before any is written
  core::WriteFileAtomic(r.markdown, markdown);
  core::WriteFileAtomic(r.html, html);
  if (claims) {
    core::WriteFileAtomic(out_dir / "claims.md", claims_md);
    core::WriteFileAtomic(out_dir / "claims.html", claims_html);
  }
  return r;
}

}  // namespace grove::app

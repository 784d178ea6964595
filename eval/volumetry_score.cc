#include "eval/volumetry_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <tuple>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/recording.h"
#include "core/statistics.h"
#include "core/tum.h"

namespace grove::eval {
namespace {

// What the score needs of a true tree (truth/canopies.csv).
struct TrueTree {
  int tree = 0, row = -1;
  Eigen::Vector2d xy;
  double top_m = 0.0, envelope_m3 = 0.0, hull_m3 = 0.0;
  double footprint_radius_m = 0.0;
};

std::vector<TrueTree> ReadTrees(const std::filesystem::path& run_dir) {
  std::vector<TrueTree> out;
  for (const core::TrueCanopy& c : core::ReadTrueCanopies(run_dir)) {
    out.push_back(
        {c.tree, c.row, c.base.head<2>(), c.base.z() + c.height_m, c.volume_m3, c.hull_volume_m3, c.footprint_radius_m});
  }
  return out;
}

// The true LADAR position at t, linear between the poses of truth/ladar_poses.tum.
Eigen::Vector3d TrueAt(const std::vector<core::StampedPose>& poses, double t) {
  if (t <= poses.front().t_s) return poses.front().pose.translation;
  if (t >= poses.back().t_s) return poses.back().pose.translation;
  const auto it = std::upper_bound(poses.begin(), poses.end(), t, [](double v, const core::StampedPose& p) { return v < p.t_s; });
  const core::StampedPose &b = *it, &a = *(it - 1);
  const double u = (t - a.t_s) / (b.t_s - a.t_s);
  return a.pose.translation + u * (b.pose.translation - a.pose.translation);
}

}  // namespace

VolumeErrors SummariseVolumeErrors(const std::vector<double>& signed_pct) {
  VolumeErrors e;
  e.n = static_cast<int>(signed_pct.size());
  if (signed_pct.empty()) return e;
  std::vector<double> abs_pct;
  for (double v : signed_pct) abs_pct.push_back(std::abs(v)), e.mean_abs_pct += std::abs(v);
  e.mean_abs_pct /= e.n;
  e.median_pct = core::Median(signed_pct);
  e.median_abs_pct = core::Median(abs_pct);
  e.p95_abs_pct = core::Quantile(abs_pct, 0.95);
  e.max_abs_pct = *std::max_element(abs_pct.begin(), abs_pct.end());
  e.within_10pct_share =
      static_cast<double>(std::count_if(abs_pct.begin(), abs_pct.end(), [](double v) { return v <= 10.0; })) / e.n;
  return e;
}

namespace {

// What the returns saw of a true tree: azimuth and height coverage (see kFullySeenAzimuthCoverage).
std::pair<double, double> Coverage(const MeasuredCanopy& c, const TrueTree& t) {
  constexpr int kSectors = 12, kBands = 10;
  std::vector<int> sector(kSectors, 0);
  std::vector<bool> band(kBands, false);
  for (size_t i = 0; i < c.points_xy.size(); ++i) {
    const Eigen::Vector2d d = c.points_xy[i] - t.xy;
    if (d.norm() > 0.5 * t.footprint_radius_m) {
      const double azimuth = (std::atan2(d.y(), d.x()) + std::numbers::pi) / (2 * std::numbers::pi);  // 0 … 1
      ++sector[static_cast<size_t>(std::min(kSectors - 1, static_cast<int>(azimuth * kSectors)))];
    }
    if (i < c.heights_m.size() && c.heights_m[i] >= 0 && t.top_m > 0) {
      band[static_cast<size_t>(std::min(kBands - 1, static_cast<int>(c.heights_m[i] / t.top_m * kBands)))] = true;
    }
  }
  const int busiest = *std::max_element(sector.begin(), sector.end());
  const auto covered = std::count_if(sector.begin(), sector.end(), [&](int n) { return busiest > 0 && n >= 0.1 * busiest; });
  return {static_cast<double>(covered) / kSectors, static_cast<double>(std::count(band.begin(), band.end(), true)) / kBands};
}

double MeanAbsPct(const std::vector<double>& measured, const std::vector<double>& truth) {
  double sum = 0.0;
  for (size_t i = 0; i < measured.size(); ++i) sum += 100.0 * std::abs(measured[i] - truth[i]) / truth[i];
  return measured.empty() ? 0.0 : sum / static_cast<double>(measured.size());
}

}  // namespace

VolumetryScore ScoreVolumetry(const std::vector<MeasuredCanopy>& canopies, const std::vector<TimedPosition>& fixes,
                              const std::function<Eigen::Vector3d(double)>& spline, const std::filesystem::path& run_dir) {
  VolumetryScore s;
  s.has_truth = core::Has(run_dir, core::files::kTrueCanopies);
  const std::vector<TrueTree> truth = s.has_truth ? ReadTrees(run_dir) : std::vector<TrueTree>{};
  s.trees = static_cast<int>(truth.size());
  s.canopies = static_cast<int>(canopies.size());
  for (const TrueTree& t : truth) s.true_total_hull_m3 += t.hull_m3, s.true_total_envelope_m3 += t.envelope_m3;
  // Which trees each canopy holds: those nearest to at least a fifth of its returns.
  std::vector<std::vector<int>> held(canopies.size());
  std::vector<int> holders(truth.size(), 0);
  for (size_t c = 0; c < canopies.size(); ++c) {
    std::vector<int> count(truth.size(), 0);
    for (const Eigen::Vector2d& p : canopies[c].points_xy) {
      size_t best = 0;
      for (size_t t = 1; t < truth.size(); ++t) {
        if ((p - truth[t].xy).squaredNorm() < (p - truth[best].xy).squaredNorm()) best = t;
      }
      if (!truth.empty()) ++count[best];
    }
    for (size_t t = 0; t < truth.size(); ++t) {
      if (static_cast<size_t>(count[t]) >= std::max<size_t>(1, canopies[c].points_xy.size() / 5))
        held[c].push_back(static_cast<int>(t)), ++holders[t];
    }
  }
  std::vector<char> merged(truth.size(), 0);
  for (const auto& h : held) {
    if (h.size() > 1)
      for (int t : h) merged[static_cast<size_t>(t)] = 1;
  }
  for (size_t t = 0; t < truth.size(); ++t) {
    s.trees_found += holders[t] > 0;
    s.trees_split += holders[t] > 1;
    s.trees_merged += merged[t];
  }
  // One canopy, one tree, that tree in no other canopy: scored if fully seen, apart if not.
  std::map<std::string, std::vector<double>> measured, hull, envelope, signed_pct, signed_pct_partly;
  double height_sum = 0.0;
  for (size_t c = 0; c < canopies.size(); ++c) {
    CanopyRow row;
    row.canopy = static_cast<int>(c);
    row.trees_held = static_cast<int>(held[c].size());
    row.volume_m3 = canopies[c].volume_m3;
    row.height_m = canopies[c].height_m;
    row.width_m = canopies[c].width_m;
    if (held[c].size() == 1 && holders[static_cast<size_t>(held[c][0])] == 1) {
      const TrueTree& t = truth[static_cast<size_t>(held[c][0])];
      std::tie(row.azimuth_coverage, row.height_coverage) = Coverage(canopies[c], t);
      row.fully_seen = row.azimuth_coverage >= kFullySeenAzimuthCoverage;
      row.tree = t.tree, row.row = t.row, row.true_hull_m3 = t.hull_m3, row.true_envelope_m3 = t.envelope_m3,
      row.true_height_m = t.top_m;
      for (const auto& [method, v] : canopies[c].volume_m3) {
        const double same = SameDefinition(method, t.hull_m3, t.envelope_m3);
        (row.fully_seen ? signed_pct : signed_pct_partly)[method].push_back(100.0 * (v - same) / same);
        if (!row.fully_seen) continue;
        measured[method].push_back(v), hull[method].push_back(t.hull_m3), envelope[method].push_back(t.envelope_m3);
      }
      if (row.fully_seen) {
        height_sum += std::abs(row.height_m - t.top_m);
        s.height_error_max_m = std::max(s.height_error_max_m, std::abs(row.height_m - t.top_m));
        ++s.scored;
      } else {
        ++s.partly_seen;
      }
    }
    s.rows.push_back(row);
  }
  for (const auto& [method, v] : measured) {
    s.volume_error_pct_vs_hull[method] = MeanAbsPct(v, hull[method]);
    s.volume_error_pct_vs_envelope[method] = MeanAbsPct(v, envelope[method]);
  }
  for (const auto& [method, v] : signed_pct) {
    s.volume_errors[method] = SummariseVolumeErrors(v);
    s.volume_error_pct[method] = s.volume_errors[method].mean_abs_pct;  // vs the same definition
  }
  for (const auto& [method, v] : signed_pct_partly) s.volume_errors_partly_seen[method] = SummariseVolumeErrors(v);
  s.height_error_m = s.scored ? height_sum / s.scored : 0.0;
  // Path errors against the true LADAR positions.
  const auto poses = s.has_truth ? core::ReadPoses(run_dir, core::files::kTrueLadarPoses) : std::vector<core::StampedPose>{};
  if (!poses.empty()) {
    double raw2 = 0.0, spline2 = 0.0;
    for (const TimedPosition& f : fixes) {  // inside the truth's span: past its end it would be stale
      if (f.t_s < poses.front().t_s || f.t_s > poses.back().t_s) continue;
      raw2 += (f.p - TrueAt(poses, f.t_s)).squaredNorm();
      ++s.path_fixes_scored;
    }
    for (const core::StampedPose& p : poses) spline2 += (spline(p.t_s) - p.pose.translation).squaredNorm();
    s.path_ate_raw_m = s.path_fixes_scored ? std::sqrt(raw2 / s.path_fixes_scored) : 0.0;
    s.path_ate_spline_m = std::sqrt(spline2 / static_cast<double>(poses.size()));
  }
  return s;
}

std::string CanopyTableCsv(const VolumetryScore& s) {
  std::string out =
      "canopy,row,tree,trees_held,delaunay_m3,convex_hull_m3,alpha_shape_m3,height_m,true_hull_m3,true_envelope_m3,"
      "true_height_m,width_m,azimuth_coverage,height_coverage,seen\n";
  char line[360];
  for (const CanopyRow& r : s.rows) {
    const auto v = [&](const char* m) {
      const auto it = r.volume_m3.find(m);
      return it == r.volume_m3.end() ? 0.0 : it->second;
    };
    std::snprintf(line, sizeof(line), "%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%s\n", r.canopy, r.row,
                  r.tree, r.trees_held, v("delaunay"), v("convex_hull"), v("alpha_shape"), r.height_m, r.true_hull_m3,
                  r.true_envelope_m3, r.true_height_m, r.width_m, r.azimuth_coverage, r.height_coverage,
                  r.tree < 0     ? ""
                  : r.fully_seen ? "fully"
                                 : "partly");
    out += line;
  }
  return out;
}

std::vector<CanopyRow> ParseCanopyTable(const std::string& text, const std::string& file) {
  const core::CsvTable table = core::ParseCsv(text, file);
  const auto column = [&](const char* name) {
    const std::optional<size_t> c = table.Column(name);
    if (!c) throw core::InputError(core::Problem{file, 1, 0, name, "the canopy table has no such column"});
    return *c;
  };
  const size_t tree = column("tree"), seen = column("seen");
  std::vector<std::pair<std::string, size_t>> methods;
  for (const char* m : kVolumeMethods) methods.emplace_back(m, column((std::string(m) + "_m3").c_str()));
  std::vector<CanopyRow> rows;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    CanopyRow row;
    row.canopy = static_cast<int>(r);
    row.tree = static_cast<int>(core::CsvNumber(table, r, tree, file));
    row.fully_seen = table.rows[r][seen] == "fully";
    for (const auto& [method, c] : methods) row.volume_m3[method] = core::CsvNumber(table, r, c, file);
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {

double TrueOf(const core::TrueCanopy& t, TrueVolume against) {
  return against == TrueVolume::kEnvelope ? t.volume_m3 : t.hull_volume_m3;
}

// Signed errors (% of true) of `volume` over `trees`, and the mean-tree baseline's on the same trees.
struct Pairs {
  std::map<std::string, std::vector<double>> signed_pct;
  std::vector<double> mean_tree_pct;
};

VolumeSet Summarise(const Pairs& p, int trees) {
  VolumeSet s;
  s.trees = trees;
  for (const auto& [name, v] : p.signed_pct) s.errors[name] = SummariseVolumeErrors(v);
  s.mean_tree = SummariseVolumeErrors(p.mean_tree_pct);
  return s;
}

}  // namespace

TreeVolumeScore ScoreTreeVolumes(const std::vector<TreeEstimate>& estimates, const std::vector<core::TrueCanopy>& truth,
                                 TrueVolume against, const std::vector<CanopyRow>* built_in) {
  TreeVolumeScore s;
  s.against = against;
  s.trees = static_cast<int>(truth.size());
  s.estimates = static_cast<int>(estimates.size());
  std::map<int, size_t> by_number;  // tree number → index in truth
  for (size_t t = 0; t < truth.size(); ++t) by_number[truth[t].tree] = t;
  // The tree each estimate falls on (-1: none).
  std::vector<int> on(estimates.size(), -1);
  std::vector<int> count(truth.size(), 0);
  for (size_t e = 0; e < estimates.size(); ++e) {
    const TreeEstimate& est = estimates[e];
    if (est.xy) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t t = 0; t < truth.size(); ++t) {
        const double d = (*est.xy - truth[t].base.head<2>()).norm();
        if (d < best) best = d, on[e] = static_cast<int>(t);
      }
      if (on[e] >= 0 && best > truth[static_cast<size_t>(on[e])].footprint_radius_m) on[e] = -1;
    } else if (est.tree) {
      const auto it = by_number.find(*est.tree);
      if (it != by_number.end()) on[e] = static_cast<int>(it->second);
    }
    if (on[e] < 0) {
      ++s.unplaced;
    } else {
      ++count[static_cast<size_t>(on[e])];
    }
  }
  for (int n : count) s.shared_trees += n > 1, s.missed_trees += n == 0;
  double mean_true = 0.0;
  for (const core::TrueCanopy& t : truth) mean_true += TrueOf(t, against);
  if (!truth.empty()) mean_true /= static_cast<double>(truth.size());
  // The built-in's fully seen one-to-one canopies, by tree number.
  std::map<int, const CanopyRow*> built;
  if (built_in) {
    std::map<int, int> canopies_on;
    for (const CanopyRow& r : *built_in) ++canopies_on[r.tree];
    for (const CanopyRow& r : *built_in) {
      if (r.tree >= 0 && r.fully_seen && canopies_on[r.tree] == 1) built[r.tree] = &r;
    }
  }
  Pairs all, beside;
  std::vector<double> height_signed, height_abs;
  int beside_trees = 0;
  for (size_t e = 0; e < estimates.size(); ++e) {
    if (on[e] < 0 || count[static_cast<size_t>(on[e])] != 1) continue;
    ++s.one_to_one;
    const core::TrueCanopy& t = truth[static_cast<size_t>(on[e])];
    const double truth_v = TrueOf(t, against);
    const auto pct = [](double v, double truth) { return 100.0 * (v - truth) / truth; };
    for (const auto& [column, v] : estimates[e].volume_m3) all.signed_pct[column].push_back(pct(v, truth_v));
    all.mean_tree_pct.push_back(pct(mean_true, truth_v));
    if (estimates[e].height_m) {
      const double d = *estimates[e].height_m - t.height_m;
      height_signed.push_back(d), height_abs.push_back(std::abs(d));
    }
    const auto b = built.find(t.tree);
    if (b == built.end()) continue;
    ++beside_trees;
    for (const auto& [column, v] : estimates[e].volume_m3) beside.signed_pct[column].push_back(pct(v, truth_v));
    for (const auto& [method, v] : b->second->volume_m3) {
      beside.signed_pct[method].push_back(pct(v, SameDefinition(method, t.hull_volume_m3, t.volume_m3)));
    }
    beside.mean_tree_pct.push_back(pct(mean_true, truth_v));
  }
  s.all = Summarise(all, s.one_to_one);
  if (!height_signed.empty()) {
    s.height = HeightErrors{static_cast<int>(height_signed.size()), core::Median(height_signed), core::Median(height_abs),
                            core::Quantile(height_abs, 0.95)};
  }
  if (built_in) s.beside_built_in = Summarise(beside, beside_trees);
  return s;
}

}  // namespace grove::eval

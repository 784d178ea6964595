#include "eval/volumetry_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/tum.h"

namespace grove::eval {
namespace {

struct TrueCanopy {
  int tree = 0, row = -1;
  Eigen::Vector2d xy;
  double top_m = 0.0, envelope_m3 = 0.0, hull_m3 = 0.0;
};

std::vector<TrueCanopy> ReadCanopies(const std::filesystem::path& file) {
  std::istringstream in(core::ReadFile(file));
  std::string line;
  std::getline(in, line);
  std::vector<TrueCanopy> out;
  for (int n = 2; std::getline(in, line); ++n) {
    unsigned long id = 0;
    TrueCanopy c;
    double x = 0, y = 0, z = 0, h = 0, area = 0, radius = 0;
    const int fields = std::sscanf(line.c_str(), "%lu,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d", &id, &c.tree, &x, &y, &z,
                                   &h, &c.envelope_m3, &c.hull_m3, &area, &radius, &c.row);
    if (fields < 8) {
      throw core::InputError(core::Problem{file.string(), n, 0, "", "expected id,tree,x_m,y_m,z_base_m,height_m,volume_m3,hull_volume_m3,…"});
    }
    c.xy = Eigen::Vector2d(x, y);
    c.top_m = z + h;
    out.push_back(c);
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

double MeanAbsPct(const std::vector<double>& measured, const std::vector<double>& truth) {
  double sum = 0.0;
  for (size_t i = 0; i < measured.size(); ++i) sum += 100.0 * std::abs(measured[i] - truth[i]) / truth[i];
  return measured.empty() ? 0.0 : sum / static_cast<double>(measured.size());
}

}  // namespace

VolumetryScore ScoreVolumetry(const std::vector<MeasuredCanopy>& canopies, const std::vector<TimedPosition>& fixes,
                              const std::function<Eigen::Vector3d(double)>& spline,
                              const std::filesystem::path& run_dir) {
  VolumetryScore s;
  s.has_truth = std::filesystem::exists(run_dir / "truth/canopies.csv");
  const std::vector<TrueCanopy> truth = s.has_truth ? ReadCanopies(run_dir / "truth/canopies.csv") : std::vector<TrueCanopy>{};
  s.trees = static_cast<int>(truth.size());
  s.canopies = static_cast<int>(canopies.size());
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
      if (static_cast<size_t>(count[t]) >= std::max<size_t>(1, canopies[c].points_xy.size() / 5)) held[c].push_back(static_cast<int>(t)), ++holders[t];
    }
  }
  std::vector<char> merged(truth.size(), 0);
  for (const auto& h : held) {
    if (h.size() > 1) for (int t : h) merged[static_cast<size_t>(t)] = 1;
  }
  for (size_t t = 0; t < truth.size(); ++t) {
    s.trees_found += holders[t] > 0;
    s.trees_split += holders[t] > 1;
    s.trees_merged += merged[t];
  }
  // One canopy, one tree, that tree in no other canopy: scored.
  std::map<std::string, std::vector<double>> measured, hull, envelope;
  double height_sum = 0.0;
  for (size_t c = 0; c < canopies.size(); ++c) {
    CanopyRow row;
    row.canopy = static_cast<int>(c);
    row.trees_held = static_cast<int>(held[c].size());
    row.volume_m3 = canopies[c].volume_m3;
    row.height_m = canopies[c].height_m;
    row.width_m = canopies[c].width_m;
    if (held[c].size() == 1 && holders[static_cast<size_t>(held[c][0])] == 1) {
      const TrueCanopy& t = truth[static_cast<size_t>(held[c][0])];
      row.tree = t.tree, row.row = t.row, row.true_hull_m3 = t.hull_m3, row.true_envelope_m3 = t.envelope_m3, row.true_height_m = t.top_m;
      for (const auto& [method, v] : canopies[c].volume_m3) {
        measured[method].push_back(v), hull[method].push_back(t.hull_m3), envelope[method].push_back(t.envelope_m3);
      }
      height_sum += std::abs(row.height_m - t.top_m);
      ++s.scored;
    }
    s.rows.push_back(row);
  }
  for (const auto& [method, v] : measured) {
    s.volume_error_pct_vs_hull[method] = MeanAbsPct(v, hull[method]);
    s.volume_error_pct_vs_envelope[method] = MeanAbsPct(v, envelope[method]);
    // The alpha shape follows the concave envelope; the tetrahedra sum and the hull are convex.
    s.volume_error_pct[method] = method == "alpha_shape" ? s.volume_error_pct_vs_envelope[method]
                                                         : s.volume_error_pct_vs_hull[method];
  }
  s.height_error_m = s.scored ? height_sum / s.scored : 0.0;
  // Path errors against the true LADAR positions.
  const std::filesystem::path poses_file = run_dir / "truth/ladar_poses.tum";
  const auto poses = s.has_truth ? core::ParseTum(core::ReadFile(poses_file), poses_file.string()) : std::vector<core::StampedPose>{};
  if (!poses.empty()) {
    double raw2 = 0.0, spline2 = 0.0;
    for (const TimedPosition& f : fixes) raw2 += (f.p - TrueAt(poses, f.t_s)).squaredNorm();
    for (const core::StampedPose& p : poses) spline2 += (spline(p.t_s) - p.pose.translation).squaredNorm();
    s.path_ate_raw_m = fixes.empty() ? 0.0 : std::sqrt(raw2 / static_cast<double>(fixes.size()));
    s.path_ate_spline_m = std::sqrt(spline2 / static_cast<double>(poses.size()));
  }
  return s;
}

std::string CanopyTableCsv(const VolumetryScore& s) {
  std::string out = "canopy,row,tree,trees_held,delaunay_m3,convex_hull_m3,alpha_shape_m3,height_m,true_hull_m3,true_envelope_m3,true_height_m,width_m\n";
  char line[320];
  for (const CanopyRow& r : s.rows) {
    const auto v = [&](const char* m) { const auto it = r.volume_m3.find(m); return it == r.volume_m3.end() ? 0.0 : it->second; };
    std::snprintf(line, sizeof(line), "%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", r.canopy, r.row, r.tree, r.trees_held,
                  v("delaunay"), v("convex_hull"), v("alpha_shape"), r.height_m, r.true_hull_m3, r.true_envelope_m3,
                  r.true_height_m, r.width_m);
    out += line;
  }
  return out;
}

}  // namespace grove::eval

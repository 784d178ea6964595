#include "algos/volumetry/gps_path.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

namespace grove::algos {

SmoothingSpline::SmoothingSpline(const std::vector<double>& t, const std::vector<double>& y, double alpha)
    : t_(t), g_(y), gamma_(t.size(), 0.0) {
  const int n = static_cast<int>(t.size());
  if (n < 3) return;
  // Green & Silverman (1994) §2.3: (R + α QᵀQ) γ = Qᵀ y, g = y − α Q γ.
  std::vector<double> h(n - 1);
  for (int i = 0; i + 1 < n; ++i) h[i] = t[i + 1] - t[i];
  const int m = n - 2;
  Eigen::SparseMatrix<double> q(n, m), r(m, m);
  std::vector<Eigen::Triplet<double>> qt, rt;
  for (int j = 0; j < m; ++j) {  // interior knot j + 1
    qt.emplace_back(j, j, 1.0 / h[j]);
    qt.emplace_back(j + 1, j, -1.0 / h[j] - 1.0 / h[j + 1]);
    qt.emplace_back(j + 2, j, 1.0 / h[j + 1]);
    rt.emplace_back(j, j, (h[j] + h[j + 1]) / 3.0);
    if (j + 1 < m) rt.emplace_back(j, j + 1, h[j + 1] / 6.0), rt.emplace_back(j + 1, j, h[j + 1] / 6.0);
  }
  q.setFromTriplets(qt.begin(), qt.end());
  r.setFromTriplets(rt.begin(), rt.end());
  const Eigen::Map<const Eigen::VectorXd> yv(y.data(), n);
  const Eigen::SparseMatrix<double> a = r + alpha * Eigen::SparseMatrix<double>(q.transpose() * q);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  const Eigen::VectorXd gamma = solver.solve(q.transpose() * yv);
  const Eigen::VectorXd g = yv - alpha * (q * gamma);
  for (int i = 0; i < n; ++i) g_[i] = g[i];
  for (int j = 0; j < m; ++j) gamma_[j + 1] = gamma[j];
}

double SmoothingSpline::operator()(double t) const {
  const size_t n = t_.size();
  if (n == 0) return 0.0;
  if (n == 1) return g_[0];
  if (t <= t_.front()) return g_[0] + Derivative(t_.front()) * (t - t_.front());
  if (t >= t_.back()) return g_[n - 1] + Derivative(t_.back()) * (t - t_.back());
  const size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i], a = t - t_[i], b = t_[i + 1] - t;
  return (a * g_[i + 1] + b * g_[i]) / h - a * b / 6.0 * ((1.0 + a / h) * gamma_[i + 1] + (1.0 + b / h) * gamma_[i]);
}

double SmoothingSpline::Derivative(double t) const {
  const size_t n = t_.size();
  if (n < 2) return 0.0;
  // The cubic's own derivative on the interval holding t (the end intervals beyond the knots).
  const size_t i = t <= t_.front()  ? 0
                   : t >= t_.back() ? n - 2
                                    : static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double tc = std::clamp(t, t_[i], t_[i + 1]);
  const double h = t_[i + 1] - t_[i], a = tc - t_[i], b = t_[i + 1] - tc;
  return (g_[i + 1] - g_[i]) / h + ((3.0 * a * a - h * h) * gamma_[i + 1] - (3.0 * b * b - h * h) * gamma_[i]) / (6.0 * h);
}

std::vector<TimedFix> FixesInFrame(const std::vector<core::GnssFix>& fixes, const core::LocalFrame& frame,
                                   double utc_start_unix_s) {
  std::vector<TimedFix> out;
  for (const core::GnssFix& f : fixes) {
    out.push_back({f.unix_time_s - utc_start_unix_s, frame.ToEnu(f.position), f.quality});
  }
  std::stable_sort(out.begin(), out.end(), [](const TimedFix& a, const TimedFix& b) { return a.t_s < b.t_s; });
  // One fix per instant: a repeated time keeps the first.
  out.erase(std::unique(out.begin(), out.end(), [](const TimedFix& a, const TimedFix& b) { return b.t_s - a.t_s < 1e-9; }),
            out.end());
  return out;
}

double NominalFixSigma(int quality) {
  return quality == 4 ? 0.02 : quality == 5 ? 0.2 : quality == 2 ? 0.5 : 3.0;
}

GpsPath::GpsPath(const std::vector<TimedFix>& fixes, double sigma_m) {
  std::vector<double> t, x, y, z;
  double nominal2 = 0.0;
  for (const TimedFix& f : fixes) {
    t.push_back(f.t_s), x.push_back(f.enu.x()), y.push_back(f.enu.y()), z.push_back(f.enu.z());
    nominal2 += NominalFixSigma(f.quality) * NominalFixSigma(f.quality);
  }
  const double target = sigma_m >= 0 ? sigma_m : std::sqrt(nominal2 / std::max<size_t>(1, fixes.size()));
  const auto fit = [&](double alpha) {
    x_ = SmoothingSpline(t, x, alpha), y_ = SmoothingSpline(t, y, alpha), z_ = SmoothingSpline(t, z, alpha);
    double sum2 = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      sum2 += Eigen::Vector2d(x_(t[i]) - x[i], y_(t[i]) - y[i]).squaredNorm();  // horizontal, as σ is
    }
    return t.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(t.size()));
  };
  // The residual grows with α: bisect log α until it matches the target.
  double lo = -8.0, hi = 8.0;
  if (target <= 0.0 || fit(std::pow(10.0, lo)) >= target) {
    alpha_ = target <= 0.0 ? 0.0 : std::pow(10.0, lo);
  } else if (fit(std::pow(10.0, hi)) <= target) {
    alpha_ = std::pow(10.0, hi);
  } else {
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      (fit(std::pow(10.0, mid)) < target ? lo : hi) = mid;
    }
    alpha_ = std::pow(10.0, 0.5 * (lo + hi));
  }
  residual_rms_m_ = fit(alpha_);
}

Eigen::Vector3d GpsPath::Position(double t) const {
  return {x_(t), y_(t), z_(t)};
}

double GpsPath::Heading(double t) const {
  return std::atan2(y_.Derivative(t), x_.Derivative(t));
}

Eigen::Matrix3d RotationYxz(double a, double b, double c) {
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
  ry << std::cos(b), 0, -std::sin(b), 0, 1, 0, std::sin(b), 0, std::cos(b);
  rz << std::cos(c), std::sin(c), 0, -std::sin(c), std::cos(c), 0, 0, 0, 1;
  return ry * rx * rz;
}

core::Rigid3d WorldFromLadar(const GpsPath& path, double t_s, const Eigen::Matrix3d& vehicle_from_ladar_rotation) {
  // Eq 9-3 maps world coordinates into the vehicle's frame; its transpose places the vehicle.
  const Eigen::Matrix3d world_from_vehicle = RotationYxz(0.0, 0.0, path.Heading(t_s)).transpose();
  return core::Rigid3d(Eigen::Quaterniond(world_from_vehicle * vehicle_from_ladar_rotation), path.Position(t_s));
}

}  // namespace grove::algos

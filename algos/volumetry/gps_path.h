// The vehicle's path from its GPS fixes (dissertation ch. 9): NMEA → the grove's ENU frame → a
// cubic smoothing spline per axis through the fixes (the fixes are too sparse and too noisy to
// join directly), evaluated at every beam's time; the heading is the spline's tangent. The
// LADAR's orientation composes the heading with the mounting in the dissertation's YXZ
// convention (eq 9-3).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geodesy.h"
#include "core/nmea.h"
#include "core/pose.h"

namespace grove::algos {

// A cubic smoothing spline (Reinsch): minimises Σ (y_i − f(t_i))² + α ∫ f''² over natural cubic
// splines; α = 0 interpolates. Linear beyond the first and last knot.
class SmoothingSpline {
 public:
  SmoothingSpline() = default;
  // `t` strictly increasing; fewer than 3 knots: the line (or constant) through them.
  SmoothingSpline(const std::vector<double>& t, const std::vector<double>& y, double alpha);
  double operator()(double t) const;
  double Derivative(double t) const;

 private:
  std::vector<double> t_, g_, gamma_;  // knots, fitted values, second derivatives
};

struct TimedFix {
  double t_s = 0.0;  // on the LADAR's clock
  Eigen::Vector3d enu;
  int quality = 1;
};

// Fixes in the grove's ENU frame, timed on the recording's clock (t = unix − utc_start_unix_s).
std::vector<TimedFix> FixesInFrame(const std::vector<core::GnssFix>& fixes, const core::LocalFrame& frame,
                                   double utc_start_unix_s);

// The nominal horizontal σ of a fix by its GGA quality: RTK 0.02 m, differential 0.5 m, else 3 m.
double NominalFixSigma(int quality);

class GpsPath {
 public:
  // The smoothing is chosen so that the fixes' RMS residual matches `sigma_m` (the discrepancy
  // principle); sigma_m < 0 takes each fix's nominal σ, 0 interpolates the fixes.
  GpsPath(const std::vector<TimedFix>& fixes, double sigma_m);
  Eigen::Vector3d Position(double t_s) const;
  double Heading(double t_s) const;  // counter-clockwise from east, from the tangent
  double residual_rms_m() const { return residual_rms_m_; }
  double alpha() const { return alpha_; }

 private:
  SmoothingSpline x_, y_, z_;
  double residual_rms_m_ = 0.0, alpha_ = 0.0;
};

// Eq 9-3, R = Ry(β) Rx(α) Rz(γ) with the dissertation's (passive) matrices — its Rx has −sin β
// where −sin α belongs; fixed here. R maps world coordinates into the rotated frame.
Eigen::Matrix3d RotationYxz(double alpha_x, double beta_y, double gamma_z);

// world_from_ladar at time t: the spline's position (the antenna sits on the LADAR), the heading
// by eq 9-3 with no roll or pitch (the vehicle carries no IMU), then the LADAR's mounting rotation.
core::Rigid3d WorldFromLadar(const GpsPath& path, double t_s, const Eigen::Matrix3d& vehicle_from_ladar_rotation);

}  // namespace grove::algos

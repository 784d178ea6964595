// The one translation unit that includes Ceres.
#include "algos/recon/bundle_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/sphere_manifold.h>

#include <Eigen/Geometry>
#include <cmath>

namespace grove::algos {
namespace {

// A point in camera 1's frame seen in camera 1 (identity) or camera 2 (rotation q, translation
// baseline·d): the normalized residual scaled to px.
struct Reprojection {
  Eigen::Vector2d observed;
  double focal;
  double baseline;  // 0: the first camera

  template <typename T>
  bool operator()(const T* q, const T* d, const T* x, T* residual) const {
    Eigen::Map<const Eigen::Quaternion<T>> rotation(q);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> direction(d), point(x);
    const Eigen::Matrix<T, 3, 1> p =
        baseline == 0.0 ? Eigen::Matrix<T, 3, 1>(point) : Eigen::Matrix<T, 3, 1>(rotation * point + T(baseline) * direction);
    if (p.z() <= T(1e-9)) {  // behind the camera: a large constant, the step is refused
      residual[0] = residual[1] = T(1e6);
      return true;
    }
    residual[0] = T(focal) * (p.x() / p.z() - T(observed.x()));
    residual[1] = T(focal) * (p.y() / p.z() - T(observed.y()));
    return true;
  }
};

double RmsPx(ceres::Problem& problem, size_t residuals) {
  double cost = 0.0;
  ceres::Problem::EvaluateOptions o;
  o.apply_loss_function = false;
  problem.Evaluate(o, &cost, nullptr, nullptr, nullptr);
  return residuals ? std::sqrt(2.0 * cost / static_cast<double>(residuals)) : 0.0;
}

}  // namespace

BundleAdjustResult BundleAdjustPair(const core::Rigid3d& world_from_1, const core::Rigid3d& world_from_2,
                                    const std::vector<Eigen::Vector2d>& xn1, const std::vector<Eigen::Vector2d>& xn2,
                                    const std::vector<Eigen::Vector3d>& points, const BundleAdjustOptions& o) {
  BundleAdjustResult result;
  result.world_from_camera2 = world_from_2;
  const size_t n = points.size();
  if (n == 0 || xn1.size() != n || xn2.size() != n) return result;
  // Camera 2 relative to camera 1: x2 = R x1 + baseline · d.
  const core::Rigid3d c1_from_world = world_from_1.Inverse();
  const core::Rigid3d c2_from_c1 = world_from_2.Inverse() * world_from_1;
  const double baseline = c2_from_c1.translation.norm();
  if (!(baseline > 1e-9)) return result;
  Eigen::Quaterniond q = c2_from_c1.rotation;
  Eigen::Vector3d d = c2_from_c1.translation / baseline;
  std::vector<Eigen::Vector3d> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = c1_from_world * points[i];

  ceres::Problem problem;
  ceres::LossFunction* loss = new ceres::HuberLoss(o.huber_px);  // owned by the problem
  problem.AddParameterBlock(q.coeffs().data(), 4, new ceres::EigenQuaternionManifold);
  problem.AddParameterBlock(d.data(), 3, new ceres::SphereManifold<3>);
  for (size_t i = 0; i < n; ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reprojection, 2, 4, 3, 3>(new Reprojection{xn1[i], o.focal_px, 0.0}),
                             loss, q.coeffs().data(), d.data(), x[i].data());
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Reprojection, 2, 4, 3, 3>(new Reprojection{xn2[i], o.focal_px, baseline}), loss,
        q.coeffs().data(), d.data(), x[i].data());
  }
  if (!o.refine_pose) {
    problem.SetParameterBlockConstant(q.coeffs().data());
    problem.SetParameterBlockConstant(d.data());
  }
  result.initial_rms_px = RmsPx(problem, 4 * n);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = o.max_iterations;
  options.num_threads = 1;  // deterministic
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.final_rms_px = RmsPx(problem, 4 * n);
  const core::Rigid3d refined_c2_from_c1(q.normalized(), baseline * d);
  result.world_from_camera2 = world_from_1 * refined_c2_from_c1.Inverse();
  result.points.resize(n);
  result.in_front.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    result.points[i] = world_from_1 * x[i];
    result.in_front[i] = x[i].allFinite() && x[i].z() > 0 && (refined_c2_from_c1 * x[i]).z() > 0;
  }
  return result;
}

}  // namespace grove::algos

#include "algos/recon/eight_point.h"

#include "algos/recon/ransac.h"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <optional>

namespace grove::algos {
namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Hartley's normalization: centroid to the origin, mean distance √2.
Eigen::Matrix3d NormalizingTransform(const std::vector<Eigen::Vector2d>& x) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : x) centroid += p;
  centroid /= static_cast<double>(x.size());
  double mean = 0.0;
  for (const auto& p : x) mean += (p - centroid).norm();
  mean /= static_cast<double>(x.size());
  const double s = mean > 0 ? std::sqrt(2.0) / mean : 1.0;
  Eigen::Matrix3d t;
  t << s, 0, -s * centroid.x(), 0, s, -s * centroid.y(), 0, 0, 1;
  return t;
}

// The homography x2 ~ H x1 by the normalized DLT (two rows per correspondence, SVD).
std::optional<Eigen::Matrix3d> FitHomography(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2) {
  const Eigen::Matrix3d t1 = NormalizingTransform(x1), t2 = NormalizingTransform(x2);
  Eigen::MatrixXd a(2 * x1.size(), 9);
  for (size_t i = 0; i < x1.size(); ++i) {
    const Eigen::Vector3d p = t1 * x1[i].homogeneous(), q = t2 * x2[i].homogeneous();
    const auto r = static_cast<Eigen::Index>(2 * i);
    a.row(r) << 0, 0, 0, -q.z() * p.transpose(), q.y() * p.transpose();
    a.row(r + 1) << q.z() * p.transpose(), 0, 0, 0, -q.x() * p.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  const Eigen::Matrix3d hm = t2.inverse() * hn * t1;
  if (!hm.allFinite() || std::abs(hm.determinant()) < 1e-15) return std::nullopt;
  return hm;
}

// Torr's GRIC: Σ min(e²/σ², λ3 (r − d)) + λ1 d n + λ2 k, with r = 4 (two image points), λ1 = ln r,
// λ2 = ln(r n), λ3 = 2; d the model's dimension (E: 3, H: 2) and k its parameters (E: 5, H: 8).
double Gric(const std::vector<double>& squared_errors, double sigma2, int d, int k) {
  const double n = static_cast<double>(squared_errors.size()), r = 4.0;
  double sum = 0.0;
  for (double e2 : squared_errors) sum += std::min(e2 / sigma2, 2.0 * (r - d));
  return sum + std::log(r) * d * n + std::log(r * n) * k;
}

// Whether a homography (a plane), or a pure rotation, explains the correspondences at least as well
// as the essential matrix does, by GRIC with the noise level estimated from E's residuals
// (robustly: 1.4826 × median). E overfits a pure turn through its free translation, so the turn
// is a model of its own, with 3 parameters instead of the homography's 8.
bool HomographyPreferred(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                         const Eigen::Matrix3d& essential) {
  const std::optional<Eigen::Matrix3d> h = FitHomography(x1, x2);
  if (!h) return false;
  const Eigen::Matrix3d h_inv = h->inverse();
  std::vector<double> e_errors, h_errors, magnitudes;
  for (size_t i = 0; i < x1.size(); ++i) {
    const double sampson = SampsonDistance(essential, x1[i], x2[i]);
    e_errors.push_back(sampson * sampson);
    magnitudes.push_back(sampson);
    const double forward = ((*h * x1[i].homogeneous()).hnormalized() - x2[i]).squaredNorm();
    const double backward = ((h_inv * x2[i].homogeneous()).hnormalized() - x1[i]).squaredNorm();
    // Half the mean transfer error: with noise σ in both images that is χ²(2) σ², the optimal
    // 2-dof residual, as Sampson's distance is the optimal 1-dof one (χ²(1) σ²).
    h_errors.push_back(0.25 * (forward + backward));
  }
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() / 2), magnitudes.end());
  const double sigma = std::max(1.4826 * magnitudes[magnitudes.size() / 2], 1e-12);
  // A pure turn is the homography H = R (3 parameters): Kabsch on the bearing vectors.
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < x1.size(); ++i) cross += x2[i].homogeneous().normalized() * x1[i].homogeneous().normalized().transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  flip(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d turn = svd.matrixU() * flip * svd.matrixV().transpose();
  std::vector<double> r_errors;
  for (size_t i = 0; i < x1.size(); ++i) {
    const double forward = ((turn * x1[i].homogeneous()).hnormalized() - x2[i]).squaredNorm();
    const double backward = ((turn.transpose() * x2[i].homogeneous()).hnormalized() - x1[i]).squaredNorm();
    r_errors.push_back(0.25 * (forward + backward));
  }
  const double s2 = sigma * sigma;
  return std::min(Gric(h_errors, s2, 2, 8), Gric(r_errors, s2, 2, 3)) <= Gric(e_errors, s2, 3, 5);
}

// λ1, λ2 > 0 for x2 λ2 = λ1 R x1 + T, by least squares on [R x1, −x2] [λ1 λ2]ᵀ = −T.
bool InFront(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2) {
  Eigen::Matrix<double, 3, 2> a;
  a.col(0) = r * x1.homogeneous();
  a.col(1) = -x2.homogeneous();
  const Eigen::Vector2d lambda = a.colPivHouseholderQr().solve(-t);
  return lambda.x() > 0 && lambda.y() > 0;
}

}  // namespace

std::optional<Eigen::Matrix3d> EstimateEssential(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                                                 bool hartley_normalization, double degeneracy_ratio) {
  const size_t n = x1.size();
  if (n < 8 || x2.size() != n) return std::nullopt;
  const Eigen::Matrix3d t1 = hartley_normalization ? NormalizingTransform(x1) : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d t2 = hartley_normalization ? NormalizingTransform(x2) : Eigen::Matrix3d::Identity();
  // 2-27: one row m1 ⊗ m2 per correspondence against E stacked column by column.
  Eigen::MatrixXd a(n, 9);
  for (size_t j = 0; j < n; ++j) {
    const Eigen::Vector3d m1 = t1 * x1[j].homogeneous(), m2 = t2 * x2[j].homogeneous();
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) a(static_cast<Eigen::Index>(j), 3 * c + r) = m1[c] * m2[r];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd sigma = svd.singularValues();
  // Two or more (near-)zero singular values: the solution is not unique.
  if (sigma.size() < 8 || sigma[7] < degeneracy_ratio * sigma[0]) return std::nullopt;
  const Eigen::VectorXd es = svd.matrixV().col(8);
  Eigen::Matrix3d e;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) e(r, c) = es[3 * c + r];
  e = t2.transpose() * e * t1;
  // 2-29: the nearest essential matrix, singular values (1, 1, 0).
  Eigen::JacobiSVD<Eigen::Matrix3d> esvd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return Eigen::Matrix3d(esvd.matrixU() * Eigen::Vector3d(1, 1, 0).asDiagonal() * esvd.matrixV().transpose());
}

std::array<std::pair<Eigen::Matrix3d, Eigen::Vector3d>, 4> EssentialCandidates(const Eigen::Matrix3d& essential) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(essential, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  if (u.determinant() < 0) u = -u;  // E is known up to sign: keep U, V proper rotations
  if (v.determinant() < 0) v = -v;
  Eigen::Matrix3d w;  // R_z(π/2)
  w << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Matrix3d ra = u * w.transpose() * v.transpose(), rb = u * w * v.transpose();
  const Eigen::Vector3d t = u.col(2);
  return {{{ra, t}, {ra, -t}, {rb, t}, {rb, -t}}};
}

std::optional<Structure> SolveStructure(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                                        const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  // Block j of M: a_j = x̂2 R x1 in column j, b_j = x̂2 T in the last column. MᵀM is an arrowhead:
  // diag(|a_j|²) bordered by c_j = a_j·b_j and B = Σ|b_j|². Its smallest eigenvalue μ solves the
  // secular equation B − μ − Σ c_j² / (|a_j|² − μ) = 0 below min |a_j|², and then
  // λ_j = −γ c_j / (|a_j|² − μ).
  const size_t n = x1.size();
  std::vector<double> aa(n), c(n), bb(n);
  double b = 0.0, min_aa = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < n; ++j) {
    const Eigen::Matrix3d x2hat = Hat(x2[j].homogeneous());
    const Eigen::Vector3d aj = x2hat * rotation * x1[j].homogeneous(), bj = x2hat * translation;
    aa[j] = aj.squaredNorm();
    c[j] = aj.dot(bj);
    bb[j] = bj.squaredNorm();
    b += bb[j];
    min_aa = std::min(min_aa, aa[j]);
  }
  if (!(min_aa > 1e-300) || !(b > 0.0)) return std::nullopt;  // a point on the baseline, or no baseline
  const auto secular = [&](double mu) {
    double s = b - mu;
    for (size_t j = 0; j < n; ++j) s -= c[j] * c[j] / (aa[j] - mu);
    return s;
  };
  // f is decreasing on [0, min_aa) from f(0) ≥ 0 to −∞: bisect for its root.
  double lo = 0.0, hi = min_aa;
  if (secular(0.0) <= 0.0) {
    hi = 0.0;
  } else {
    for (int iter = 0; iter < 200 && hi - lo > 1e-18 * std::max(1.0, min_aa); ++iter) {
      const double mid = 0.5 * (lo + hi);
      (secular(mid) > 0.0 ? lo : hi) = mid;
    }
  }
  const double mu = hi;
  Structure s;
  s.depths.resize(n);
  double norm2 = 1.0, residual2 = 0.0;  // γ = 1
  for (size_t j = 0; j < n; ++j) {
    const double lambda = -c[j] / (aa[j] - mu);
    s.depths[j] = lambda;
    norm2 += lambda * lambda;
    residual2 += aa[j] * lambda * lambda + 2.0 * c[j] * lambda + bb[j];  // |a_j λ_j + b_j|²
  }
  if (!std::isfinite(norm2)) return std::nullopt;
  s.residual = std::sqrt(std::max(residual2, 0.0) / norm2);
  return s;
}

double SampsonDistance(const Eigen::Matrix3d& e, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2) {
  const Eigen::Vector3d m1 = x1.homogeneous(), m2 = x2.homogeneous();
  const Eigen::Vector3d e1 = e * m1, e2 = e.transpose() * m2;
  const double r = m2.dot(e1);
  const double d = e1.x() * e1.x() + e1.y() * e1.y() + e2.x() * e2.x() + e2.y() * e2.y();
  return d > 0 ? std::abs(r) / std::sqrt(d) : std::numeric_limits<double>::infinity();
}

EightPointResult EightPoint(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                            const EightPointOptions& options) {
  EightPointResult result;
  if (x1.size() < 8 || x2.size() != x1.size()) return result;
  const std::optional<Eigen::Matrix3d> e = EstimateEssential(x1, x2, options.hartley_normalization, options.degeneracy_ratio);
  if (!e) {
    result.status = EightPointStatus::kDegenerate;
    return result;
  }
  result.essential = *e;
  if (options.model_selection && HomographyPreferred(x1, x2, *e)) {
    result.status = EightPointStatus::kPlanarOrRotation;
    return result;
  }
  const auto candidates = EssentialCandidates(*e);
  int best = -1;
  for (int k = 0; k < 4; ++k) {
    for (size_t j = 0; j < x1.size(); ++j)
      result.positive_depths[k] += InFront(candidates[k].first, candidates[k].second, x1[j], x2[j]);
    if (best < 0 || result.positive_depths[k] > result.positive_depths[best]) best = k;
  }
  if (result.positive_depths[best] == 0) {
    result.status = EightPointStatus::kNoPositiveDepth;
    return result;
  }
  result.chosen = best;
  result.rotation = candidates[best].first;
  const Eigen::Vector3d unit_t = candidates[best].second;
  const std::optional<Structure> structure = SolveStructure(x1, x2, result.rotation, unit_t);
  if (!structure) {
    result.status = EightPointStatus::kDegenerate;
    return result;
  }
  const double scale = options.baseline_m.value_or(1.0);
  result.translation = scale * unit_t;
  result.structure_residual = structure->residual;
  result.points_in_camera1.reserve(x1.size());
  for (size_t j = 0; j < x1.size(); ++j) result.points_in_camera1.push_back(scale * structure->depths[j] * x1[j].homogeneous());
  result.status = EightPointStatus::kOk;
  return result;
}

std::vector<Eigen::Matrix3d> EssentialEstimator::Estimate(const std::vector<Datum>& samples) const {
  std::vector<Eigen::Vector2d> a, b;
  for (const Datum& d : samples) a.push_back(d.first), b.push_back(d.second);
  const std::optional<Eigen::Matrix3d> e = EstimateEssential(a, b, hartley_normalization);
  if (!e) return {};
  return {*e};
}

double EssentialEstimator::Residual(const Eigen::Matrix3d& essential, const Datum& d) const {
  return SampsonDistance(essential, d.first, d.second);
}

EightPointResult EightPointRansac(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                                  const EightPointOptions& options, const RansacOptions& ransac, std::vector<char>* inlier_mask) {
  std::vector<EssentialEstimator::Datum> data;
  for (size_t i = 0; i < std::min(x1.size(), x2.size()); ++i) data.emplace_back(x1[i], x2[i]);
  EssentialEstimator estimator;
  estimator.hartley_normalization = options.hartley_normalization;
  const RansacReport<Eigen::Matrix3d> report = Ransac(estimator, data, ransac);
  inlier_mask->assign(data.size(), 0);
  if (!report.success) {
    EightPointResult r;
    r.status = data.size() < 8 ? EightPointStatus::kTooFewPoints : EightPointStatus::kDegenerate;
    return r;
  }
  *inlier_mask = report.inlier_mask;
  std::vector<Eigen::Vector2d> a, b;
  for (size_t i = 0; i < data.size(); ++i) {
    if (report.inlier_mask[i]) a.push_back(x1[i]), b.push_back(x2[i]);
  }
  return EightPoint(a, b, options);
}

}  // namespace grove::algos

// The 8-point algorithm as the dissertation writes it (eqs 2-26 … 2-36, after Ma et al. 2004):
// Kronecker rows m1 ⊗ m2 against the stacked essential matrix (2-27), its SVD, projection onto
// the essential space (2-29), the four (R, T) candidates of E and −E (2-28) resolved by positive
// depth, then the structure from M λ̄ = 0 (2-35, 2-36) with the scale set by a known baseline.
// Motion convention: x2 = R x1 + T, points in each camera's frame (camera2_from_camera1).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "algos/recon/ransac.h"

namespace grove::algos {

enum class EightPointStatus {
  kOk,
  kTooFewPoints,      // fewer than 8 correspondences
  kDegenerate,        // the epipolar system has a null space of more than one dimension: the
                      // points are coplanar, the camera only turned (no baseline), or too few in general
  kNoPositiveDepth,   // no candidate puts the points in front of both cameras
  kPlanarOrRotation,  // with noise: a homography explains the correspondences as well as E does
                      // (Torr's GRIC), so the points are coplanar or the camera only turned
};

struct EightPointOptions {
  bool hartley_normalization = true;  // centre and scale the coordinates before the SVD
  std::optional<double> baseline_m;   // |T| in metres, e.g. from the arm's reported motion; unit without
  double degeneracy_ratio = 1e-7;     // σ8 / σ1 of the Kronecker system below which it is degenerate
  bool model_selection = true;        // refuse scenes a homography explains as well (GRIC)
};

struct EightPointResult {
  EightPointStatus status = EightPointStatus::kTooFewPoints;
  Eigen::Matrix3d essential = Eigen::Matrix3d::Zero();  // projected onto the essential space, |E| = √2
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // scaled by the baseline (unit without)
  std::array<int, 4> positive_depths{0, 0, 0, 0};         // per candidate: correspondences in front of both cameras
  int chosen = -1;                                        // the candidate kept
  std::vector<Eigen::Vector3d> points_in_camera1;         // structure, λ1 x1, in the translation's units
  double structure_residual = 0.0;                        // the smallest singular value of M (2-36)
  bool ok() const { return status == EightPointStatus::kOk; }
};

// `x1`, `x2`: ideal normalized image coordinates (undistorted x/z, y/z) of the same points.
EightPointResult EightPoint(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                            const EightPointOptions& options = {});

// The essential matrix alone: eq 2-27's least-squares solution projected by 2-29. nullopt when
// degenerate (see kDegenerate) or with fewer than 8 points.
std::optional<Eigen::Matrix3d> EstimateEssential(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                                                 bool hartley_normalization, double degeneracy_ratio = 1e-7);

// The four motions that E and −E factor into (2-28): R ∈ {U Wᵀ Vᵀ, U W Vᵀ}, T = ±u3.
std::array<std::pair<Eigen::Matrix3d, Eigen::Vector3d>, 4> EssentialCandidates(const Eigen::Matrix3d& essential);

// Eqs 2-35/2-36: depths λ1 (in camera 1) and the scale γ as the unit null vector of M, with
// γ > 0. nullopt when γ vanishes (the translation is unobservable). Solved exactly through M's
// arrowhead normal matrix in O(n) instead of a dense SVD.
struct Structure {
  std::vector<double> depths;  // λ1 per correspondence, for γ = 1
  double residual = 0.0;       // the smallest singular value of M with ‖λ̄‖ = 1
};
std::optional<Structure> SolveStructure(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                                        const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

// The 8-point algorithm inside RANSAC: the essential matrix of the largest consensus (Sampson
// distance ≤ max_residual), then EightPoint on its inliers. `inlier_mask` marks them.
EightPointResult EightPointRansac(const std::vector<Eigen::Vector2d>& x1, const std::vector<Eigen::Vector2d>& x2,
                                  const EightPointOptions& options, const RansacOptions& ransac, std::vector<char>* inlier_mask);

// The epipolar estimator for Ransac(): 8 correspondences → E, residual = Sampson distance.
struct EssentialEstimator {
  using Datum = std::pair<Eigen::Vector2d, Eigen::Vector2d>;
  using Model = Eigen::Matrix3d;
  static constexpr size_t kMinNumSamples = 8;
  bool hartley_normalization = true;
  std::vector<Model> Estimate(const std::vector<Datum>& samples) const;
  double Residual(const Model& essential, const Datum& d) const;
};

// Sampson's first-order distance of a correspondence to the epipolar constraint, in normalized units.
double SampsonDistance(const Eigen::Matrix3d& essential, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2);

}  // namespace grove::algos

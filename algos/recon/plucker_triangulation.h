// Plücker-line triangulation of one correspondence from two known camera poses (dissertation
// eqs 8-1 … 8-8): each feature's ray is the line from its camera centre T through P = R p + T
// (8-2, 8-3); the point is where the two lines meet or, when they miss, the midpoint of their
// common normal (8-6 … 8-8). Eq 8-4 as typeset drops the intersection's component along S12
// and slips signs; for lines that meet, the common normal's midpoint is that intersection, so
// one derivation (core's A-13) serves both cases.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/pose.h"

namespace grove::algos {

enum class TriangulationStatus {
  kOk,
  kNearParallel,  // rays closer to parallel than min_angle_deg: depth is unobservable
  kBehindCamera,  // the nearest points lie behind a camera
};

struct PluckerOptions {
  double min_angle_deg = 0.5;  // smallest angle between the rays
};

struct TriangulatedPoint {
  TriangulationStatus status = TriangulationStatus::kNearParallel;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world frame (only meaningful when kOk)
  double gap_m = 0.0;                               // d of eq 8-7: how far the rays miss each other
  double angle_rad = 0.0;                           // θ of eq 8-5
  bool ok() const { return status == TriangulationStatus::kOk; }
};

// `xn1`, `xn2`: ideal normalized image coordinates (undistorted x/z, y/z) of the feature in
// each camera; poses map camera to world.
TriangulatedPoint TriangulatePlucker(const core::Rigid3d& world_from_camera1, const Eigen::Vector2d& xn1,
                                     const core::Rigid3d& world_from_camera2, const Eigen::Vector2d& xn2,
                                     const PluckerOptions& options = {});

// The same from N ≥ 2 views (a track): the point nearest all N Plücker lines {S_i ; S0L_i} in the
// least-squares sense, Σ |x × S_i − S0L_i|² minimal — for two lines the midpoint of their common
// normal (8-8), so the two-view result is the N = 2 case. gap_m: the RMS distance to the lines;
// angle_rad: the widest angle between any two rays (near-parallel below min_angle_deg); behind a
// camera when the point lies behind any of them.
TriangulatedPoint TriangulatePluckerViews(const std::vector<core::Rigid3d>& world_from_camera,
                                          const std::vector<Eigen::Vector2d>& xn, const PluckerOptions& options = {});

}  // namespace grove::algos

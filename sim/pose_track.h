// A trajectory sampled on the simulation's fixed-step clock: poses at increasing times, read
// back at any time by interpolation (slerp and linear), clamped at the ends. Thread-safe to read.
#pragma once

#include <vector>

#include "core/pose.h"

namespace grove::sim {

class PoseTrack {
 public:
  void Add(double t_s, const core::Rigid3d& pose);  // t_s after the last one
  core::Rigid3d At(double t_s) const;
  double end_s() const { return times_.empty() ? 0.0 : times_.back(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<core::Rigid3d>& poses() const { return poses_; }

 private:
  std::vector<double> times_;
  std::vector<core::Rigid3d> poses_;
};

}  // namespace grove::sim

#include "sim/pose_track.h"

#include <algorithm>
#include <stdexcept>

namespace grove::sim {

void PoseTrack::Add(double t_s, const core::Rigid3d& pose) {
  if (!times_.empty() && !(t_s > times_.back())) throw std::logic_error("PoseTrack: times must increase");
  times_.push_back(t_s);
  poses_.push_back(pose);
}

core::Rigid3d PoseTrack::At(double t_s) const {
  if (times_.empty()) return core::Rigid3d();
  if (t_s <= times_.front()) return poses_.front();
  if (t_s >= times_.back()) return poses_.back();
  const size_t i = static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t_s) - times_.begin());
  const double a = times_[i - 1], b = times_[i];
  return core::Interpolate(poses_[i - 1], poses_[i], (t_s - a) / (b - a));
}

}  // namespace grove::sim

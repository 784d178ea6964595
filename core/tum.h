// Pose files in the TUM format, one pose a line: "t tx ty tz qx qy qz qw".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/pose.h"

namespace grove::core {

struct StampedPose {
  double t_s = 0.0;
  Rigid3d pose;
};

std::string TumLine(double t_s, const Rigid3d& pose);  // with "\n"

// Skips blank lines and '#' comments. Throws InputError naming file and line otherwise.
std::vector<StampedPose> ParseTum(std::string_view text, const std::string& file);

}  // namespace grove::core

#include "core/tum.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "core/file_io.h"

namespace grove::core {

std::string TumLine(double t_s, const Rigid3d& pose) {
  const Eigen::Quaterniond q = pose.rotation.w() < 0 ? Eigen::Quaterniond(-pose.rotation.coeffs()) : pose.rotation;
  char line[256];
  std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", t_s, pose.translation.x(), pose.translation.y(),
                pose.translation.z(), q.x(), q.y(), q.z(), q.w());
  return line;
}

std::vector<StampedPose> ParseTum(std::string_view text, const std::string& file) {
  std::vector<StampedPose> poses;
  LineCursor lines(text);
  std::string_view view;
  while (lines.Next(&view)) {
    const std::string line(view);
    const int line_number = lines.number();
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    double v[8];
    const char* p = line.c_str();
    for (int i = 0; i < 8; ++i) {
      char* next = nullptr;
      v[i] = std::strtod(p, &next);
      if (next == p || !std::isfinite(v[i])) {
        throw InputError(Problem{file, line_number, 0, "", "expected 8 numbers: t tx ty tz qx qy qz qw"});
      }
      p = next;
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw InputError(Problem{file, line_number, 0, "", "the quaternion is not unit length"});
    }
    poses.push_back({v[0], Rigid3d(q, Eigen::Vector3d(v[1], v[2], v[3]))});
  }
  return poses;
}

}  // namespace grove::core

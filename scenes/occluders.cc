#include "scenes/occluders.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/ids.h"
#include "core/rng.h"
#include "scenes/plant_parts.h"
#include "scenes/textures.h"

namespace grove::scenes {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStickRadius_m = 0.01;
constexpr double kTwigReach_m = 0.18;

}  // namespace

void OccluderOptions::Visit(core::FieldVisitor& v) {
  v.Real("spacing_m", spacing_m, 0.0, 100.0);
  v.Require(spacing_m == 0.0 || spacing_m >= 0.1, "spacing_m", "spacing_m must be 0 (no occluders) or at least 0.1");
  v.Real("offset_m", offset_m, 0.0, 50.0);
  v.Real("pivot_height_m", pivot_height_m, 0.1, 20.0);
  v.Real("length_m", length_m, 0.05, 10.0);
  v.Require(length_m < pivot_height_m, "length_m",
            "length_m must be shorter than pivot_height_m (the tip stays above the ground)");
  v.Integer("leaves", leaves, 0, static_cast<int>(core::kMaxInstance) - 1);
  v.Real("sway_amplitude_deg", sway_amplitude_deg, 0.0, 60.0);
  v.Real("sway_period_s", sway_period_s, 0.1, 100.0);
}

core::Rigid3d OccluderPose(const OccluderTruth& o, double t_s) {
  double angle[2];
  for (int k = 0; k < 2; ++k) angle[k] = o.amplitude_rad[k] * std::sin(2.0 * kPi * t_s / o.period_s[k] + o.phase_rad[k]);
  const Eigen::Quaterniond r = Eigen::Quaterniond(Eigen::AngleAxisd(angle[0], Eigen::Vector3d::UnitY())) *
                               Eigen::Quaterniond(Eigen::AngleAxisd(angle[1], Eigen::Vector3d::UnitX()));
  return core::Rigid3d(r, o.pivot - r * o.pivot);
}

std::vector<OccluderTruth> PlaceOccluders(const OccluderOptions& options, int rows, double row_spacing_m, double x0, double x1,
                                          std::uint64_t seed) {
  std::vector<OccluderTruth> out;
  if (options.spacing_m <= 0.0) return out;
  const int per_side = static_cast<int>(std::floor((x1 - x0) / options.spacing_m)) + 1;
  const long total = 2L * rows * per_side;
  if (total > static_cast<long>(core::kMaxTree)) {
    throw core::InputError(core::Problem{
        "", 0, 0, "grove.occluders.spacing_m",
        "the grove would need " + std::to_string(total) + " occluders, more than the id scheme's 4095; raise spacing_m"});
  }
  const double amplitude = options.sway_amplitude_deg * kPi / 180.0;
  for (int row = 0; row < rows; ++row) {
    for (int side : {-1, 1}) {
      for (int k = 0; k < per_side; ++k) {
        OccluderTruth o;
        o.number = static_cast<int>(out.size()) + 1;
        core::Rng rng = core::Rng::Stream(seed, "scenes.occluders", static_cast<std::uint64_t>(o.number));
        const double x = x0 + (k + 0.5) * options.spacing_m + rng.Uniform(-0.25, 0.25) * options.spacing_m;
        o.pivot = {x, row * row_spacing_m + side * options.offset_m, options.pivot_height_m};
        o.length_m = options.length_m;
        o.amplitude_rad[0] = amplitude;
        o.amplitude_rad[1] = amplitude / 3.0;
        for (int a = 0; a < 2; ++a) {
          o.period_s[a] = options.sway_period_s * rng.Uniform(0.8, 1.2);
          o.phase_rad[a] = rng.Uniform(0.0, 2.0 * kPi);
        }
        out.push_back(o);
      }
    }
  }
  return out;
}

Mesh OccluderStick(const OccluderTruth& o) {
  const Eigen::Vector3d foot = o.pivot - Eigen::Vector3d(0.0, 0.0, o.length_m);
  return MakeUprightCylinder(foot, kStickRadius_m, o.pivot.z(), 6,
                             core::MakeId(core::IdClass::kOccluder, static_cast<std::uint32_t>(o.number), 0));
}

Mesh OccluderLeaves(const OccluderTruth& o, int leaves, double leaf_length_m, std::uint64_t seed) {
  Mesh mesh;
  core::Rng rng = core::Rng::Stream(seed, "scenes.occluder_leaves", static_cast<std::uint64_t>(o.number));
  for (int k = 0; k < leaves; ++k) {
    const double below = o.length_m * rng.Uniform(0.15, 1.0);
    const double reach = kTwigReach_m * std::sqrt(rng.Uniform()), phi = rng.Uniform(0.0, 2.0 * kPi);
    const Eigen::Vector3d center = o.pivot + Eigen::Vector3d(reach * std::cos(phi), reach * std::sin(phi), -below);
    const Eigen::Vector3d normal = RandomUnitVector(rng);
    const Eigen::Vector3d axis = normal.unitOrthogonal();
    const double spin = rng.Uniform(0.0, 2.0 * kPi);
    const Eigen::Vector3d turned = Eigen::AngleAxisd(spin, normal) * axis;
    const int variant = rng.UniformInt(0, kLeafVariants - 1);
    AppendLeafQuad(
        center, normal, turned, leaf_length_m, variant,
        core::MakeId(core::IdClass::kOccluder, static_cast<std::uint32_t>(o.number), static_cast<std::uint32_t>(k + 1)), &mesh);
  }
  return mesh;
}

}  // namespace grove::scenes

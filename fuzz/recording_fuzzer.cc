// The Recording's own text files: ladar/scans.csv (core::ParseLadarScans), camera/intrinsics.yaml
// (core::ParseIntrinsics) and truth/panorama.yaml (core::ParsePanoramaYaml). The first byte picks
// the reader.
#include "core/panorama.h"
#include "core/recording.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = grove::fuzz::Text(data + 1, size - 1);
  grove::fuzz::Refuses([&] {
    if (data[0] % 3 == 0) {
      for (const grove::core::LadarBeam& b : grove::core::ParseLadarScans(text, "scans.csv")) {
        grove::fuzz::Finite(b.t_s, "time");
        grove::fuzz::Finite(b.angle_rad, "angle");
        grove::fuzz::Finite(b.elevation_rad, "elevation");
        grove::fuzz::Holds(std::isfinite(b.range_m) && b.range_m >= 0, "a range is negative or not finite");
      }
    } else if (data[0] % 3 == 1) {
      const grove::core::CameraModel m = grove::core::ParseIntrinsics(text, "intrinsics.yaml");
      grove::fuzz::Holds(m.width > 0 && m.height > 0, "the image size is not positive");
      for (double v : {m.fx, m.fy, m.cx, m.cy, m.skew}) grove::fuzz::Finite(v, "intrinsic");
      for (double k : m.distortion) grove::fuzz::Finite(k, "distortion coefficient");
    } else {
      const grove::core::PanoramaView v = grove::core::ParsePanoramaYaml(text, "panorama.yaml");
      grove::fuzz::Holds(v.width > 0 && v.height > 0, "the panorama size is not positive");
      for (double x : {v.px_per_m, v.depth_m, v.x0_m, v.y0_m}) grove::fuzz::Finite(x, "panorama field");
      grove::fuzz::Holds(std::abs(v.world_from_view.rotation.norm() - 1.0) < 1e-9, "the rotation is not a unit quaternion");
      for (int i = 0; i < 3; ++i) grove::fuzz::Finite(v.world_from_view.translation[i], "translation");
    }
  });
  return 0;
}

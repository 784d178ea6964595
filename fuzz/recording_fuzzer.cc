// The Recording's own text files: ladar/scans.csv (core::ParseLadarScans) and
// camera/intrinsics.yaml (core::ParseIntrinsics). The first byte picks the reader.
#include "core/recording.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = grove::fuzz::Text(data + 1, size - 1);
  grove::fuzz::Refuses([&] {
    if (data[0] % 2 == 0) {
      for (const grove::core::LadarBeam& b : grove::core::ParseLadarScans(text, "scans.csv")) {
        grove::fuzz::Finite(b.t_s, "time");
        grove::fuzz::Finite(b.angle_rad, "angle");
        grove::fuzz::Finite(b.elevation_rad, "elevation");
        grove::fuzz::Holds(std::isfinite(b.range_m) && b.range_m >= 0, "a range is negative or not finite");
      }
    } else {
      const grove::core::CameraModel m = grove::core::ParseIntrinsics(text, "intrinsics.yaml");
      grove::fuzz::Holds(m.width > 0 && m.height > 0, "the image size is not positive");
      for (double v : {m.fx, m.fy, m.cx, m.cy, m.skew}) grove::fuzz::Finite(v, "intrinsic");
      for (double k : m.distortion) grove::fuzz::Finite(k, "distortion coefficient");
    }
  });
  return 0;
}

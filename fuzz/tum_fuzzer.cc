// core::ParseTum: pose files (a robot's reported poses).
#include "core/tum.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    for (const grove::core::StampedPose& p : grove::core::ParseTum(grove::fuzz::Text(data, size), "fuzz.tum")) {
      grove::fuzz::Finite(p.t_s, "time");
      for (int i = 0; i < 3; ++i) grove::fuzz::Finite(p.pose.translation[i], "translation");
      grove::fuzz::Holds(std::abs(p.pose.rotation.norm() - 1.0) < 1e-9, "a rotation is not a unit quaternion");
    }
  });
  return 0;
}

// importers::ParseSickScans: SICK LMS-200 row scans as text.
#include "fuzz/fuzz_support.h"
#include "importers/sick_scans.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    const auto scans = grove::importers::ParseSickScans(grove::fuzz::Text(data, size), "fuzz.csv");
    for (const grove::importers::SickScan& s : scans) {
      grove::fuzz::Finite(s.along_row_m, "position along the row");
      grove::fuzz::Holds(s.angle_rad.size() == s.range_m.size(), "angles and ranges differ in number");
      grove::fuzz::Holds(s.angle_rad.size() == scans.front().angle_rad.size(), "scans differ in beam count");
      for (double a : s.angle_rad) grove::fuzz::Holds(std::abs(a) <= 1.5708 + 1e-9, "an angle is beyond +-pi/2");
      for (double r : s.range_m) grove::fuzz::Holds(std::isfinite(r) && r >= 0, "a range is negative or not finite");
    }
  });
  return 0;
}

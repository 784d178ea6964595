// core::ParseNmea: GGA/RMC sentences from a receiver's log.
#include "core/nmea.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    for (const grove::core::GnssFix& f : grove::core::ParseNmea(grove::fuzz::Text(data, size), "fuzz.nmea")) {
      grove::fuzz::Finite(f.unix_time_s, "time");
      grove::fuzz::Finite(f.position.lat_deg, "latitude");
      grove::fuzz::Finite(f.position.lon_deg, "longitude");
      grove::fuzz::Finite(f.position.alt_m, "altitude");
      if (f.hdop) grove::fuzz::Finite(*f.hdop, "HDOP");
      if (f.geoid_separation_m) grove::fuzz::Finite(*f.geoid_separation_m, "geoid separation");
      grove::fuzz::Finite(f.speed_mps, "speed");
      grove::fuzz::Finite(f.course_deg, "course");
    }
  });
  return 0;
}

// importers::ParseGnssTrack: a survey receiver's exported track.
#include "fuzz/fuzz_support.h"
#include "importers/gnss_track.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    const auto rows = grove::importers::ParseGnssTrack(grove::fuzz::Text(data, size), "fuzz.txt", 2.0);
    grove::fuzz::Holds(!rows.empty(), "an empty track was accepted");
    for (size_t i = 0; i < rows.size(); ++i) {
      for (double v : {rows[i].utc_time_of_day_s, rows[i].easting_m, rows[i].northing_m, rows[i].altitude_m}) {
        grove::fuzz::Finite(v, "track value");
      }
      grove::fuzz::Holds(i == 0 || rows[i].utc_s > rows[i - 1].utc_s, "the times do not increase");
    }
  });
  return 0;
}

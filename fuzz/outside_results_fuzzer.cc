// eval::ParseTreeVolumes and eval::ParseTracks: tree volumes (CSV, GeoJSON) and feature tracks
// (CSV) made elsewhere (grove score --kind volumes, tracks), the reader chosen by the input's
// first byte. What they accept is finite: volumes at least 0, positions, and tracks whose frames
// lie in the run and follow one another.
#include <cmath>
#include <string>

#include "eval/track_results.h"
#include "eval/volume_results.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text = grove::fuzz::Text(data + 1, size - 1);
  grove::fuzz::Refuses([&] {
    if (data[0] % 3 == 2) {
      for (const grove::eval::TrackToScore& t : grove::eval::ParseTracks(text, "t.csv", 50)) {
        grove::fuzz::Holds(
            !t.positions.empty() && t.first_frame >= 0 && t.first_frame + static_cast<int>(t.positions.size()) <= 50,
            "a track outside the run's frames accepted");
        for (const auto& p : t.positions) grove::fuzz::Holds(p.allFinite(), "a position that is not finite accepted");
      }
      return;
    }
    static const grove::core::LocalFrame frame(grove::core::Geodetic{29.64, -82.35, 30.0});
    const auto estimates = grove::eval::ParseTreeVolumes(text, data[0] % 3 == 0 ? "v.csv" : "v.geojson", frame);
    for (const grove::eval::TreeEstimate& e : estimates.trees) {
      grove::fuzz::Holds(e.xy.has_value() || e.tree.has_value(), "an estimate on no tree accepted");
      grove::fuzz::Holds(!e.xy || e.xy->allFinite(), "a position that is not finite accepted");
      grove::fuzz::Holds(!e.volume_m3.empty(), "an estimate without a volume accepted");
      for (const auto& [column, v] : e.volume_m3) grove::fuzz::Holds(std::isfinite(v) && v >= 0, "a bad volume accepted");
    }
  });
  return 0;
}

// A survey receiver's track as text (the Leica GPS1200+ export of the LFuji-air MTLS data): one
// fix a line, tab- or space-separated — UTC time of day as hhmmss.ss, a local time (s), UTM
// easting and northing (m), altitude (m) and a second time column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grove::importers {

struct TrackRow {
  int line = 0;                 // 1-based, in the file
  double utc_time_of_day_s = 0.0;
  double easting_m = 0.0, northing_m = 0.0, altitude_m = 0.0;
};

// Throws InputError naming the file, line and column for a line without six numbers, a time of day
// that is not hhmmss.ss, a time that does not increase, or a gap between fixes longer than
// `max_gap_s`; an empty track is an error too.
std::vector<TrackRow> ParseGnssTrack(const std::string& text, const std::string& file, double max_gap_s);
std::vector<TrackRow> ReadGnssTrack(const std::filesystem::path& file, double max_gap_s);

// hhmmss.ss → seconds of the day; negative when the text is no such time.
double TimeOfDaySeconds(double hhmmss);

}  // namespace grove::importers

// A survey receiver's track as text (the Leica GPS1200+ export of the LFuji-air MTLS data): one
// fix a line, tab- or space-separated — UTC time of day as hhmmss.ss, a local time (s), UTM
// easting and northing (m), altitude (m) and a second time column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grove::importers {

struct TrackRow {
  int line = 0;  // 1-based, in the file
  double utc_time_of_day_s = 0.0;
  double utc_s = 0.0;  // the time of day continued across midnight: a day more at each 00:00 crossed
  double easting_m = 0.0, northing_m = 0.0, altitude_m = 0.0;
};

// Throws InputError naming the file, line and column for a line without six numbers, a time of day
// that is not hhmmss.ss, a time that does not increase, or a gap between fixes longer than
// `max_gap_s`; an empty track is an error too. A time of day that falls by more than 12 h crosses
// 00:00 UTC (utc_s goes on); a UTF-8 byte-order mark and CR or CRLF line breaks are read as text.
std::vector<TrackRow> ParseGnssTrack(const std::string& text, const std::string& file, double max_gap_s);
std::vector<TrackRow> ReadGnssTrack(const std::filesystem::path& file, double max_gap_s);

// Fixes that imply an impossible speed. The track is cut wherever two consecutive fixes lie
// further apart than max_speed_m_s allows (3D: a jump in altitude counts); the piece with the most
// fixes is trusted, and the others are kept, walking out from it in time, wherever the step from
// the nearest kept fix to their first fix is possible, and dropped otherwise. So a lone wild fix,
// a burst of them or a wild start is dropped, and the track goes on where it comes back.
struct TrackGate {
  double max_speed_m_s = 10.0;
  double max_dropped_share = 0.05;  // dropping more refuses the track: it is not to be trusted
};

struct GatedTrack {
  std::vector<TrackRow> rows;      // the kept fixes, in order
  std::vector<int> dropped_lines;  // the file's lines of the dropped ones
};

// Throws InputError naming the file and the first dropped line when the dropped share exceeds
// gate.max_dropped_share.
GatedTrack GateTrack(const std::vector<TrackRow>& rows, const TrackGate& gate, const std::string& file);

// hhmmss.ss → seconds of the day; negative when the text is no such time.
double TimeOfDaySeconds(double hhmmss);

}  // namespace grove::importers

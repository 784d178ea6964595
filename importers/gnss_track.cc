#include "importers/gnss_track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "core/config.h"
#include "core/error.h"
#include "core/file_io.h"

namespace grove::importers {
namespace {
constexpr double kDay_s = 86400.0;
}  // namespace

double TimeOfDaySeconds(double hhmmss) {
  if (!(hhmmss >= 0.0 && hhmmss < 240000.0)) return -1.0;
  const int hh = static_cast<int>(hhmmss / 10000.0);
  const int mm = static_cast<int>(hhmmss / 100.0) % 100;
  const double ss = hhmmss - hh * 10000.0 - mm * 100.0;
  if (mm >= 60 || ss >= 60.0 + 1e-9) return -1.0;
  return hh * 3600.0 + mm * 60.0 + ss;
}

std::vector<TrackRow> ParseGnssTrack(const std::string& raw, const std::string& file, double max_gap_s) {
  std::vector<TrackRow> rows;
  const std::string text = core::PlainLines(raw);
  core::LineCursor lines(text);
  std::string_view view;
  while (lines.Next(&view)) {
    const std::string s(view);
    const int line = lines.number();
    if (s.find_first_not_of(" \t") == std::string::npos) continue;  // blank
    double v[6];
    int count = 0;
    const char* p = s.c_str();
    while (true) {
      while (*p == ' ' || *p == '\t') ++p;
      if (*p == '\0') break;
      char* after = nullptr;
      const double x = std::strtod(p, &after);
      const int column = static_cast<int>(p - s.c_str()) + 1;
      if (after == p || !(*after == '\0' || *after == ' ' || *after == '\t') || !std::isfinite(x)) {
        throw core::InputError(core::Problem{file, line, column, "", "expected a number"});
      }
      if (count < 6) v[count] = x;
      ++count;
      p = after;
    }
    if (count != 6) {
      throw core::InputError(core::Problem{file, line, 1, "",
                                           "expected 6 columns (utc hhmmss.ss, local s, easting m, northing m, "
                                           "altitude m, time s), found " +
                                               std::to_string(count)});
    }
    TrackRow r;
    r.line = line;
    r.utc_time_of_day_s = TimeOfDaySeconds(v[0]);
    if (r.utc_time_of_day_s < 0.0)
      throw core::InputError(core::Problem{file, line, 1, "", "the first column is not a UTC time hhmmss.ss"});
    r.easting_m = v[2], r.northing_m = v[3], r.altitude_m = v[4];
    // UTM's own ranges (a zone's easting, the northing from the equator or its false origin).
    for (const auto& [x, lo, hi, column, what] :
         {std::tuple{v[2], 0.0, 1e6, 3, "easting"}, std::tuple{v[3], 0.0, 1e7, 4, "northing"},
          std::tuple{v[4], -1e3, 1e4, 5, "altitude"}}) {
      if (x < lo || x > hi) {
        throw core::InputError(core::Problem{file, line, 1, "",
                                             std::string("column ") + std::to_string(column) + ", the " + what + ", is " +
                                                 core::FormatReal(x) + " m, outside [" + core::FormatReal(lo) + ", " +
                                                 core::FormatReal(hi) + "]"});
      }
    }
    r.utc_s = r.utc_time_of_day_s;
    if (!rows.empty()) {
      const double day = std::floor(rows.back().utc_s / kDay_s) * kDay_s;
      const bool crossed = rows.back().utc_time_of_day_s - r.utc_time_of_day_s > kDay_s / 2;  // 23:59:59 → 00:00:00
      r.utc_s = day + (crossed ? kDay_s : 0.0) + r.utc_time_of_day_s;
      const double dt = r.utc_s - rows.back().utc_s;
      char text_dt[160];
      if (!(dt > 0.0)) {
        std::snprintf(text_dt, sizeof(text_dt), "the time %.2f s of day does not follow line %d's %.2f s", r.utc_time_of_day_s,
                      rows.back().line, rows.back().utc_time_of_day_s);
        throw core::InputError(core::Problem{file, line, 1, "", text_dt});
      }
      if (dt > max_gap_s) {
        std::snprintf(text_dt, sizeof(text_dt),
                      "a gap of %.2f s after line %d (at most %.2f s allowed): the track has lost its fixes", dt,
                      rows.back().line, max_gap_s);
        throw core::InputError(core::Problem{file, line, 1, "", text_dt});
      }
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw core::InputError(core::Problem{file, 0, 0, "", "the track holds no fixes"});
  return rows;
}

GatedTrack GateTrack(const std::vector<TrackRow>& rows, const TrackGate& gate, const std::string& file) {
  const auto possible = [&](const TrackRow& a, const TrackRow& b) {
    const double dt = std::abs(b.utc_s - a.utc_s);
    const double d = std::sqrt(std::pow(b.easting_m - a.easting_m, 2) + std::pow(b.northing_m - a.northing_m, 2) +
                               std::pow(b.altitude_m - a.altitude_m, 2));
    return d <= gate.max_speed_m_s * dt;
  };
  // The pieces: [starts[p], starts[p + 1]).
  std::vector<size_t> starts = {0};
  for (size_t i = 1; i < rows.size(); ++i) {
    if (!possible(rows[i - 1], rows[i])) starts.push_back(i);
  }
  starts.push_back(rows.size());
  size_t trusted = 0;
  for (size_t p = 1; p + 1 < starts.size(); ++p) {
    if (starts[p + 1] - starts[p] > starts[trusted + 1] - starts[trusted]) trusted = p;
  }
  std::vector<bool> keep(rows.size(), false);
  for (size_t i = starts[trusted]; i < starts[trusted + 1]; ++i) keep[i] = true;
  size_t last = starts[trusted + 1] - 1;  // forward: the latest kept fix
  for (size_t p = trusted + 1; p + 1 < starts.size(); ++p) {
    if (!possible(rows[last], rows[starts[p]])) continue;
    for (size_t i = starts[p]; i < starts[p + 1]; ++i) keep[i] = true;
    last = starts[p + 1] - 1;
  }
  size_t first = starts[trusted];  // backward: the earliest kept fix
  for (size_t p = trusted; p-- > 0;) {
    if (!possible(rows[starts[p + 1] - 1], rows[first])) continue;
    for (size_t i = starts[p]; i < starts[p + 1]; ++i) keep[i] = true;
    first = starts[p];
  }
  GatedTrack out;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (keep[i]) {
      out.rows.push_back(rows[i]);
    } else {
      out.dropped_lines.push_back(rows[i].line);
    }
  }
  const double share = static_cast<double>(out.dropped_lines.size()) / static_cast<double>(std::max<size_t>(1, rows.size()));
  if (share > gate.max_dropped_share) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "%zu of %zu fixes imply more than %.1f m/s (%.1f %%, at most %.1f %% may be dropped): "
                  "the track is not to be trusted",
                  out.dropped_lines.size(), rows.size(), gate.max_speed_m_s, 100.0 * share, 100.0 * gate.max_dropped_share);
    throw core::InputError(core::Problem{file, out.dropped_lines.front(), 0, "", text});
  }
  return out;
}

std::vector<TrackRow> ReadGnssTrack(const std::filesystem::path& file, double max_gap_s) {
  return ParseGnssTrack(core::ReadFile(file, core::kMaxLogBytes), file.string(), max_gap_s);
}

}  // namespace grove::importers

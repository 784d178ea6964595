// NMEA 0183 GGA and RMC sentences: written by the GPS sensor, read back by the algorithms.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geodesy.h"

namespace grove::core {

struct GnssFix {
  double unix_time_s = 0.0;                  // UTC, seconds since 1970-01-01 (from RMC's date + GGA's time)
  bool has_date = false;                     // false when no RMC gave the date: unix_time_s is then the time of day
  Geodetic position;                         // ellipsoidal height: GGA's altitude (above the geoid) + separation
  std::optional<double> geoid_separation_m;  // GGA's N; none: empty, its altitude ellipsoidal
  int quality = 1;                           // GGA: 1 standalone, 2 differential, 4 RTK fixed, 5 RTK float
  std::optional<int> satellites;             // none where the log does not say: GGA's field left empty
  std::optional<double> hdop;
  double speed_mps = 0.0;   // RMC, over ground
  double course_deg = 0.0;  // RMC, clockwise from true north
};

// The two hex digits of the XOR of the characters between '$' and '*'.
std::string NmeaChecksum(std::string_view body);

// Whole sentences, "$GPGGA,…*HH\r\n" and "$GPRMC,…*HH\r\n". GGA's altitude is above the geoid,
// the ellipsoidal height less the separation, when the fix has one; else the ellipsoidal height
// with the separation field empty. Unknown satellites and HDOP are empty fields.
std::string FormatGga(const GnssFix& fix);
std::string FormatRmc(const GnssFix& fix);

// Reads GGA and RMC sentences (others are skipped), pairing them by time of day. Fixes of
// quality 0 carry no position and are dropped. Throws InputError naming `file` and the line
// for a bad checksum, a malformed field or a line that is not a sentence.
std::vector<GnssFix> ParseNmea(std::string_view text, const std::string& file);

}  // namespace grove::core

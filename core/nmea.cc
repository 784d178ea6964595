#include "core/nmea.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"

namespace grove::core {
namespace {

constexpr double kKnotsPerMps = 3600.0 / 1852.0;

std::string Sentence(const std::string& body) {
  return "$" + body + "*" + NmeaChecksum(body) + "\r\n";
}

// "hhmmss.ss" of the time of day, and "ddmmyy" of the date.
long long Centiseconds(double unix_time_s) {
  return std::llround(unix_time_s * 100.0);
}

std::string TimeOfDay(double unix_time_s) {
  const long long centis = Centiseconds(unix_time_s) % 8640000;
  char text[48];
  std::snprintf(text, sizeof(text), "%02lld%02lld%02lld.%02lld", centis / 360000, centis / 6000 % 60, centis / 100 % 60,
                centis % 100);
  return text;
}

std::string Date(double unix_time_s) {
  const std::time_t t = static_cast<std::time_t>(Centiseconds(unix_time_s) / 100);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::snprintf(text, sizeof(text), "%02d%02d%02d", utc.tm_mday, utc.tm_mon + 1, utc.tm_year % 100);
  return text;
}

// "ddmm.mmmmmmmm,N" / "dddmm.mmmmmmmm,W".
std::string Angle(double deg, int degree_digits, char positive, char negative) {
  const char hemisphere = deg >= 0 ? positive : negative;
  const double a = std::abs(deg);
  int whole = static_cast<int>(std::floor(a));
  double minutes = (a - whole) * 60.0;
  if (std::round(minutes * 1e8) >= 60.0 * 1e8) {  // 59.999999999 rounds up to the next degree
    ++whole;
    minutes = 0.0;
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%0*d%011.8f,%c", degree_digits, whole, minutes, hemisphere);
  return text;
}

std::vector<std::string_view> Split(std::string_view s) {
  std::vector<std::string_view> out;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == ',') {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

class LineReader {
 public:
  LineReader(const std::string& file, int line) : file_(file), line_(line) {}
  [[noreturn]] void Fail(const std::string& message) const { throw InputError(Problem{file_, line_, 0, "", message}); }
  double Number(std::string_view field, const char* what) const {
    double v = 0;
    auto [p, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (ec != std::errc() || p != field.data() + field.size() || field.empty() || !std::isfinite(v)) {
      Fail(std::string("malformed ") + what + " '" + std::string(field) + "'");
    }
    return v;
  }
  // A whole number in [0, max] (fix quality, satellites, date parts).
  int Count(std::string_view field, const char* what, int max) const {
    const double v = Number(field, what);
    if (!(v >= 0 && v <= max) || v != std::floor(v)) Fail(std::string("malformed ") + what + " '" + std::string(field) + "'");
    return static_cast<int>(v);
  }
  // ddmm.mmmm + hemisphere → signed degrees.
  double Coordinate(std::string_view value, std::string_view hemisphere, int degree_digits, const char* what) const {
    const bool digits_and_point = value.find_first_not_of("0123456789.") == std::string_view::npos;
    if (value.size() < static_cast<size_t>(degree_digits) + 2 || !digits_and_point) {
      Fail(std::string("malformed ") + what + " '" + std::string(value) + "'");
    }
    const double degrees = Number(value.substr(0, degree_digits), what);
    const double minutes = Number(value.substr(degree_digits), what);
    if (minutes >= 60.0) Fail(std::string(what) + " minutes must be below 60");
    const double v = degrees + minutes / 60.0;
    if (hemisphere == "S" || hemisphere == "W") return -v;
    if (hemisphere == "N" || hemisphere == "E") return v;
    Fail(std::string("malformed ") + what + " hemisphere '" + std::string(hemisphere) + "'");
  }
  double SecondsOfDay(std::string_view field) const {
    if (field.size() < 6) Fail("malformed UTC time '" + std::string(field) + "'");
    const double second = Number(field.substr(4), "UTC second");
    if (!(second >= 0 && second < 61)) Fail("malformed UTC second '" + std::string(field.substr(4)) + "'");
    return Count(field.substr(0, 2), "UTC hour", 23) * 3600.0 + Count(field.substr(2, 2), "UTC minute", 59) * 60.0 + second;
  }

 private:
  const std::string& file_;
  int line_;
};

// Days since 1970-01-01 of a proleptic Gregorian date (Howard Hinnant's algorithm).
long DaysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

}  // namespace

std::string NmeaChecksum(std::string_view body) {
  unsigned char sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  char text[3];
  std::snprintf(text, sizeof(text), "%02X", sum);
  return text;
}

std::string FormatGga(const GnssFix& f) {
  char sats[16] = "", hdop[32] = "", n[32] = "", tail[160];
  if (f.satellites) std::snprintf(sats, sizeof(sats), "%02d", *f.satellites);
  if (f.hdop) std::snprintf(hdop, sizeof(hdop), "%.1f", *f.hdop);
  if (f.geoid_separation_m) std::snprintf(n, sizeof(n), "%.3f", *f.geoid_separation_m);
  std::snprintf(tail, sizeof(tail), ",%d,%s,%s,%.3f,M,%s,M,,", f.quality, sats, hdop,
                f.position.alt_m - f.geoid_separation_m.value_or(0.0), n);
  return Sentence("GPGGA," + TimeOfDay(f.unix_time_s) + "," + Angle(f.position.lat_deg, 2, 'N', 'S') + "," +
                  Angle(f.position.lon_deg, 3, 'E', 'W') + tail);
}

std::string FormatRmc(const GnssFix& f) {
  char motion[64];
  std::snprintf(motion, sizeof(motion), ",%.3f,%.2f,", f.speed_mps * kKnotsPerMps, f.course_deg);
  const char* mode = f.quality == 4 || f.quality == 5 ? "R" : f.quality == 2 ? "D" : "A";
  return Sentence("GPRMC," + TimeOfDay(f.unix_time_s) + ",A," + Angle(f.position.lat_deg, 2, 'N', 'S') + "," +
                  Angle(f.position.lon_deg, 3, 'E', 'W') + motion + Date(f.unix_time_s) + ",,," + mode);
}

std::vector<GnssFix> ParseNmea(std::string_view text, const std::string& file) {
  std::vector<GnssFix> fixes;
  std::map<long, size_t> by_centisecond;  // time of day → index in fixes
  struct Rmc {
    double day_s;
    long days;
    double speed, course;
  };
  std::vector<Rmc> rmcs;
  LineCursor lines(text);
  std::string_view line;
  while (lines.Next(&line)) {
    if (line.empty()) continue;
    const LineReader r(file, lines.number());
    const size_t star = line.rfind('*');
    if (line[0] != '$' || star == std::string_view::npos || star + 3 != line.size()) {
      r.Fail("not an NMEA sentence ($…*HH)");
    }
    const std::string_view body = line.substr(1, star - 1);
    const std::string computed = NmeaChecksum(body);
    std::string given(line.substr(star + 1));
    for (char& c : given) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (computed != given) r.Fail("NMEA checksum mismatch: the sentence says " + given + ", its characters give " + computed);
    const std::vector<std::string_view> f = Split(body);
    if (f[0].size() != 5) continue;
    const std::string_view type = f[0].substr(2);
    if (type == "GGA") {
      if (f.size() < 15) r.Fail("GGA needs 15 fields, has " + std::to_string(f.size()));
      const int quality = f[6].empty() ? 0 : r.Count(f[6], "fix quality", 9);
      if (quality == 0 || f[2].empty()) continue;
      GnssFix fix;
      fix.unix_time_s = r.SecondsOfDay(f[1]);
      fix.position.lat_deg = r.Coordinate(f[2], f[3], 2, "latitude");
      fix.position.lon_deg = r.Coordinate(f[4], f[5], 3, "longitude");
      fix.quality = quality;
      if (!f[7].empty()) fix.satellites = r.Count(f[7], "satellite count", 999);
      if (!f[8].empty()) fix.hdop = r.Number(f[8], "HDOP");
      if (!f[11].empty()) fix.geoid_separation_m = r.Number(f[11], "geoid separation");
      fix.position.alt_m = r.Number(f[9], "altitude") + fix.geoid_separation_m.value_or(0.0);
      if (!std::isfinite(fix.position.alt_m)) r.Fail("altitude + geoid separation is not a finite height");
      by_centisecond[std::lround(fix.unix_time_s * 100.0)] = fixes.size();
      fixes.push_back(fix);
    } else if (type == "RMC") {
      if (f.size() < 10) r.Fail("RMC needs at least 10 fields, has " + std::to_string(f.size()));
      if (f[2] != "A" || f[9].size() != 6) continue;
      const int day = r.Count(f[9].substr(0, 2), "date", 99);
      const int month = r.Count(f[9].substr(2, 2), "date", 99);
      const int year = 2000 + r.Count(f[9].substr(4, 2), "date", 99);
      if (day < 1 || day > 31 || month < 1 || month > 12) r.Fail("malformed date '" + std::string(f[9]) + "'");
      rmcs.push_back({r.SecondsOfDay(f[1]), DaysFromCivil(year, month, day),
                      f[7].empty() ? 0.0 : r.Number(f[7], "speed") / kKnotsPerMps,
                      f[8].empty() ? 0.0 : r.Number(f[8], "course")});
    }
  }
  for (const Rmc& rmc : rmcs) {
    auto it = by_centisecond.find(std::lround(rmc.day_s * 100.0));
    if (it == by_centisecond.end()) continue;
    GnssFix& fix = fixes[it->second];
    fix.unix_time_s = static_cast<double>(rmc.days) * 86400.0 + rmc.day_s;
    fix.has_date = true;
    fix.speed_mps = rmc.speed;
    fix.course_deg = rmc.course;
  }
  return fixes;
}

}  // namespace grove::core

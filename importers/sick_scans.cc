#include "importers/sick_scans.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "core/config.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/recording.h"

namespace grove::importers {
namespace {

constexpr double kNoReturnMm = 8190.0;  // 8191 mm read along the beam, each coordinate rounded to the mm
constexpr double kMaxMm = 1e6;          // a coordinate past 1 km is no scanner's reading
constexpr double kMaxAlongRowM = 1e6;   // nor a position along a row past 1000 km
constexpr size_t kMaxBeams = 3600;      // one beam per 0.1° of a whole turn

// A decimal number (digits, a point, an exponent): strtod would also take hex and "inf".
bool DecimalAt(const char* p) {
  const char* q = p;
  if (*q == '+' || *q == '-') ++q;
  if (!((*q >= '0' && *q <= '9') || *q == '.')) return false;
  for (; *q && *q != ',' && *q != ' ' && *q != '\t'; ++q) {
    if (!((*q >= '0' && *q <= '9') || *q == '.' || *q == 'e' || *q == 'E' || *q == '+' || *q == '-')) return false;
  }
  return true;
}

}  // namespace

std::vector<SickScan> ParseSickScans(const std::string& text, const std::string& file) {
  std::vector<SickScan> scans;
  // Every scan has the first scan's beam count (checked as each scan ends).
  const auto check_last_scan = [&] {
    if (scans.size() < 2 || scans.back().range_m.size() == scans.front().range_m.size()) return;
    throw core::InputError(core::Problem{file, scans.back().first_line, 0, "",
                                         "this scan has " + std::to_string(scans.back().range_m.size()) + " beams, the first " +
                                             std::to_string(scans.front().range_m.size())});
  };
  const std::string plain = core::PlainLines(text);  // a byte-order mark, CR line breaks
  core::LineCursor lines(plain);
  std::string_view view;
  while (lines.Next(&view)) {
    const std::string s(view);
    if (s.find_first_not_of(" \t") == std::string::npos) continue;
    if (s.find('\0') != std::string::npos) {
      throw core::InputError(
          core::Problem{file, lines.number(), static_cast<int>(s.find('\0')) + 1, "", "a NUL byte: not a text line"});
    }
    double v[3];
    const char* p = s.c_str();
    for (int i = 0; i < 3; ++i) {
      char* end = nullptr;
      v[i] = DecimalAt(p) ? std::strtod(p, &end) : 0.0;
      const bool separated = end && (i < 2 ? *end == ',' : (*end == '\0' || *end == ' ' || *end == '\t' || *end == ','));
      const int column = static_cast<int>(p - s.c_str()) + 1;
      if (!end || end == p || !separated || !std::isfinite(v[i])) {
        throw core::InputError(
            core::Problem{file, lines.number(), column, "", "expected three comma-separated numbers: x mm, y mm, z m"});
      }
      if (std::abs(v[i]) > (i < 2 ? kMaxMm : kMaxAlongRowM)) {
        throw core::InputError(core::Problem{file, lines.number(), column, "",
                                             std::string(i == 0   ? "x"
                                                         : i == 1 ? "y"
                                                                  : "z") +
                                                 " is " + core::FormatReal(v[i]) +
                                                 (i < 2 ? " mm, beyond the 1 km a scanner reads" : " m, beyond 1000 km of row")});
      }
      p = end + (i < 2 ? 1 : 0);
    }
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == ',') ++p;
    if (*p != '\0')
      throw core::InputError(
          core::Problem{file, lines.number(), static_cast<int>(p - s.c_str()) + 1, "", "more than three columns"});
    if (v[0] < 0) {  // the scanner sweeps one side, from straight up to straight down
      throw core::InputError(
          core::Problem{file, lines.number(), 1, "", "x, the horizontal distance from the scanner, is negative"});
    }
    if (v[0] == 0) v[0] = 0;  // -0 too: straight down or up, not behind
    if (scans.empty() || v[2] != scans.back().along_row_m) {
      if (!scans.empty() && v[2] < scans.back().along_row_m) {
        char text_z[128];
        std::snprintf(text_z, sizeof(text_z), "the position %.6f m steps back along the row from %.6f m", v[2],
                      scans.back().along_row_m);
        throw core::InputError(core::Problem{file, lines.number(), 0, "", text_z});
      }
      check_last_scan();
      scans.push_back({v[2], {}, {}, lines.number()});
    }
    SickScan& scan = scans.back();
    if (scan.range_m.size() == kMaxBeams) {
      throw core::InputError(core::Problem{file, lines.number(), 0, "",
                                           "a scan of more than 3600 beams (one per 0.1° of a whole turn): does the third column "
                                           "give each scan's position along the row?"});
    }
    const bool none = std::hypot(v[0], v[1]) >= kNoReturnMm;
    const double up = v[1] == 0 ? 0.0 : -v[1];  // y grows toward the ground; level is +0, not −0
    scan.angle_rad.push_back(std::atan2(up, v[0]));
    scan.range_m.push_back(none ? kSickNoReturn_m : std::hypot(v[0], v[1]) * 1e-3);
  }
  if (scans.empty()) throw core::InputError(core::Problem{file, 0, 0, "", "no scans"});
  check_last_scan();
  return scans;
}

SickImportSummary ImportSickScans(const std::filesystem::path& csv, const std::filesystem::path& dir, double row_spacing_m) {
  const std::vector<SickScan> scans = ParseSickScans(core::ReadFile(csv, core::kMaxLogBytes), csv.string());
  SickImportSummary s;
  s.scans = static_cast<int>(scans.size());
  s.beams_per_scan = static_cast<int>(scans.front().range_m.size());
  s.row_length_m = scans.back().along_row_m - scans.front().along_row_m;
  core::LadarScansWriter out(/*with_elevation=*/false, /*range_decimals=*/4);  // the LMS-200's mm, and below
  std::vector<core::OdometryPosition> positions;
  std::optional<double> scanner_y;  // the alley's centre with a row spacing, else the log's line (not given)
  if (row_spacing_m > 0) scanner_y = -0.5 * row_spacing_m;
  for (size_t k = 0; k < scans.size(); ++k) {
    const double t = static_cast<double>(k);  // no clock in the log: a scan a second
    for (size_t b = 0; b < scans[k].range_m.size(); ++b) {
      double range = scans[k].range_m[b];
      const bool beyond = row_spacing_m > 0 && range < kSickNoReturn_m && range * std::cos(scans[k].angle_rad[b]) > row_spacing_m;
      if (beyond) range = kSickNoReturn_m, ++s.beyond_row;
      out.Add({t, static_cast<int>(k), static_cast<int>(b), scans[k].angle_rad[b], 0.0, range});
      s.returns += range < kSickNoReturn_m;
    }
    positions.push_back({t, scans[k].along_row_m, scanner_y, std::nullopt});
  }
  char yaml[768];  // numbers only: the path goes in quoted, whatever its length
  const int used = std::snprintf(yaml, sizeof(yaml),
                                 "sensor: {model: LMS-200, pattern: line_2d, no_return_m: %.3f}\n"
                                 "counts: {scans: %d, beams_per_scan: %d, returns: %ld, beyond_row: %ld}\n"
                                 "row_length_m: %.6f\n"
                                 "clock: a scan a second (the log has none); positions from the log, along +x\n"
                                 "located: false  # no origin: the log does not say where the row is, so no GIS layer\n",
                                 kSickNoReturn_m, s.scans, s.beams_per_scan, s.returns, s.beyond_row, s.row_length_m);
  if (row_spacing_m > 0) {
    std::snprintf(yaml + used, sizeof(yaml) - static_cast<size_t>(used),
                  "row_spacing_m: %.6f  # the scanner at the alley's centre, y = %.6f; the row's line at y = 0; "
                  "returns past the far alley's centre (beyond_row) dropped\n",
                  row_spacing_m, -0.5 * row_spacing_m);
  }
  out.Write(dir);
  core::WriteOdometry(dir, positions);
  const std::pair<std::string, std::string> source[] = {{"csv", csv.string()}};
  core::WriteImportRecord(dir, "sick-scans", source, yaml);
  return s;
}

}  // namespace grove::importers

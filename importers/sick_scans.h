// SICK LMS-200 scans along a row as text (the PROTOLIDAR package's LIDAR_data): one beam a line,
// comma-separated — x, the horizontal distance from the scanner (mm), y, the vertical offset from
// the scanner (mm), growing toward the ground (the log's ground is a level plane at y ≈ +880 mm;
// data/real/README.md), and z, the scanner's position along the row (m). A scan is the beams at
// one z, in the log from straight up to straight down; an out-of-range beam reads 8191 mm along
// its direction (y = ∓8191 straight up or down, each coordinate rounded to the mm otherwise).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grove::importers {

struct SickScan {
  double along_row_m = 0.0;
  std::vector<double> angle_rad;  // elevation: from the horizontal towards up, −π/2 … π/2 (atan2(−y, x))
  std::vector<double> range_m;    // 8.191 where nothing returned
  int first_line = 0;
};

inline constexpr double kSickNoReturn_m = 8.191;

// Throws InputError naming the file and line for a line without three numbers, a scan whose beam
// count differs from the first's or that steps backwards along the row.
std::vector<SickScan> ParseSickScans(const std::string& text, const std::string& file);

struct SickImportSummary {
  int scans = 0, beams_per_scan = 0;
  long returns = 0;     // beams short of the no-return reading (and, with a row spacing, of the gate)
  long beyond_row = 0;  // returns past the far alley's centre, dropped with a row spacing
  double row_length_m = 0.0;
};

// ladar/scans.csv (a line_2d scanner: the y–z plane, angle from +y, the canopy on the left; t_s =
// the scan's number, the log having no clock), odometry/positions.csv (t_s, x_m, y_m, z_m: the
// scanner moving along +x by its logged positions) and import.yaml under `recording_dir`.
// row_spacing_m > 0: the scanner drove the alley's centre, so it stands at y = −spacing/2 with the
// row's line at y = 0, and a return further than the spacing from it (past the far alley's
// centre: the next row, seen through gaps) is dropped as no return.
SickImportSummary ImportSickScans(const std::filesystem::path& csv, const std::filesystem::path& recording_dir,
                                  double row_spacing_m = 0.0);

}  // namespace grove::importers

// The geoid's height above the WGS84 ellipsoid (EGM96 on a 15′ grid, from Debian's proj-data:
// /usr/share/proj/egm96_15.gtx), so that NMEA's GGA can give the height above mean sea level and
// the geoid separation as a receiver does.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grove::core {

inline constexpr const char* kEgm96Gtx = "/usr/share/proj/egm96_15.gtx";

// A NOAA .gtx vertical grid: big-endian header (south latitude, west longitude, latitude and
// longitude steps in degrees, rows, columns) and rows × columns float32 heights, south to north,
// each row west to east.
class GeoidGrid {
 public:
  // Throws InputError naming `file` when it is unreadable or not a .gtx grid.
  static GeoidGrid Load(const std::filesystem::path& file);
  static GeoidGrid Parse(const std::string& bytes, const std::string& file);

  // N (m), bilinear between the four nearest nodes; longitude wraps when the grid spans 360°.
  // None outside the grid's latitudes or on a node that holds no value (−88.8888 in .gtx).
  std::optional<double> SeparationAt(double lat_deg, double lon_deg) const;

 private:
  double south_ = 0, west_ = 0, dlat_ = 1, dlon_ = 1;
  int rows_ = 0, cols_ = 0;
  bool wraps_ = false;
  std::vector<float> heights_;
};

// EGM96's N at a point from kEgm96Gtx, loaded once; none when proj-data is not installed.
std::optional<double> Egm96Separation(double lat_deg, double lon_deg);

}  // namespace grove::core

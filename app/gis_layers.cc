#include "app/gis_layers.h"

#include <gdal_frmts.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/file_io.h"

namespace grove::app {

void WriteGeoTiff(const std::filesystem::path& file, const algos::UtmGrid& grid, const std::string& unit,
                  const std::string& description) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALRegister_GTiff(); });
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw std::runtime_error("GDAL has no GTiff driver");
  // Built in GDAL's memory file system, then written atomically like every other output.
  const std::string memory = "/vsimem/grove_" + std::to_string(reinterpret_cast<std::uintptr_t>(&grid)) + ".tif";
  GDALDataset* ds = driver->Create(memory.c_str(), grid.width, grid.height, 1, GDT_Float32, nullptr);
  if (!ds) throw std::runtime_error("GDAL could not create " + memory);
  double transform[6] = {grid.west_m, grid.cell_m, 0.0, grid.north_m, 0.0, -grid.cell_m};
  ds->SetGeoTransform(transform);
  OGRSpatialReference srs;
  srs.importFromEPSG((grid.north ? 32600 : 32700) + grid.zone);  // WGS 84 / UTM
  ds->SetSpatialRef(&srs);
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(kGeoTiffNoData);
  band->SetUnitType(unit.c_str());
  band->SetDescription(description.c_str());
  std::vector<float> values = grid.values;
  for (float& v : values) v = std::isnan(v) ? kGeoTiffNoData : v;
  const CPLErr written =
      band->RasterIO(GF_Write, 0, 0, grid.width, grid.height, values.data(), grid.width, grid.height, GDT_Float32, 0, 0);
  GDALClose(ds);
  vsi_l_offset size = 0;
  GByte* bytes = VSIGetMemFileBuffer(memory.c_str(), &size, TRUE);  // TRUE: ours to free
  if (written != CE_None || !bytes) {
    CPLFree(bytes);
    throw std::runtime_error("GDAL could not write " + file.string());
  }
  const std::string contents(reinterpret_cast<const char*>(bytes), static_cast<size_t>(size));
  CPLFree(bytes);
  core::WriteFileAtomic(file, contents);
}

std::string CanopiesGeoJson(const std::vector<CanopyFeature>& canopies, const core::LocalFrame& frame) {
  nlohmann::ordered_json features = nlohmann::ordered_json::array();
  for (const CanopyFeature& c : canopies) {
    const core::Geodetic g = frame.ToGeodetic(Eigen::Vector3d(c.x_m, c.y_m, 0.0));
    const auto id = [](const auto& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr); };
    nlohmann::ordered_json properties = {{"canopy", c.canopy},
                                         {"row", id(c.row)},
                                         {"tree", id(c.tree)},
                                         {"convex_hull_m3", c.convex_hull_m3},
                                         {"delaunay_m3", c.delaunay_m3},
                                         {"alpha_shape_m3", c.alpha_shape_m3},
                                         {"height_m", c.height_m},
                                         {"width_m", c.width_m},
                                         {"azimuth_coverage", id(c.azimuth_coverage)},
                                         {"height_coverage", id(c.height_coverage)},
                                         {"points", c.points}};
    features.push_back({{"type", "Feature"},
                        {"id", c.canopy},
                        {"geometry", {{"type", "Point"}, {"coordinates", {g.lon_deg, g.lat_deg}}}},
                        {"properties", properties}});
  }
  const nlohmann::ordered_json collection = {{"type", "FeatureCollection"}, {"features", features}};
  return collection.dump(1) + "\n";
}

}  // namespace grove::app

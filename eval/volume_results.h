// Tree volumes estimated elsewhere, read for scoring (grove score --kind volumes): a CSV with a
// tree a row, or GeoJSON (RFC 7946: WGS 84 longitude, latitude) with a tree a feature.
#pragma once

#include <string>
#include <vector>

#include "core/geodesy.h"
#include "eval/volumetry_score.h"

namespace grove::eval {

struct TreeEstimates {
  std::vector<std::string> columns;  // the volume columns (names ending _m3), in the order first met
  std::vector<TreeEstimate> trees;
};

// CSV: a header naming x_m and y_m (or x and y: the grove's ENU frame, metres) or tree (the number
// truth/canopies.csv gives it), one volume column or more (a name ending _m3; names starting true_
// are the truth beside an estimate and left out) and height_m if it estimates heights; a volume
// cell left empty is not estimated. GeoJSON: a FeatureCollection of Point features (or Polygon:
// placed at its outer ring's mean), their properties' numbers named as the CSV's columns; `frame`
// turns its longitudes and latitudes into the grove's frame. Names are matched ignoring case.
// InputError naming the file and the line (CSV) or JSON path (GeoJSON) of what is not an
// estimate: no position and no tree, a volume that is negative or not a number, no volume at all.
TreeEstimates ParseTreeVolumes(const std::string& text, const std::string& file, const core::LocalFrame& frame);

}  // namespace grove::eval

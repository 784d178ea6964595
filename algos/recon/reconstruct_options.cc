// The reconstruction's options (pipeline.reconstruct): every key with its range and the checks
// across them.
#include <cmath>

#include "algos/recon/two_view_pipeline.h"

namespace grove::algos {

void ReconstructOptions::Visit(core::FieldVisitor& v) {
  v.Boolean("enabled", enabled);
  v.Choice("features", features);
  v.Section("guided", [&](core::FieldVisitor& s) { guided.Visit(s); });
  v.Section("unguided", [&](core::FieldVisitor& s) { unguided.Visit(s); });
  v.Real("pixel_noise_px", pixel_noise_px, 0.0, 50.0);
  v.Choice("pixel_noise", pixel_noise);
  v.Boolean("integer_pixels", integer_pixels);
  v.Boolean("mask_sky", mask_sky);
  v.Real("ransac_threshold_px", ransac_threshold_px, 0.01, 100.0);
  v.Boolean("eight_point_model_selection", eight_point_model_selection);
  v.Integer("max_pairs", max_pairs, 0, 100000);
  v.Integer("max_matches_per_pair", max_matches_per_pair, 0, 1000000);
  v.Require(max_matches_per_pair == 0 || max_matches_per_pair >= 8, "max_matches_per_pair",
            "must be 0 (all) or at least 8 (the 8-point algorithm's minimum)");
  v.Integer("truth_grid_px", truth_grid_px, 2, 256);
  v.Boolean("manage_points", manage_points);
  v.Real("max_reprojection_px", max_reprojection_px, 0.01, 1000.0);
  v.Real("surface_cell_m", surface_cell_m, 0.0, 10.0);
  v.Boolean("bundle_adjust", bundle_adjust);
  v.Real("ba_max_reprojection_px", ba_max_reprojection_px, 0.01, 1000.0);
  v.Boolean("truth_control", truth_control);
  v.Boolean("tracks", tracks);
  v.Require(!manage_points || features == FrontEnd::kHarris, "manage_points",
            "needs features: harris (points tracked by Lucas–Kanade)");
  v.Require(!truth_control || features != FrontEnd::kTruth, "truth_control",
            "is the truth features already: needs other features");
  v.Require(!tracks || features == FrontEnd::kPerMethod || features == FrontEnd::kGuided, "tracks",
            "chains guided matches: needs features: per_method or guided");
}

void ReconstructOptions::Validate() const {
  core::ValidateOptions(*this, "pipeline.reconstruct");
}

FrontEnd FrontEndOf(const ReconstructOptions& o, std::string_view method) {
  if (o.features != FrontEnd::kPerMethod) return o.features;
  const bool known_motion = method == "plucker" || method == "plucker_tracks" || method == "dlt" || method == "bundle_adjusted";
  return known_motion ? FrontEnd::kGuided : FrontEnd::kUnguided;
}

Detector DetectorOf(FrontEnd f) {
  if (f == FrontEnd::kSift) return Detector::kSift;
  if (f == FrontEnd::kOrb) return Detector::kOrb;
  return f == FrontEnd::kAkaze ? Detector::kAkaze : Detector::kHarris;
}

double AddedNoiseSigmaPx(const ReconstructOptions& o) {
  return o.pixel_noise == PixelNoise::kUniform ? o.pixel_noise_px / std::sqrt(3.0) : o.pixel_noise_px;
}

}  // namespace grove::algos

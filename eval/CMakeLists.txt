add_library(grove_eval
  camera_truth.cc
  metrics_json.cc
  mosaic_score.cc
  detection_score.cc
  image_similarity.cc
  recon_score.cc
  tracking_score.cc
  volumetry_score.cc
)
target_link_libraries(grove_eval PUBLIC grove_core)

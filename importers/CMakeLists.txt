# Real logs into Recordings: capture files and survey tracks decoded, nothing about truth.
add_library(grove_importers gnss_track.cc pcap.cc sick_scans.cc velodyne_import.cc vlp16.cc)
target_link_libraries(grove_importers PUBLIC grove_core)

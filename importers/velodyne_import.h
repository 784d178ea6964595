// A VLP-16 capture and a survey receiver's track made into a Recording that the volumetry reads
// exactly as it reads a simulated one: ladar/scans.csv (every return, on the track's clock, in
// the project's spinning-scanner convention) and gps/fixes.nmea (the track, moved from the antenna
// to the LiDAR, as GGA + RMC), with import.yaml saying what was read and assumed.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geodesy.h"
#include "importers/gnss_track.h"

namespace grove::importers {

struct VelodyneImportOptions {
  std::filesystem::path pcap, track;
  // From the GNSS antenna to the LiDAR, in the vehicle's frame (x along the travel, y left, z up).
  Eigen::Vector3d antenna_to_lidar_m = Eigen::Vector3d::Zero();
  int utm_zone = 31;
  bool north = true;
  double max_gap_s = 2.0;  // a longer gap between track fixes is an error
  TrackGate gate;          // fixes implying an impossible speed are dropped (see GateTrack)
};

struct VelodyneImportSummary {
  int data_packets = 0, position_packets = 0, other_records = 0;
  int reordered_packets = 0;       // data packets stamped before the one captured ahead of them
  int duplicate_packets = 0;       // data packets captured twice, kept once
  long firings = 0, returns = 0;   // returns: firings with a distance, written
  long outside_track = 0;          // returns before the track's first fix or after its last
  int scans = 0;                   // rotations (a scan ends where the azimuth wraps)
  int fixes = 0;                   // kept
  std::vector<int> dropped_lines;  // the track's lines dropped by the gate
  double utc_start_unix_s = 0.0;   // the Recording's clock: t = unix − this (the first fix)
  double duration_s = 0.0;         // of the LiDAR data on that clock
  core::Geodetic origin;           // the first fix (moved to the LiDAR)
};

// Writes ladar/scans.csv, gps/fixes.nmea and import.yaml under `recording_dir` (files written
// atomically). The capture's UTC date is the capturing host's; the LiDAR's time past the hour is
// placed in the hour nearest the host's stamp. Throws InputError for unreadable or malformed
// inputs, or a capture that holds no VLP-16 data or does not overlap the track. Packets out of the
// sensor's time order are put back in it, packets captured twice kept once (both counted in the
// summary and import.yaml); a stationary track with a horizontal antenna offset is refused (it
// gives no heading).
VelodyneImportSummary ImportVelodynePcap(const VelodyneImportOptions& options, const std::filesystem::path& recording_dir);

}  // namespace grove::importers

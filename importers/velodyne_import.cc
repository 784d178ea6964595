#include "importers/velodyne_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/pose.h"
#include "core/config.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/recording.h"
#include "core/geoid.h"
#include "core/nmea.h"
#include "importers/gnss_track.h"
#include "importers/pcap.h"
#include "importers/vlp16.h"

namespace grove::importers {
namespace {

constexpr double kHour_s = 3600.0, kDay_s = 86400.0;
constexpr double kHeadingWindow_s = 1.0;  // the track's heading: its displacement over ±this
constexpr double kMinSpeed_mps = 0.05;    // slower, the heading is kept from before

struct TrackFix {
  double unix_s;
  Eigen::Vector3d enu;  // about the first fix (the antenna's)
};

// The hour a data packet's stamp belongs to (unix s): the one that puts it nearest the host's clock.
double PacketHourUnixS(const UdpDatagram& d) {
  const double past_hour = Vlp16StampUs(d.payload) * 1e-6;
  return std::round((d.capture_unix_s - past_hour) / kHour_s) * kHour_s;
}

// The sensor's time of a data packet, unix s.
double PacketUnixS(const UdpDatagram& d) {
  return PacketHourUnixS(d) + Vlp16StampUs(d.payload) * 1e-6;
}

// The data packets in the sensor's time order, each once: a capture merged or replayed out of
// order is put back in order and a packet captured twice (two interfaces, a replay) kept once,
// both counted in `s`; two packets of one stamp with other data are not one sensor's capture.
std::vector<const UdpDatagram*> InSensorOrder(std::vector<const UdpDatagram*> data, const std::string& pcap,
                                              VelodyneImportSummary* s) {
  std::vector<std::pair<double, const UdpDatagram*>> stamped;
  for (const UdpDatagram* d : data) stamped.emplace_back(PacketUnixS(*d), d);
  for (size_t k = 1; k < stamped.size(); ++k) s->reordered_packets += stamped[k].first < stamped[k - 1].first ? 1 : 0;
  if (s->reordered_packets > 0) {
    std::stable_sort(stamped.begin(), stamped.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  std::vector<const UdpDatagram*> out;
  for (size_t k = 0; k < stamped.size(); ++k) {
    if (k > 0 && stamped[k].first == stamped[k - 1].first) {
      const UdpDatagram &a = *stamped[k - 1].second, &b = *stamped[k].second;
      if (a.payload == b.payload) {
        ++s->duplicate_packets;
        continue;
      }
      throw core::InputError(core::Problem{pcap, 0, 0, "",
                                           "record " + std::to_string(b.record) + " has the time stamp of record " +
                                               std::to_string(a.record) + " but other data: not one VLP-16's capture"});
    }
    out.push_back(stamped[k].second);
  }
  return out;
}

}  // namespace

VelodyneImportSummary ImportVelodynePcap(const VelodyneImportOptions& o, const std::filesystem::path& dir) {
  VelodyneImportSummary s;
  const PcapContents capture = ReadPcap(o.pcap);
  std::vector<const UdpDatagram*> data;
  for (const UdpDatagram& d : capture.datagrams) {
    if (d.destination_port == kVlp16DataPort && d.payload.size() == kVlp16PacketBytes) {
      data.push_back(&d);
    } else if (d.destination_port == kVlp16PositionPort) {
      ++s.position_packets;
    } else {
      ++s.other_records;
    }
  }
  s.other_records += capture.not_udp;
  s.data_packets = static_cast<int>(data.size());
  if (data.empty())
    throw core::InputError(core::Problem{o.pcap.string(), 0, 0, "", "no VLP-16 data packets (UDP port 2368, 1206 bytes)"});
  data = InSensorOrder(data, o.pcap.string(), &s);

  // The track on the capture's UTC date; across midnight the day moves on.
  GatedTrack gated = GateTrack(ReadGnssTrack(o.track, o.max_gap_s), o.gate, o.track.string());
  const std::vector<TrackRow>& rows = gated.rows;
  s.dropped_lines = std::move(gated.dropped_lines);
  // The track's UTC date: the one that puts its first fix nearest the capture's first packet.
  const double midnight = std::round((data.front()->capture_unix_s - rows[0].utc_s) / kDay_s) * kDay_s;
  const core::Geodetic antenna0 = core::FromUtm({o.utm_zone, o.north, rows[0].easting_m, rows[0].northing_m}, rows[0].altitude_m);
  const core::LocalFrame antenna_frame(antenna0);
  std::vector<TrackFix> track;
  for (size_t i = 0; i < rows.size(); ++i) {
    core::Geodetic g;
    try {
      g = core::FromUtm({o.utm_zone, o.north, rows[i].easting_m, rows[i].northing_m}, rows[i].altitude_m);
    } catch (const core::InputError& e) {
      throw core::InputError(core::Problem{o.track.string(), rows[i].line, 3, "", e.problems().front().message});
    }
    track.push_back({midnight + rows[i].utc_s, antenna_frame.ToEnu(g)});
  }
  // The LiDAR's position: the antenna's, plus the offset turned by the heading over the ground.
  // The heading (counter-clockwise from east) where the track moves; kept from before where it
  // stops, and before it first moves, the first one it has.
  std::vector<double> speeds(track.size()), headings(track.size(), std::nan(""));
  for (size_t i = 0; i < track.size(); ++i) {
    size_t a = i, b = i;
    while (a > 0 && track[i].unix_s - track[a - 1].unix_s <= kHeadingWindow_s) --a;
    while (b + 1 < track.size() && track[b + 1].unix_s - track[i].unix_s <= kHeadingWindow_s) ++b;
    const Eigen::Vector2d moved = (track[b].enu - track[a].enu).head<2>();
    const double span = track[b].unix_s - track[a].unix_s;
    speeds[i] = span > 0.0 ? moved.norm() / span : 0.0;
    if (speeds[i] >= kMinSpeed_mps) {
      headings[i] = std::atan2(moved.y(), moved.x());
    } else if (i > 0) {
      headings[i] = headings[i - 1];
    }
  }
  const auto first_heading = std::find_if(headings.begin(), headings.end(), [](double h) { return !std::isnan(h); });
  if (first_heading == headings.end()) {
    if (o.antenna_to_lidar_m.head<2>().norm() > 0.0) {
      char why[256];
      std::snprintf(why, sizeof(why),
                    "the track never moves faster than %.2f m/s, so it gives no heading to turn the antenna-to-LiDAR offset "
                    "(%.3f, %.3f) m by: give an offset of 0,0,z or a track that moves",
                    kMinSpeed_mps, o.antenna_to_lidar_m.x(), o.antenna_to_lidar_m.y());
      throw core::InputError(core::Problem{o.track.string(), 0, 0, "", why});
    }
    std::fill(headings.begin(), headings.end(), 0.0);  // no offset to turn: any heading gives the same LiDAR
  } else {
    std::fill(headings.begin(), first_heading, *first_heading);
  }
  std::vector<core::GnssFix> fixes;
  for (size_t i = 0; i < track.size(); ++i) {
    const double heading = headings[i], speed = speeds[i];
    const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0), left(-std::sin(heading), std::cos(heading), 0.0);
    const Eigen::Vector3d lidar = track[i].enu + o.antenna_to_lidar_m.x() * forward + o.antenna_to_lidar_m.y() * left +
                                  o.antenna_to_lidar_m.z() * Eigen::Vector3d::UnitZ();
    core::GnssFix f;
    f.unix_time_s = track[i].unix_s;
    f.has_date = true;
    f.position = antenna_frame.ToGeodetic(lidar);
    f.geoid_separation_m = core::Egm96Separation(f.position.lat_deg, f.position.lon_deg);
    f.quality = 4;  // the survey receiver's RTK solution; the export says nothing of it, nor of
                    // its satellites and HDOP: left empty
    f.speed_mps = speed;
    f.course_deg = std::fmod(450.0 - core::Degrees(heading), 360.0);
    fixes.push_back(f);
  }
  s.fixes = static_cast<int>(fixes.size());
  s.origin = fixes.front().position;
  s.utc_start_unix_s = fixes.front().unix_time_s;

  // Every return, on the Recording's clock, in the ladar frame (x forward, y left, z up; the
  // azimuth counter-clockwise from +x): the VLP-16's α clockwise from its +y is 90° − α.
  core::LadarScansWriter scans(/*with_elevation=*/true, /*range_decimals=*/3);  // the VLP-16's 2 mm
  int scan = 0, beam = 0;
  double last_azimuth = -1.0, first_t = 0.0, last_t = 0.0;
  bool any = false;
  for (size_t k = 0; k < data.size(); ++k) {
    const UdpDatagram& d = *data[k];
    const double next = k + 1 < data.size() ? Vlp16FirstAzimuthDeg(data[k + 1]->payload) : -1.0;
    const std::vector<Vlp16Firing> firings =
        DecodeVlp16(d.payload, next, o.pcap.string() + ": record " + std::to_string(d.record));
    const double hour = PacketHourUnixS(d);
    for (const Vlp16Firing& f : firings) {
      ++s.firings;
      if (f.azimuth_rad < last_azimuth - std::numbers::pi) ++scan, beam = 0;  // wrapped: a new rotation
      last_azimuth = f.azimuth_rad;
      if (!(f.range_m > 0.0)) continue;
      const double unix = hour + f.t_past_hour_s;
      if (unix < fixes.front().unix_time_s || unix > fixes.back().unix_time_s) {
        ++s.outside_track;
        continue;
      }
      const double t = unix - s.utc_start_unix_s;
      double angle = std::numbers::pi / 2 - f.azimuth_rad;
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
      scans.Add({t, scan, beam++, angle, f.elevation_rad, f.range_m});
      ++s.returns;
      if (!any) first_t = t;
      any = true;
      last_t = t;
    }
  }
  if (!any) {
    throw core::InputError(core::Problem{o.pcap.string(), 0, 0, "",
                                         "no LiDAR return falls inside the track's time span (" + o.track.string() + ")"});
  }
  s.scans = scan + 1;
  s.duration_s = last_t - first_t;

  char yaml[1024];  // numbers only: the paths go in quoted, whatever their length
  std::snprintf(yaml, sizeof(yaml),
                "sensor: {model: VLP-16, pattern: spinning_3d, beams_per_firing: 16}\n"
                "utm: {zone: %d, hemisphere: %s}\n"
                "antenna_to_lidar_m: [%.3f, %.3f, %.3f]   # vehicle frame: x along the travel, y left, z up\n"
                "origin: {lat_deg: %.10f, lon_deg: %.10f, alt_m: %.4f}   # the first fix, at the LiDAR\n"
                "utc_start_unix_s: %.3f   # the Recording's t = 0\n"
                "counts: {data_packets: %d, position_packets: %d, other_records: %d, firings: %ld, returns: %ld,\n"
                "         outside_track: %ld, scans: %d, fixes: %d}\n"
                "repaired: {reordered_packets: %d, duplicate_packets: %d}   # put back in the sensor's time order; "
                "captured twice, kept once\n"
                "lidar_span_s: [%.6f, %.6f]\n"
                "gate: {max_speed_m_s: %.3f, dropped_fixes: %zu}   # fixes implying a faster move, dropped\n",
                o.utm_zone, o.north ? "north" : "south", o.antenna_to_lidar_m.x(), o.antenna_to_lidar_m.y(),
                o.antenna_to_lidar_m.z(), s.origin.lat_deg, s.origin.lon_deg, s.origin.alt_m, s.utc_start_unix_s, s.data_packets,
                s.position_packets, s.other_records, s.firings, s.returns, s.outside_track, s.scans, s.fixes, s.reordered_packets,
                s.duplicate_packets, first_t, last_t, o.gate.max_speed_m_s, s.dropped_lines.size());
  std::string dropped;  // the lines, for finding them in the track
  for (int line_number : s.dropped_lines) dropped += (dropped.empty() ? "" : ", ") + std::to_string(line_number);
  if (!dropped.empty()) dropped = "dropped_track_lines: [" + dropped + "]\n";
  scans.Write(dir);
  core::WriteGpsFixes(dir, fixes);
  const std::pair<std::string, std::string> sources[] = {{"pcap", o.pcap.string()}, {"track", o.track.string()}};
  core::WriteImportRecord(dir, "velodyne-pcap", sources, std::string(yaml) + dropped);
  return s;
}

}  // namespace grove::importers

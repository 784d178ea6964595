// The real-log readers on bytes built by hand (a VLP-16 packet, a pcap capture, a survey track),
// on the shared real files where the checkout has them, and the UTM conversion's round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.h"
#include "core/file_io.h"
#include "core/geodesy.h"
#include "importers/gnss_track.h"
#include "importers/pcap.h"
#include "importers/sick_scans.h"
#include "importers/vlp16.h"
#include "support/test_support.h"
#include "support/vlp16_bytes.h"

namespace grove::importers {
namespace {

using testing::Packet;
using testing::Pcap;
using testing::Put16;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Vlp16Test, AHandBuiltPacketDecodesToItsFirings) {
  const auto p = Packet();
  const std::vector<Vlp16Firing> f = DecodeVlp16(p, 104.80, "test packet");
  ASSERT_EQ(f.size(), 12u * 32u);
  // Block 3, second sequence, laser 5: 100 + 3·0.4 + 0.4·(55.296 + 5·2.304)/110.592 degrees.
  const Vlp16Firing& x = f[3 * 32 + 16 + 5];
  EXPECT_EQ(x.laser, 5);
  EXPECT_NEAR(x.azimuth_rad, (101.2 + 0.4 * (55.296 + 5 * 2.304) / 110.592) * kDeg, 1e-12);
  EXPECT_NEAR(x.elevation_rad, 5.0 * kDeg, 1e-15);
  EXPECT_NEAR(x.range_m, 1.0 + 21, 1e-12);
  EXPECT_EQ(x.reflectivity, 5);
  EXPECT_NEAR(x.t_past_hour_s, (1234567 + (2 * 3 + 1) * 55.296 + 5 * 2.304) * 1e-6, 1e-12);
  EXPECT_FALSE(x.last_return);
  // The last block turns towards the next packet's first azimuth (104.80°: 0.40° again).
  EXPECT_NEAR(f[11 * 32 + 16].azimuth_rad, (104.4 + 0.2) * kDeg, 1e-12);
  EXPECT_NEAR(DecodeVlp16(p, -1.0, "test")[11 * 32 + 16].azimuth_rad, (104.4 + 0.2) * kDeg, 1e-12);  // as the one before
  // The laser ids' vertical angles: −15°, 1°, −13°, 3° … 15°.
  EXPECT_NEAR(f[0].elevation_rad, -15 * kDeg, 1e-15);
  EXPECT_NEAR(f[15].elevation_rad, 15 * kDeg, 1e-15);
  // Dual return: blocks 2k and 2k + 1 are the same firings, the even one the last return.
  const auto dual = DecodeVlp16(Packet(0x39), -1.0, "dual");
  EXPECT_EQ(dual[2 * 32].t_past_hour_s, dual[3 * 32].t_past_hour_s);
  EXPECT_TRUE(dual[2 * 32].last_return);
  EXPECT_FALSE(dual[3 * 32].last_return);
  EXPECT_NEAR(dual[2 * 32 + 16].azimuth_rad, (100.8 + 0.8 / 2) * kDeg, 1e-12);  // gap to block 4
}

TEST(Vlp16Test, AMalformedPacketIsNamed) {
  const auto expect = [](std::vector<std::uint8_t> p, const std::string& message) {
    try {
      DecodeVlp16(p, -1.0, "cap.pcap: record 7");
      ADD_FAILURE() << "accepted: " << message;
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()), "cap.pcap: record 7: " + message);
    }
  };
  expect(std::vector<std::uint8_t>(512), "a VLP-16 data packet has 1206 bytes, not 512");
  auto flag = Packet();
  flag[500] = 0;
  expect(flag, "block 5 does not start with the flag 0xFFEE");
  auto azimuth = Packet();
  Put16(azimuth, 202, 36000);
  expect(azimuth, "block 2: azimuth 36000 beyond 35999 (0.01°)");
  auto product = Packet();
  product[1205] = 0x28;
  expect(product, "factory bytes 0x37 0x28: not a VLP-16 (0x22) in strongest, last or dual mode");
}

TEST(PcapTest, UdpDatagramsComeOutWithTheirPortsAndOtherRecordsAreCounted) {
  const std::string bytes = Pcap({{2368, Packet()}, {8308, std::vector<std::uint8_t>(512, 7)}}, true);
  const PcapContents c = ParsePcap(bytes, "cap.pcap");
  EXPECT_EQ(c.records, 3);
  EXPECT_EQ(c.not_udp, 1);
  ASSERT_EQ(c.datagrams.size(), 2u);
  EXPECT_EQ(c.datagrams[0].destination_port, kVlp16DataPort);
  EXPECT_EQ(c.datagrams[0].source_port, 2368);
  EXPECT_EQ(c.datagrams[0].payload, Packet());
  EXPECT_NEAR(c.datagrams[0].capture_unix_s, 1533110593.25, 1e-6);
  EXPECT_EQ(c.datagrams[1].destination_port, kVlp16PositionPort);
  EXPECT_EQ(c.datagrams[1].payload.size(), 512u);
  // Cut inside the second record: named with its number and offset.
  const size_t second = 24 + 16 + 14 + 20 + 8 + kVlp16PacketBytes;
  try {
    ParsePcap(bytes.substr(0, second + 100), "cap.pcap");
    FAIL() << "accepted a truncated capture";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cap.pcap: record 1 at byte " + std::to_string(second) + ": truncated: 554 bytes announced, 84 left");
  }
  EXPECT_THROW(ParsePcap("\x0a\x0d\x0d\x0a" + std::string(40, '\0'), "ng.pcapng"), core::InputError);  // pcapng
  EXPECT_THROW(ParsePcap("short", "s.pcap"), core::InputError);
}

std::filesystem::path RealData() {
  return std::filesystem::path(GROVE_SOURCE_DIR) / "data/real";
}  // shipped

TEST(PcapTest, TheShippedOrchardCaptureHolds1516DataAnd291PositionPackets) {
  const auto file = RealData() / "mtls-apple-orchard/velodyne_data_20frames_sample.pcap";
  const PcapContents c = ReadPcap(file);
  int data = 0, position = 0, firings_with_return = 0;
  for (size_t i = 0; i < c.datagrams.size(); ++i) {
    const UdpDatagram& d = c.datagrams[i];
    if (d.destination_port == kVlp16PositionPort) ++position;
    if (d.destination_port != kVlp16DataPort) continue;
    ++data;
    for (const Vlp16Firing& f : DecodeVlp16(d.payload, -1.0, "packet")) firings_with_return += f.range_m > 0.0;
  }
  EXPECT_EQ(data, 1516);
  EXPECT_EQ(position, 291);
  EXPECT_EQ(c.not_udp, 0);
  EXPECT_GT(firings_with_return, 1516 * 384 / 2);
}

TEST(GnssTrackTest, ATrackIsReadAndItsGapsAndBadLinesAreNamed) {
  const std::string good =
      "80150.95000000\t100204.86\t288334.55\t4615913.838\t283.908\t100204.94\n"
      "80151.10000000\t100205.01\t288334.56\t4615913.839\t283.910\t100205.14\n";
  const auto rows = ParseGnssTrack(good, "t.txt", 1.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].utc_time_of_day_s, 8 * 3600 + 1 * 60 + 50.95, 1e-9);
  EXPECT_EQ(rows[1].line, 2);
  EXPECT_DOUBLE_EQ(rows[1].northing_m, 4615913.839);
  const auto error = [](const std::string& text) {
    try {
      ParseGnssTrack(text, "t.txt", 1.0);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(good + "80153.10\t0\t1\t2\t3\t4\n"),
            "t.txt:3:1: a gap of 2.00 s after line 2 (at most 1.00 s allowed): the track has lost its fixes");
  EXPECT_EQ(error(good + "80151.10\t0\t1\t2\t3\t4\n"),
            "t.txt:3:1: the time 28911.10 s of day does not follow line 2's 28911.10 s");
  EXPECT_EQ(error("80150.95\t1\t2\t3\t4\n"),
            "t.txt:1:1: expected 6 columns (utc hhmmss.ss, local s, easting m, northing m, altitude m, time s), found 5");
  EXPECT_EQ(error("80150.95\t1\tx2\t3\t4\t5\n"), "t.txt:1:12: expected a number");
  EXPECT_EQ(error("80170.95\t1\t2\t3\t4\t5\n"), "t.txt:1:1: the first column is not a UTC time hhmmss.ss");
  EXPECT_EQ(error("\n\n"), "t.txt: the track holds no fixes");
}

// A track east at 1 m/s, a fix every 0.2 s; `wild` fixes (by index) moved `jump` metres north.
std::vector<TrackRow> Drive(int fixes, const std::vector<int>& wild = {}, double jump = 5000.0, bool up = false) {
  std::vector<TrackRow> rows;
  for (int k = 0; k < fixes; ++k) {
    TrackRow r{k + 1, 28800.0 + 0.2 * k, 288334.55 + 0.2 * k, 4615913.838, 283.9};
    if (std::find(wild.begin(), wild.end(), k) != wild.end()) (up ? r.altitude_m : r.northing_m) += jump;
    rows.push_back(r);
  }
  return rows;
}

std::vector<int> Lines(const GatedTrack& g) {
  std::vector<int> lines;
  for (const TrackRow& r : g.rows) lines.push_back(r.line);
  return lines;
}

TEST(GnssTrackTest, TheGateDropsFixesThatImplyAnImpossibleSpeedAndCountsThem) {
  const TrackGate gate;  // 10 m/s, at most 5 % dropped
  EXPECT_TRUE(GateTrack(Drive(100), gate, "t.txt").dropped_lines.empty());
  // A lone fix 5 km off (the case that made 20 canopies 280), a burst of three, a wild start,
  // and an altitude jump: each dropped, by its line, and the track goes on.
  EXPECT_EQ(GateTrack(Drive(100, {40}), gate, "t.txt").dropped_lines, std::vector<int>{41});
  EXPECT_EQ(GateTrack(Drive(100, {40, 41, 42}), gate, "t.txt").dropped_lines, (std::vector<int>{41, 42, 43}));
  EXPECT_EQ(GateTrack(Drive(100, {0, 1}), gate, "t.txt").dropped_lines, (std::vector<int>{1, 2}));
  EXPECT_EQ(GateTrack(Drive(100, {99}), gate, "t.txt").dropped_lines, std::vector<int>{100});
  EXPECT_EQ(GateTrack(Drive(100, {60}, 50.0, true), gate, "t.txt").dropped_lines, std::vector<int>{61});
  const GatedTrack kept = GateTrack(Drive(100, {40}), gate, "t.txt");
  ASSERT_EQ(kept.rows.size(), 99u);
  EXPECT_EQ(Lines(kept)[40], 42);
  // 1.9 m in 0.2 s is 9.5 m/s: a fast vehicle, kept; 2.1 m is 10.5 m/s, dropped.
  EXPECT_TRUE(GateTrack(Drive(100, {50}, 1.9), gate, "t.txt").dropped_lines.empty());
  EXPECT_EQ(GateTrack(Drive(100, {50}, 2.1), gate, "t.txt").dropped_lines, std::vector<int>{51});
  // A jump the track never comes back from: the longer piece is kept; if the other is more than
  // 5 % of the track, the track is refused, naming its first line.
  std::vector<int> tail;
  for (int k = 97; k < 100; ++k) tail.push_back(k);
  EXPECT_EQ(GateTrack(Drive(100, tail), gate, "t.txt").dropped_lines, (std::vector<int>{98, 99, 100}));
  for (int k = 90; k < 97; ++k) tail.push_back(k);
  try {
    GateTrack(Drive(100, tail), gate, "t.txt");
    ADD_FAILURE() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "t.txt:91: 10 of 100 fixes imply more than 10.0 m/s (10.0 %, at most 5.0 % may be dropped): "
                 "the track is not to be trusted");
  }
}

TEST(SickScansTest, ScansGroupByPositionAndTheNoReturnReadingIsKept) {
  // Two scans of three beams, y growing toward the ground as in the log: down (out of range),
  // level at 2 m, up at (0.3, 0.4) m.
  const std::string text = "0,8191,0.5\n2000,0,0.5\n300,-400,0.5\n214,8188,0.75\n1500,0,0.75\n0,-8191,0.75\n";
  const std::vector<SickScan> scans = ParseSickScans(text, "s.csv");
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].along_row_m, 0.5);
  EXPECT_EQ(scans[1].first_line, 4);
  EXPECT_EQ(scans[0].range_m[0], kSickNoReturn_m);
  EXPECT_NEAR(scans[0].angle_rad[0], -M_PI / 2, 1e-12);
  EXPECT_NEAR(scans[0].range_m[1], 2.0, 1e-12);
  EXPECT_NEAR(scans[0].range_m[2], 0.5, 1e-12);
  EXPECT_NEAR(scans[0].angle_rad[2], std::atan2(0.4, 0.3), 1e-12);
  EXPECT_EQ(scans[1].range_m[0], kSickNoReturn_m);  // 8191 mm along an oblique beam, rounded
  EXPECT_EQ(scans[1].range_m[2], kSickNoReturn_m);
  const auto error = [](const std::string& t) {
    try {
      ParseSickScans(t, "s.csv");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("1,2\n"), "s.csv:1:3: expected three comma-separated numbers: x mm, y mm, z m");
  EXPECT_EQ(error("1,2,3,4\n"), "s.csv:1:7: more than three columns");  // at the fourth
  EXPECT_EQ(error("1,2,0.5\n1,2,0.25\n"), "s.csv:2: the position 0.250000 m steps back along the row from 0.500000 m");
  EXPECT_EQ(error("1,2,0.5\n1,2,0.5\n1,2,0.75\n1,2,1.0\n1,2,1.0\n"), "s.csv:3: this scan has 1 beams, the first 2");
  EXPECT_EQ(error("1,2,0.5\n1,2,0.5\n1,2,0.75\n"), "s.csv:3: this scan has 1 beams, the first 2");
  EXPECT_EQ(error(""), "s.csv: no scans");
  const auto file = RealData() / "protolidar-vineyard-2d/scans.csv";
  const auto real = ParseSickScans(core::ReadFile(file), file.string());
  EXPECT_EQ(real.size(), 28u);
  ASSERT_EQ(real.front().range_m.size(), 361u);
  // The log's right way up: its last beam points straight down and returns from the ground 0.88 m
  // below in 20 of the 28 scans; its first points straight up and never returns.
  int ground = 0;
  for (const SickScan& scan : real) {
    EXPECT_NEAR(scan.angle_rad.back(), -M_PI / 2, 0.01);
    EXPECT_EQ(scan.range_m.front(), kSickNoReturn_m);
    ground += std::abs(scan.range_m.back() - 0.88) < 0.05;
  }
  EXPECT_EQ(ground, 20);
}

TEST(SickScansTest, ARowSpacingPutsTheScannerAtTheAlleysCentreAndDropsTheNextRow) {
  // One scan: the canopy level at 1 m, a return 3 m out (past the far alley's centre at 2.2 m),
  // one 2.4 m along a beam 30° down (2.08 m across: kept), and no return straight down.
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "row.csv") << "1000,0,0.5\n3000,0,0.5\n2078,1200,0.5\n0,8191,0.5\n";
  const SickImportSummary s = ImportSickScans(dir.path() / "row.csv", dir.path() / "rec", 2.2);
  EXPECT_EQ(s.returns, 2);
  EXPECT_EQ(s.beyond_row, 1);
  EXPECT_EQ(core::ReadFile(dir.path() / "rec/odometry/positions.csv"), "t_s,x_m,y_m,z_m\n0.000000,0.500000,-1.100000,0\n");
  const std::string scans = core::ReadFile(dir.path() / "rec/ladar/scans.csv");
  EXPECT_NE(scans.find("0.000000,0,1,0.000000000,8.1910\n"), std::string::npos) << scans;  // dropped
  EXPECT_NE(scans.find("0.000000,0,0,0.000000000,1.0000\n"), std::string::npos) << scans;
  const std::string yaml = core::ReadFile(dir.path() / "rec/import.yaml");
  EXPECT_NE(yaml.find("counts: {scans: 1, beams_per_scan: 4, returns: 2, beyond_row: 1}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("row_spacing_m: 2.200000"), std::string::npos) << yaml;
  // Without a spacing every return stays and the scanner is at y = 0.
  const SickImportSummary all = ImportSickScans(dir.path() / "row.csv", dir.path() / "all");
  EXPECT_EQ(all.returns, 3);
  EXPECT_EQ(all.beyond_row, 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "all/odometry/positions.csv"), "t_s,x_m,y_m,z_m\n0.000000,0.500000,0,0\n");
}

TEST(GeodesyTest, UtmAndEnuRoundTripWithinAMillimetre) {
  const core::Utm first{31, true, 288334.55, 4615913.838};  // the orchard track's first fix
  const core::Geodetic g = core::FromUtm(first, 283.908);
  EXPECT_NEAR(g.lat_deg, 41.67, 0.05);  // near Lleida
  EXPECT_NEAR(g.lon_deg, 0.44, 0.1);
  const core::LocalFrame frame(g);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(120.5, -75.25, 3.0), Eigen::Vector3d(-400, 900, -2)}) {
    const core::Geodetic q = frame.ToGeodetic(p);
    const core::Utm u = core::ToUtm(q, 31, true);
    const core::Geodetic back = core::FromUtm(u, q.alt_m);
    EXPECT_LT((frame.ToEnu(back) - p).norm(), 1e-3) << p.transpose();
  }
  const core::Utm same = core::ToUtm(g, 31, true);
  EXPECT_NEAR(same.easting_m, first.easting_m, 1e-6);
  EXPECT_NEAR(same.northing_m, first.northing_m, 1e-6);
  EXPECT_THROW(core::FromUtm({31, true, -5e6, 4615913.838}, 0), core::InputError);
}

}  // namespace
}  // namespace grove::importers

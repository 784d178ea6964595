// `grove import velodyne-pcap` end to end: a hand-built capture and survey track become a
// Recording whose returns, clock and GPS fixes (moved from the antenna to the LiDAR) are where
// the bytes put them; bad inputs exit 2 with their file named and nothing written; and the shipped
// real logs (data/real) import whole, the vineyard the right way up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>
#include <vector>

#include "algos/volumetry/gps_path.h"
#include "core/file_io.h"
#include "core/geodesy.h"
#include "core/nmea.h"
#include "core/recording.h"
#include "support/metrics.h"
#include "support/test_support.h"
#include "support/vlp16_bytes.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr double kHourUnix = 1533110400.0;  // 2018-08-01 08:00:00 UTC

// Three data packets 1.3 ms apart from 1.234567 s past 08:00 and a position packet, captured by a
// host whose clock reads 08:00:01 and on.
void WriteCapture(const fs::path& file) {
  std::ofstream(file, std::ios::binary) << testing::Pcap({{2368, testing::Packet(0x37, 1234567)},
                                                          {8308, std::vector<std::uint8_t>(512, 0)},
                                                          {2368, testing::Packet(0x37, 1235867)},
                                                          {2368, testing::Packet(0x37, 1237167)}},
                                                         false, static_cast<std::uint32_t>(kHourUnix + 1));
}

// Driving east at 1 m/s from (E 288334.55, N 4615913.838), a fix every 0.2 s from 08:00:00.
std::string Track(int fixes, double gap_after = -1.0) {
  std::string text;
  double t = 0.0;
  for (int k = 0; k < fixes; ++k) {
    char line[160];
    std::snprintf(line, sizeof(line), "%.2f\t%.3f\t%.3f\t%.3f\t%.3f\t%.3f\n", 80000.0 + t, t, 288334.55 + t, 4615913.838, 283.9,
                  t);
    text += line;
    t += (gap_after >= 0 && std::abs(t - gap_after) < 1e-9) ? 3.0 : 0.2;
  }
  return text;
}

TEST(ImportTest, AHandBuiltCaptureBecomesARecordingOnTheTracksClock) {
  testing::ScratchDir dir;
  WriteCapture(dir.path() / "cap.pcap");
  std::ofstream(dir.path() / "track.txt") << Track(16);
  const auto r = testing::RunGrove("import velodyne-pcap cap.pcap --gnss track.txt --offset 0,0.30,0.06 --out rec", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path rec = dir.path() / "rec";
  EXPECT_EQ(r.out, "rec\n");
  const std::string yaml = core::ReadFile(rec / "import.yaml");
  EXPECT_NE(yaml.find("counts: {data_packets: 3, position_packets: 1, other_records: 0, firings: 1152, returns: 1152,"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("utc_start_unix_s: 1533110400.000"), std::string::npos) << yaml;
  // Every return, on the track's clock (t = 0 at 08:00:00), azimuth turned to the project's frame.
  const std::vector<core::LadarBeam> beams = core::ReadLadarScans(rec);
  ASSERT_EQ(beams.size(), 1152u);
  EXPECT_NEAR(beams[0].t_s, 1.234567, 1e-6);
  EXPECT_NEAR(beams[0].angle_rad, (360.0 - 10.0) * std::numbers::pi / 180.0, 1e-9);  // α = 100°: 90° − α
  EXPECT_NEAR(beams[0].elevation_rad, -15.0 * std::numbers::pi / 180.0, 1e-9);
  EXPECT_NEAR(beams[0].range_m, 1.0, 1e-9);
  EXPECT_NEAR(beams[384 + 16 + 5].t_s, 1.235867 + (16 * 0 + 55.296 + 5 * 2.304) * 1e-6, 1e-6);
  // The fixes: the LiDAR 0.30 m left of the antenna and 6 cm up. The track drives along UTM
  // easting, which here (2.5° west of zone 31's meridian) runs 1.7° off true east.
  const std::string nmea = core::ReadFile(rec / "gps/fixes.nmea");
  const auto fixes = core::ParseNmea(nmea, "fixes.nmea");
  ASSERT_EQ(fixes.size(), 16u);
  EXPECT_NEAR(fixes[0].unix_time_s, kHourUnix, 1e-6);
  const core::LocalFrame frame(fixes[0].position);
  const auto enu = algos::FixesInFrame(fixes, frame, kHourUnix);
  const Eigen::Vector3d a0 = frame.ToEnu(core::FromUtm({31, true, 288334.55, 4615913.838}, 283.9));
  const Eigen::Vector3d a5 = frame.ToEnu(core::FromUtm({31, true, 288335.55, 4615913.838}, 283.9));
  EXPECT_LT((enu[5].enu - enu[0].enu - (a5 - a0)).norm(), 1e-4);  // the LiDAR moves as the antenna does
  const Eigen::Vector2d forward = (a5 - a0).head<2>().normalized(), left(-forward.y(), forward.x());
  const Eigen::Vector3d offset = enu[0].enu - a0;
  EXPECT_NEAR(offset.head<2>().dot(left), 0.30, 1e-4);
  EXPECT_NEAR(offset.head<2>().dot(forward), 0.0, 1e-4);
  EXPECT_NEAR(offset.z(), 0.06, 1e-4);
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()) * 180.0 / std::numbers::pi, 1.69, 0.02);  // the grid convergence
  EXPECT_NEAR(fixes[3].course_deg, 90.0 - std::atan2(forward.y(), forward.x()) * 180.0 / std::numbers::pi, 0.01);
}

// A fix 5 km north of the others, inside the LiDAR's span, is dropped and said; the others remain.
// In a track of 16 fixes it is more than 5 % of them: the track is refused.
TEST(ImportTest, AWildTrackFixIsDroppedAndSaid) {
  testing::ScratchDir dir;
  WriteCapture(dir.path() / "cap.pcap");
  const auto wild = [](std::string track) {  // line 7 moved 5 km north
    size_t at = 0;
    for (int i = 0; i < 6; ++i) at = track.find('\n', at) + 1;
    return track.replace(track.find("4615913.838", at), 11, "4620913.838");
  };
  std::ofstream(dir.path() / "track.txt") << wild(Track(40));
  const auto r = testing::RunGrove("import velodyne-pcap cap.pcap --gnss track.txt --out rec", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("; 39 fixes (1 dropped: over 10.0 m/s, track line 7);"), std::string::npos) << r.err;
  const std::string yaml = core::ReadFile(dir.path() / "rec/import.yaml");
  EXPECT_NE(yaml.find("gate: {max_speed_m_s: 10.000, dropped_fixes: 1}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("dropped_track_lines: [7]"), std::string::npos) << yaml;
  EXPECT_EQ(core::ParseNmea(core::ReadFile(dir.path() / "rec/gps/fixes.nmea"), "fixes.nmea").size(), 39u);
  std::ofstream(dir.path() / "short.txt") << wild(Track(16));
  const auto refused = testing::RunGrove("import velodyne-pcap cap.pcap --gnss short.txt --out refused", dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err,
            "short.txt:7: 1 of 16 fixes imply more than 10.0 m/s (6.2 %, at most 5.0 % may be dropped): "
            "the track is not to be trusted\n");
  EXPECT_FALSE(fs::exists(dir.path() / "refused"));
}

// Packets replayed in reverse or captured twice are put back in the sensor's order and kept once,
// counted in import.yaml and said: the returns are those of the clean capture, byte for byte.
TEST(ImportTest, PacketsOutOfOrderOrCapturedTwiceAreRepairedAndCounted) {
  testing::ScratchDir dir;
  const auto p = [](std::uint32_t stamp, std::uint8_t mode = 0x37) {
    return std::pair{std::uint16_t{2368}, testing::Packet(mode, stamp)};
  };
  const auto write = [&](const char* name, const std::vector<std::pair<std::uint16_t, std::vector<std::uint8_t>>>& udp) {
    std::ofstream(dir.path() / name, std::ios::binary) << testing::Pcap(udp, false, static_cast<std::uint32_t>(kHourUnix + 1));
  };
  write("clean.pcap", {p(1234567), p(1235867), p(1237167)});
  write("reversed.pcap", {p(1237167), p(1235867), p(1234567)});
  write("twice.pcap", {p(1234567), p(1234567), p(1235867), p(1235867), p(1237167), p(1237167)});
  write("clash.pcap", {p(1234567), p(1234567, 0x38), p(1237167)});
  std::ofstream(dir.path() / "track.txt") << Track(16);
  ASSERT_EQ(testing::RunGrove("import velodyne-pcap clean.pcap --gnss track.txt --out clean", dir.path()).exit_code, 0);
  const std::string clean = core::ReadFile(dir.path() / "clean/ladar/scans.csv");
  EXPECT_NE(core::ReadFile(dir.path() / "clean/import.yaml").find("repaired: {reordered_packets: 0, duplicate_packets: 0}"),
            std::string::npos);
  for (const auto& [name, yaml, said] :
       {std::tuple{"reversed", "repaired: {reordered_packets: 2, duplicate_packets: 0}",
                   "; repaired: 2 data packets out of time order put back in it, 0 captured twice kept once;"},
        std::tuple{"twice", "repaired: {reordered_packets: 0, duplicate_packets: 3}",
                   "; repaired: 0 data packets out of time order put back in it, 3 captured twice kept once;"}}) {
    const auto r =
        testing::RunGrove(std::string("import velodyne-pcap ") + name + ".pcap --gnss track.txt --out " + name, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find(said), std::string::npos) << r.err;
    EXPECT_NE(core::ReadFile(dir.path() / name / "import.yaml").find(yaml), std::string::npos) << name;
    EXPECT_EQ(core::ReadFile(dir.path() / name / "ladar/scans.csv"), clean) << name;
  }
  const auto clash = testing::RunGrove("import velodyne-pcap clash.pcap --gnss track.txt --out clash", dir.path());
  EXPECT_EQ(clash.exit_code, 2);
  EXPECT_EQ(clash.err, "clash.pcap: record 1 has the time stamp of record 0 but other data: not one VLP-16's capture\n");
  EXPECT_FALSE(fs::exists(dir.path() / "clash"));
}

// A track across 00:00 UTC is read on (the day goes on), and so is one saved with a byte-order
// mark and CR line breaks; a track that never moves gives no heading for a horizontal offset.
TEST(ImportTest, ATrackAcrossMidnightOrSavedOddlyIsReadAndAStationaryOneNeedsNoHeading) {
  testing::ScratchDir dir;
  constexpr double kMidnight = kHourUnix - 8 * 3600.0 + 86400.0;  // 2018-08-02 00:00:00 UTC
  // Packets at 23:59:59.6 (3599.6 s past the hour), the host's clock half a second later.
  std::ofstream(dir.path() / "late.pcap", std::ios::binary)
      << testing::Pcap({{2368, testing::Packet(0x37, 3599600000u)}, {2368, testing::Packet(0x37, 3599601300u)}}, false,
                       static_cast<std::uint32_t>(kMidnight - 1));
  std::string across;  // 23:59:58.00 to 00:00:01.00, a fix each 0.2 s, driving east
  for (int k = 0; k < 16; ++k) {
    const double t = 86398.0 + 0.2 * k, tod = t >= 86400.0 ? t - 86400.0 : t;
    const int hh = static_cast<int>(tod / 3600), mm = static_cast<int>(tod / 60) % 60;
    char line[160];
    std::snprintf(line, sizeof(line), "%02d%02d%05.2f\t%.3f\t%.3f\t4615913.838\t283.9\t%.3f\n", hh, mm, tod - hh * 3600 - mm * 60,
                  t, 288334.55 + 0.2 * k, t);
    across += line;
  }
  std::ofstream(dir.path() / "across.txt") << across;
  const auto r = testing::RunGrove("import velodyne-pcap late.pcap --gnss across.txt --out across", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto fixes = core::ParseNmea(core::ReadFile(dir.path() / "across/gps/fixes.nmea"), "fixes.nmea");
  ASSERT_EQ(fixes.size(), 16u);
  EXPECT_NEAR(fixes.front().unix_time_s, kMidnight - 2.0, 1e-6);
  EXPECT_NEAR(fixes.back().unix_time_s, kMidnight + 1.0, 1e-6);
  // The same track with a byte-order mark and classic-Mac line breaks: the same Recording.
  std::string odd = "\xEF\xBB\xBF" + across;
  std::replace(odd.begin(), odd.end(), '\n', '\r');
  std::ofstream(dir.path() / "odd.txt", std::ios::binary) << odd;
  const auto o = testing::RunGrove("import velodyne-pcap late.pcap --gnss odd.txt --out odd", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(core::ReadFile(dir.path() / "odd/gps/fixes.nmea"), core::ReadFile(dir.path() / "across/gps/fixes.nmea"));
  // A receiver standing still: no heading, so an offset across the travel cannot be placed.
  WriteCapture(dir.path() / "cap.pcap");
  std::string still;
  for (int k = 0; k < 16; ++k) {
    char line[160];
    std::snprintf(line, sizeof(line), "%.2f\t0\t288334.550\t4615913.838\t283.9\t0\n", 80000.0 + 0.2 * k);
    still += line;
  }
  std::ofstream(dir.path() / "still.txt") << still;
  const auto refused =
      testing::RunGrove("import velodyne-pcap cap.pcap --gnss still.txt --offset 0,0.30,0.06 --out still", dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err,
            "still.txt: the track never moves faster than 0.05 m/s, so it gives no heading to turn the antenna-to-LiDAR "
            "offset (0.000, 0.300) m by: give an offset of 0,0,z or a track that moves\n");
  EXPECT_FALSE(fs::exists(dir.path() / "still"));
  EXPECT_EQ(testing::RunGrove("import velodyne-pcap cap.pcap --gnss still.txt --offset 0,0,0.06 --out up", dir.path()).exit_code,
            0);
}

TEST(ImportTest, BadInputsExit2NamingTheirFileAndWriteNothing) {
  testing::ScratchDir dir;
  WriteCapture(dir.path() / "cap.pcap");
  const std::string capture = core::ReadFile(dir.path() / "cap.pcap");
  std::ofstream(dir.path() / "cut.pcap", std::ios::binary) << capture.substr(0, 24 + 16 + 1248 + 100);
  std::ofstream(dir.path() / "track.txt") << Track(16);
  std::ofstream(dir.path() / "gap.txt") << Track(16, 1.0);
  std::ofstream(dir.path() / "late.txt") << "80100.00\t0\t288334.55\t4615913.838\t283.9\t0\n"
                                            "80100.20\t0\t288334.75\t4615913.838\t283.9\t0\n";
  std::ofstream(dir.path() / "short.txt") << "80000.00\t0\t288334.55\t4615913.838\t283.9\n";
  const std::pair<std::string, std::string> cases[] = {
      {"import velodyne-pcap cut.pcap --gnss track.txt --out rec",
       "cut.pcap: record 1 at byte 1288: truncated: 554 bytes announced, 84 left"},
      {"import velodyne-pcap cap.pcap --gnss gap.txt --out rec",
       "gap.txt:7:1: a gap of 3.00 s after line 6 (at most 2.00 s allowed): the track has lost its fixes"},
      {"import velodyne-pcap cap.pcap --gnss late.txt --out rec",
       "cap.pcap: no LiDAR return falls inside the track's time span (late.txt)"},
      {"import velodyne-pcap cap.pcap --gnss short.txt --out rec",
       "short.txt:1:1: expected 6 columns (utc hhmmss.ss, local s, easting m, northing m, altitude m, time s), found 5"},
      {"import velodyne-pcap track.txt --gnss track.txt --out rec",
       "track.txt: not a classic pcap file (magic number unknown; pcapng is not read)"},
      {"import velodyne-pcap nowhere.pcap --gnss track.txt --out rec", "nowhere.pcap: cannot open: No such file or directory"},
      {"import velodyne-pcap cap.pcap --gnss track.txt --utm-zone 61N --out rec",
       "grove: --utm-zone needs a zone 1…60 and N or S, e.g. 31N, got '61N'"},
      {"import velodyne-pcap cap.pcap --gnss track.txt --offset 0,0.3 --out rec",
       "grove: --offset needs x,y,z in metres, each within ±100, got '0,0.3'"},
      {"import velodyne-pcap cap.pcap --out rec", "grove: import velodyne-pcap needs --gnss TRACK"},
      {"import lms200 scans.csv", "grove: import knows two formats: velodyne-pcap and sick-scans; see 'grove import --help'"},
  };
  for (const auto& [command, expected] : cases) {
    const auto r = testing::RunGrove(command, dir.path());
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), expected) << command;
    EXPECT_TRUE(r.out.empty()) << command;
    EXPECT_FALSE(fs::exists(dir.path() / "rec")) << command;
    EXPECT_FALSE(fs::exists(dir.path() / "results")) << command;
  }
}

TEST(ImportTest, SickScansBecomeALine2dRecordingWithTheirPositions) {
  testing::ScratchDir dir;
  std::ofstream(dir.path() / "s.csv") << "0,-8191,0.5\n2000,0,0.5\n300,400,0.5\n0,-8191,0.75\n1500,0,0.75\n0,8191,0.75\n";
  const auto r = testing::RunGrove("import sick-scans s.csv --out rec", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto beams = core::ReadLadarScans(dir.path() / "rec");
  ASSERT_EQ(beams.size(), 6u);
  EXPECT_EQ(beams[4].scan, 1);
  EXPECT_EQ(beams[4].beam, 1);
  EXPECT_NEAR(beams[4].range_m, 1.5, 1e-9);
  EXPECT_NEAR(beams[4].angle_rad, 0.0, 1e-12);
  EXPECT_EQ(beams[4].t_s, 1.0);
  EXPECT_EQ(core::ReadFile(dir.path() / "rec/odometry/positions.csv"),
            "t_s,x_m,y_m,z_m\n0.000000,0.500000,0,0\n1.000000,0.750000,0,0\n");
  EXPECT_NE(
      core::ReadFile(dir.path() / "rec/import.yaml").find("counts: {scans: 2, beams_per_scan: 3, returns: 3, beyond_row: 0}"),
      std::string::npos);
  // A bad file: exit 2, the line named, nothing written.
  std::ofstream(dir.path() / "bad.csv") << "0,-8191,0.5\n2000,0\n";
  const auto bad = testing::RunGrove("import sick-scans bad.csv --out bad", dir.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "bad.csv:2:6: expected three comma-separated numbers: x mm, y mm, z m\n");
  EXPECT_FALSE(fs::exists(dir.path() / "bad"));
}

// A hedge 1.5 m to the scanner's left, from 0.3 m to 1.5 m above the ground, the scanner 1 m up,
// scanned every 0.2 m along 3.8 m of row: each beam meets the hedge, the ground or nothing. As in
// the LMS-200 log, y grows toward the ground.
std::string HedgeScans() {
  std::string text;
  char line[96];
  for (int k = 0; k < 20; ++k) {
    for (int b = 0; b <= 60; ++b) {
      const double a = (-60.0 + 2.0 * b) * std::numbers::pi / 180.0;
      const double z_at_hedge = 1.5 * std::tan(a);
      double r = 8.191;
      if (z_at_hedge >= -0.7 && z_at_hedge <= 0.5) {
        r = 1.5 / std::cos(a);
      } else if (a < 0) {
        r = 1.0 / std::sin(-a);
      }
      std::snprintf(line, sizeof(line), "%.0f,%.0f,%.6f\n", 1000 * r * std::cos(a), -1000 * r * std::sin(a), 0.2 * k);
      text += line;
    }
  }
  return text;
}

TEST(ImportTest, ARecordingScenarioRunsTheVolumetryOnTheImportedLogUnchanged) {
  testing::ScratchDir dir;
  fs::create_directories(dir.path() / "logs");
  std::ofstream(dir.path() / "logs/hedge.csv") << HedgeScans();
  std::ofstream(dir.path() / "hedge.yaml")
      << "name: hedge\nplatform: {type: recording}\nrecording: {format: sick_scans, csv: logs/hedge.csv}\n"
         "sensors: {ladar: {pattern: line_2d, max_range_m: 8.0}}\n"
         "pipeline: {volumetry: {enabled: true, grouping: cluster, ground: ransac, min_points: 20}}\n";
  const auto r = testing::RunGrove("run hedge.yaml --out run", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "run/truth"));  // a real log has none
  const auto m = testing::ReadMetrics(dir.path() / "run/metrics.json");
  EXPECT_EQ(m.at("volumetry.canopies"), 1);
  EXPECT_NEAR(m.at("volumetry.height_m.max"), 1.5, 0.05);            // the hedge's top above the fitted ground
  EXPECT_EQ(m.count("volumetry.volume_error_pct.convex_hull"), 0u);  // nothing to score
  EXPECT_NE(r.err.find("volumetry 1 canopies (a real log: nothing to score; unlocated: no GIS layer)"), std::string::npos)
      << r.err;
}

TEST(ImportTest, TheShippedRealScenariosValidateAndTheVineyardRowRunsTheRightWayUp) {
  testing::ScratchDir dir;
  const std::string scenarios = std::string(GROVE_SOURCE_DIR) + "/scenarios/";
  EXPECT_EQ(testing::RunGrove("validate " + scenarios + "real_mtls_orchard.yaml", dir.path()).exit_code, 0);
  const auto r = testing::RunGrove("run " + scenarios + "real_protolidar_row.yaml --out row", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = testing::ReadMetrics(dir.path() / "row/metrics.json");
  EXPECT_EQ(m.at("volumetry.canopies"), 1);  // one vine hedge
  // The ground is the level plane 0.88 m below the scanner (read upside down it was tilted 8.6°
  // and the vine 1.25 m tall); the vine stands 1.96 m over it, 0.42 m wide, as measured here.
  EXPECT_GT(m.at("real.ground_points"), 3000);
  EXPECT_LT(m.at("real.ground_tilt_deg"), 1.0);
  EXPECT_NEAR(m.at("real.path_above_ground_m"), 0.88, 0.05);
  EXPECT_NEAR(m.at("volumetry.height_m.max"), 1.96, 0.05);
  // A wall, so measured as a hedgerow, per metre of row: the row's mean top 1.74 m, width 0.40 m,
  // cross-section 0.47 m², continuous; no TRV (the log gives no row spacing).
  EXPECT_NEAR(m.at("hedgerow.rows.0.height_m"), 1.74, 0.02);
  EXPECT_NEAR(m.at("hedgerow.rows.0.width_m"), 0.40, 0.02);
  EXPECT_NEAR(m.at("hedgerow.rows.0.cross_section_m2"), 0.47, 0.02);
  EXPECT_EQ(m.at("hedgerow.rows.0.continuity"), 1.0);
  EXPECT_EQ(m.count("hedgerow.rows.0.trv_m3_per_ha"), 0u);
  EXPECT_EQ(m.count("hedgerow.rows.1.height_m"), 0u);
  EXPECT_NE(r.err.find("; hedgerow 0: 5.78 m long, height 1.74 m, width 0.40 m"), std::string::npos) << r.err;
  // The log has no origin: said, and no GIS layer placed at the default origin.
  const auto flat = eval::FlattenMetrics(core::ReadFile(dir.path() / "row/metrics.json"), "metrics.json");
  EXPECT_NE(std::find(flat.begin(), flat.end(), std::pair<std::string, std::string>{"volumetry.located", "false"}), flat.end());
  EXPECT_FALSE(fs::exists(dir.path() / "row/volumetry/canopies.geojson"));
  EXPECT_NE(r.err.find("unlocated: no GIS layer"), std::string::npos) << r.err;
}

TEST(ImportTest, TheShippedOrchardLogImportsWhole) {
  const fs::path data = fs::path(GROVE_SOURCE_DIR) / "data/real/mtls-apple-orchard";
  testing::ScratchDir dir;
  const auto r = testing::RunGrove("import velodyne-pcap " + (data / "velodyne_data_20frames_sample.pcap").string() + " --gnss " +
                                       (data / "GNSS_Track_data_sample.txt").string() + " --offset 0,0.30,0.06 --out rec",
                                   dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string yaml = core::ReadFile(dir.path() / "rec/import.yaml");
  EXPECT_NE(yaml.find("data_packets: 1516, position_packets: 291, other_records: 0, firings: 582144"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("outside_track: 0"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("dropped_fixes: 0}"), std::string::npos) << yaml;  // its fastest step: 1.02 m/s
  EXPECT_EQ(core::ReadLadarScans(dir.path() / "rec").size(), 403495u);
}

}  // namespace
}  // namespace grove

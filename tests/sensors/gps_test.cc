#include "sensors/gps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/file_io.h"
#include "core/nmea.h"
#include "core/recording.h"
#include "tests/support/test_support.h"

namespace grove::sensors {
namespace {

using Eigen::Vector3d;

const core::LocalFrame kFrame(core::Geodetic{29.64, -82.35, 30.0});

PositionAtTime Straight() {
  return [](double t) { return Vector3d(0.4 * t, 2.0, 1.0); };
}

TEST(GpsTest, NmeaRoundTripWithinOneMillimetreAndValidChecksums) {
  GpsOptions o;
  o.preset = GpsPreset::kCustom;
  o.ApplyPreset();
  o.horizontal_sigma_m = o.vertical_sigma_m = o.bias_sigma_m = 0.0;
  const auto samples = SimulateGps(o, kFrame, Straight(), 0.0, 30.0, 1);
  ASSERT_EQ(samples.size(), 31u);
  const testing::ScratchDir dir;
  std::vector<core::GnssFix> written;
  for (const GpsSample& s : samples) written.push_back(s.fix);
  core::WriteGpsFixes(dir.path(), written);
  const std::string nmea = core::ReadFile(core::PathOf(dir.path(), core::files::kGpsFixes));
  // Every sentence's checksum is the XOR of its body.
  size_t start = 0;
  int sentences = 0;
  while (start < nmea.size()) {
    const size_t end = nmea.find("\r\n", start);
    const std::string line = nmea.substr(start, end - start);
    const size_t star = line.find('*');
    EXPECT_EQ(line.substr(star + 1), core::NmeaChecksum(line.substr(1, star - 1))) << line;
    start = end + 2;
    ++sentences;
  }
  EXPECT_EQ(sentences, 62);
  const auto fixes = core::ParseNmea(nmea, "fixes.nmea");
  ASSERT_EQ(fixes.size(), samples.size());
  for (size_t i = 0; i < fixes.size(); ++i) {
    EXPECT_LT((kFrame.ToEnu(fixes[i].position) - samples[i].true_enu).norm(), 1e-3);
    EXPECT_TRUE(fixes[i].has_date);
    EXPECT_NEAR(fixes[i].unix_time_s, o.utc_start_unix_s + i, 1e-6);
    EXPECT_NEAR(fixes[i].speed_mps, 0.4, 1e-3);
    EXPECT_NEAR(fixes[i].course_deg, 90.0, 1e-6);  // due east
  }
  EXPECT_EQ(nmea.substr(0, 17), "$GPGGA,140000.00,");
}

// GGA as a receiver writes it: the height above the geoid (EGM96) and the separation, which sum
// back to the ellipsoidal height; unknown satellites and HDOP are empty fields, not 00 and 0.0.
TEST(NmeaTest, GgaGivesTheHeightAboveTheGeoidAndLeavesTheUnknownEmpty) {
  core::GnssFix f;
  f.unix_time_s = 1.7e9;
  f.has_date = true;
  f.position = {29.64, -82.35, 10.0};
  f.geoid_separation_m = -29.1;
  f.quality = 4;
  const std::string unknown = core::FormatGga(f);
  EXPECT_NE(unknown.find(",W,4,,,39.100,M,-29.100,M,,*"), std::string::npos) << unknown;
  f.satellites = 9;
  f.hdop = 0.8;
  const std::string known = core::FormatGga(f);
  EXPECT_NE(known.find(",W,4,09,0.8,39.100,M,-29.100,M,,*"), std::string::npos) << known;
  for (const std::string& gga : {unknown, known}) {
    const auto back = core::ParseNmea(gga, "f.nmea");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_NEAR(back[0].position.alt_m, 10.0, 1e-9);
    EXPECT_NEAR(*back[0].geoid_separation_m, -29.1, 1e-9);
    EXPECT_EQ(back[0].satellites.has_value(), gga == known);
    EXPECT_EQ(back[0].hdop.has_value(), gga == known);
  }
  // Without a separation the field is empty and the altitude is the ellipsoidal height.
  f.geoid_separation_m.reset();
  const std::string ellipsoidal = core::FormatGga(f);
  EXPECT_NE(ellipsoidal.find(",09,0.8,10.000,M,,M,,*"), std::string::npos) << ellipsoidal;
  EXPECT_NEAR(core::ParseNmea(ellipsoidal, "f.nmea")[0].position.alt_m, 10.0, 1e-9);
}

// The simulated receiver writes EGM96's separation, and the first fix's speed is the vehicle's,
// not half of it: before the path's start the antenna stands still.
TEST(GpsTest, TheSimulatedFixesCarryTheGeoidAndTheFirstSpeedIsWhole) {
  GpsOptions o;
  o.preset = GpsPreset::kCustom;
  o.ApplyPreset();
  o.horizontal_sigma_m = o.vertical_sigma_m = o.bias_sigma_m = 0.0;
  const PositionAtTime from_rest = [](double t) { return Vector3d(0.4 * std::clamp(t, 0.0, 10.0), 2.0, 1.0); };
  const auto samples = SimulateGps(o, kFrame, from_rest, 0.0, 10.0, 1);
  ASSERT_EQ(samples.size(), 11u);
  EXPECT_NEAR(samples.front().fix.speed_mps, 0.4, 1e-9);
  EXPECT_NEAR(samples.back().fix.speed_mps, 0.4, 1e-9);
  ASSERT_TRUE(samples.front().fix.geoid_separation_m);
  EXPECT_NEAR(*samples.front().fix.geoid_separation_m, -29.2, 0.5);
  EXPECT_EQ(samples.front().fix.satellites, o.satellites);
}

TEST(GpsTest, WhiteNoiseAndGaussMarkovBiasHaveTheConfiguredStatistics) {
  GpsOptions o;
  o.preset = GpsPreset::kCustom;
  o.rate_hz = 10;
  o.horizontal_sigma_m = 0.3;
  o.vertical_sigma_m = 0.6;
  o.bias_sigma_m = 0.0;
  const auto white = SimulateGps(o, kFrame, Straight(), 0.0, 9999.9, 2);
  double sx = 0, sz = 0;
  for (const auto& s : white) {
    const Vector3d e = s.reported_enu - s.true_enu;
    sx += e.x() * e.x();
    sz += e.z() * e.z();
  }
  const double n = static_cast<double>(white.size());
  EXPECT_NEAR(std::sqrt(sx / n), 0.3, 5 * 0.3 / std::sqrt(2 * n));
  EXPECT_NEAR(std::sqrt(sz / n), 0.6, 5 * 0.6 / std::sqrt(2 * n));

  o.horizontal_sigma_m = o.vertical_sigma_m = 0.0;
  o.bias_sigma_m = 1.0;
  o.bias_correlation_s = 2.0;  // φ = exp(−0.1 / 2)
  const auto biased = SimulateGps(o, kFrame, Straight(), 0.0, 9999.9, 3);
  double var = 0, lag1 = 0;
  for (size_t i = 0; i < biased.size(); ++i) {
    const double e = biased[i].reported_enu.x() - biased[i].true_enu.x();
    var += e * e;
    if (i > 0) lag1 += e * (biased[i - 1].reported_enu.x() - biased[i - 1].true_enu.x());
  }
  EXPECT_NEAR(std::sqrt(var / n), 1.0, 0.08);  // few independent samples: ~n·(1−φ)/2
  EXPECT_NEAR(lag1 / var, std::exp(-0.05), 0.01);
}

TEST(GpsTest, PresetsFillDefaultsThatTheScenarioCanOverride) {
  GpsOptions o;
  o.preset = GpsPreset::kStandalone;
  o.ApplyPreset();
  EXPECT_EQ(o.horizontal_sigma_m, 1.5);
  EXPECT_EQ(o.fix_quality, 1);
  o.preset = GpsPreset::kDgps;
  o.ApplyPreset();
  EXPECT_EQ(o.horizontal_sigma_m, 0.25);
  EXPECT_EQ(o.fix_quality, 2);
}

TEST(GpsTest, LatencyReportsWhereTheAntennaWas) {
  GpsOptions o;
  o.preset = GpsPreset::kCustom;
  o.horizontal_sigma_m = o.vertical_sigma_m = o.bias_sigma_m = 0.0;
  o.latency_s = 0.5;
  const auto s = SimulateGps(o, kFrame, Straight(), 0.0, 3.0, 1);
  EXPECT_NEAR((s[2].reported_enu - Straight()(1.5)).norm(), 0.0, 1e-12);
}

TEST(NmeaTest, BadInputNamesFileAndLine) {
  const std::string good = "$GPGGA,140000.00,2938.40000000,N,08221.00000000,W,4,14,0.6,30.000,M,0.000,M,,";
  const std::string ok = good + "*" + core::NmeaChecksum(good.substr(1)) + "\r\n";
  EXPECT_EQ(core::ParseNmea(ok, "f.nmea").size(), 1u);
  auto message = [](const std::string& text) {
    try {
      core::ParseNmea(text, "f.nmea");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(ok + good + "*00\r\n"),
            "f.nmea:2: NMEA checksum mismatch: the sentence says 00, its characters give " + core::NmeaChecksum(good.substr(1)));
  EXPECT_EQ(message("hello\n"), "f.nmea:1: not an NMEA sentence ($…*HH)");
  const std::string bad = "$GPGGA,140000.00,29x8.4,N,08221.0,W,4,14,0.6,30.000,M,0.000,M,,";
  EXPECT_EQ(message(bad + "*" + core::NmeaChecksum(bad.substr(1)) + "\n"), "f.nmea:1: malformed latitude '29x8.4'");
  const std::string no_fix = "$GPGGA,140000.00,,,,,0,00,,,M,,M,,";
  EXPECT_TRUE(core::ParseNmea(no_fix + "*" + core::NmeaChecksum(no_fix.substr(1)) + "\n", "f").empty());
}

}  // namespace
}  // namespace grove::sensors

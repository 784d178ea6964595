#include "importers/vlp16.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/pose.h"
#include "core/error.h"

namespace grove::importers {
namespace {

constexpr int kBlocks = 12, kLasers = 16, kBlockBytes = 100;
constexpr double kLaserGap_us = 2.304, kSequence_us = 55.296;  // firing cadence
constexpr double kDistanceUnit_m = 0.002;
constexpr std::uint8_t kStrongest = 0x37, kLast = 0x38, kDual = 0x39, kVlp16 = 0x22;
constexpr int kElevationDeg[kLasers] = {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};

std::uint16_t Le16(std::span<const std::uint8_t> p, size_t at) {
  return static_cast<std::uint16_t>(p[at] | p[at + 1] << 8);
}

double Wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0 ? w + 360.0 : w;
}

}  // namespace

double Vlp16ElevationRad(int laser) {
  return core::Radians(kElevationDeg[laser]);
}

double Vlp16FirstAzimuthDeg(std::span<const std::uint8_t> packet) {
  return Le16(packet, 2) / 100.0;
}

std::vector<Vlp16Firing> DecodeVlp16(std::span<const std::uint8_t> p, double next_azimuth_deg, const std::string& where) {
  const auto fail = [&](const std::string& what) { throw core::InputError(core::Problem{where, 0, 0, "", what}); };
  if (p.size() != kVlp16PacketBytes) fail("a VLP-16 data packet has 1206 bytes, not " + std::to_string(p.size()));
  const std::uint8_t mode = p[1204], product = p[1205];
  if (product != kVlp16 || (mode != kStrongest && mode != kLast && mode != kDual)) {
    char text[96];
    std::snprintf(text, sizeof(text), "factory bytes 0x%02x 0x%02x: not a VLP-16 (0x22) in strongest, last or dual mode", mode,
                  product);
    fail(text);
  }
  const std::uint32_t stamp_us = Vlp16StampUs(p);
  double azimuth[kBlocks];
  for (int b = 0; b < kBlocks; ++b) {
    const size_t at = static_cast<size_t>(b) * kBlockBytes;
    if (Le16(p, at) != 0xeeff) fail("block " + std::to_string(b) + " does not start with the flag 0xFFEE");
    const std::uint16_t a = Le16(p, at + 2);
    if (a >= 36000) fail("block " + std::to_string(b) + ": azimuth " + std::to_string(a) + " beyond 35999 (0.01°)");
    azimuth[b] = a / 100.0;
  }
  const bool dual = mode == kDual;
  // In dual mode blocks 2k and 2k + 1 hold the same firings (their two returns).
  const int step = dual ? 2 : 1;
  std::vector<Vlp16Firing> out;
  out.reserve(kBlocks * 2 * kLasers);
  for (int b = 0; b < kBlocks; ++b) {
    const int firing_block = dual ? b / 2 : b;  // which of the packet's firing pairs
    // The azimuth turned over this block's two sequences: to the next firing pair's.
    double gap = 0.0;
    if (b + step < kBlocks) {
      gap = Wrap360(azimuth[b + step] - azimuth[b]);
    } else if (next_azimuth_deg >= 0.0) {
      gap = Wrap360(next_azimuth_deg - azimuth[b]);
    } else if (b - step >= 0) {
      gap = Wrap360(azimuth[b] - azimuth[b - step]);
    }
    const size_t at = static_cast<size_t>(b) * kBlockBytes + 4;
    for (int sequence = 0; sequence < 2; ++sequence) {
      for (int laser = 0; laser < kLasers; ++laser) {
        const size_t rec = at + 3 * static_cast<size_t>(sequence * kLasers + laser);
        const double offset_us = (2 * firing_block + sequence) * kSequence_us + laser * kLaserGap_us;
        const double within = (sequence * kSequence_us + laser * kLaserGap_us) / (2.0 * kSequence_us);
        Vlp16Firing f;
        f.t_past_hour_s = (stamp_us + offset_us) * 1e-6;
        f.laser = laser;
        f.azimuth_rad = core::Radians(Wrap360(azimuth[b] + gap * within));
        f.elevation_rad = Vlp16ElevationRad(laser);
        f.range_m = Le16(p, rec) * kDistanceUnit_m;
        f.reflectivity = p[rec + 2];
        f.last_return = mode == kLast || (dual && b % 2 == 0);
        out.push_back(f);
      }
    }
  }
  return out;
}

std::uint32_t Vlp16StampUs(std::span<const std::uint8_t> p) {
  if (p.size() < 1204) return 0;
  return static_cast<std::uint32_t>(p[1200]) | static_cast<std::uint32_t>(p[1201]) << 8 |
         static_cast<std::uint32_t>(p[1202]) << 16 | static_cast<std::uint32_t>(p[1203]) << 24;
}

}  // namespace grove::importers

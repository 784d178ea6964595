// Velodyne VLP-16 data packets (the sensor's user manual, rev. E: 1206-byte UDP payloads on port
// 2368): 12 blocks of two 16-laser firing sequences, an azimuth per block (0.01°), distances in
// 2 mm units, the packet's time in µs past the hour. Each firing gets its own azimuth
// (interpolated across the block, laser by laser) and time (2.304 µs between lasers, 55.296 µs a
// sequence).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace grove::importers {

inline constexpr std::uint16_t kVlp16DataPort = 2368, kVlp16PositionPort = 8308;
inline constexpr size_t kVlp16PacketBytes = 1206;

// One laser firing of a packet, in the sensor's frame (x right, y forward, z up; the manual's
// figure 9-1): azimuth clockwise from +y, point = r (cos ω sin α, cos ω cos α, sin ω).
struct Vlp16Firing {
  double t_past_hour_s = 0.0;
  int laser = 0;               // 0…15, the manual's laser id
  double azimuth_rad = 0.0;    // α in [0, 2π)
  double elevation_rad = 0.0;  // ω: −15°…+15°
  double range_m = 0.0;        // 0: no return
  std::uint8_t reflectivity = 0;
  bool last_return = false;  // dual-return mode: the block holds the last return
};

// The vertical angle of each laser id (manual table 9-1).
double Vlp16ElevationRad(int laser);

// Every firing of one data packet (returns of zero distance included, range 0). `next_azimuth_deg`
// (negative: unknown) is the first block's azimuth of the packet after, for the last block's
// interpolation; without it the last block turns as the one before did. Throws InputError (`where`
// names the packet) for a packet of the wrong size, a block without its 0xFFEE flag, an azimuth
// beyond 359.99° or a factory byte that is not a VLP-16 (0x22) in strongest, last or dual mode.
std::vector<Vlp16Firing> DecodeVlp16(std::span<const std::uint8_t> packet, double next_azimuth_deg, const std::string& where);

// The first block's azimuth of a data packet, degrees.
double Vlp16FirstAzimuthDeg(std::span<const std::uint8_t> packet);

// A data packet's time stamp, µs past the hour (its bytes 1200…1203).
std::uint32_t Vlp16StampUs(std::span<const std::uint8_t> packet);

}  // namespace grove::importers

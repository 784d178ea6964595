// Bytes of a real LiDAR log, built by hand: VLP-16 data packets and a classic pcap capture of
// UDP datagrams (Ethernet, IPv4), for the importers' tests.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "importers/vlp16.h"

namespace grove::testing {

inline void Put16(std::vector<std::uint8_t>& p, size_t at, std::uint16_t v) {
  p[at] = v & 0xff;
  p[at + 1] = v >> 8;
}

// Blocks at 100.00°, 100.40°, … (0.40° a block); laser l of sequence s at (1 + l + 16 s) m,
// reflectivity l; stamped `stamp` µs past the hour; strongest return.
inline std::vector<std::uint8_t> Packet(std::uint8_t mode = 0x37, std::uint32_t stamp = 1234567) {
  std::vector<std::uint8_t> p(importers::kVlp16PacketBytes, 0);
  for (int b = 0; b < 12; ++b) {
    const size_t at = 100 * static_cast<size_t>(b);
    Put16(p, at, 0xeeff);
    Put16(p, at + 2, static_cast<std::uint16_t>(10000 + 40 * b));
    for (int k = 0; k < 32; ++k) {
      Put16(p, at + 4 + 3 * k, static_cast<std::uint16_t>((1.0 + k) / 0.002 + 0.5));
      p[at + 4 + 3 * k + 2] = static_cast<std::uint8_t>(k % 16);
    }
  }
  for (int i = 0; i < 4; ++i) p[1200 + i] = static_cast<std::uint8_t>(stamp >> (8 * i));
  p[1204] = mode;
  p[1205] = 0x22;
  return p;
}

// A pcap file: global header, then (stamp, payload) records of Ethernet + IPv4 + UDP.
inline std::string Pcap(const std::vector<std::pair<std::uint16_t, std::vector<std::uint8_t>>>& udp, bool add_arp,
                        std::uint32_t first_unix_s = 1533110593) {
  std::string out;
  const auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
  };
  const auto u16 = [&](std::uint16_t v) { out.push_back(static_cast<char>(v)), out.push_back(static_cast<char>(v >> 8)); };
  u32(0xa1b2c3d4), u16(2), u16(4), u32(0), u32(0), u32(65535), u32(1);
  int k = 0;
  for (const auto& [port, payload] : udp) {
    std::string frame(14, '\0');
    frame[12] = 0x08;  // IPv4
    std::string ip(20, '\0');
    ip[0] = 0x45, ip[9] = 17;
    std::string header(8, '\0');
    header[0] = 0x09, header[1] = 0x40;  // source port 2368
    header[2] = static_cast<char>(port >> 8), header[3] = static_cast<char>(port & 0xff);
    const size_t length = payload.size() + 8;
    header[4] = static_cast<char>(length >> 8), header[5] = static_cast<char>(length & 0xff);
    const std::string packet = frame + ip + header + std::string(payload.begin(), payload.end());
    u32(first_unix_s + k), u32(250000), u32(static_cast<std::uint32_t>(packet.size())),
        u32(static_cast<std::uint32_t>(packet.size()));
    out += packet;
    ++k;
  }
  if (add_arp) {
    std::string frame(42, '\0');
    frame[12] = 0x08, frame[13] = 0x06;
    u32(first_unix_s + 7), u32(0), u32(42), u32(42);
    out += frame;
  }
  return out;
}

}  // namespace grove::testing

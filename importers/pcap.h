// The classic libpcap capture format (magic a1b2c3d4, either byte order, µs or ns stamps) and the
// UDP datagrams in it (Ethernet II or Linux cooked capture, IPv4, unfragmented): what a logged
// LiDAR stream is on disk.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grove::importers {

struct UdpDatagram {
  double capture_unix_s = 0.0;  // the capturing host's clock
  int record = 0;               // 0-based record number in the file
  std::uint16_t source_port = 0, destination_port = 0;
  std::vector<std::uint8_t> payload;
};

struct PcapContents {
  std::vector<UdpDatagram> datagrams;
  int records = 0;  // every record in the file
  int not_udp = 0;  // records that are not unfragmented IPv4 UDP (skipped)
};

// Throws InputError naming the file and the record (and its byte offset) for a bad magic number, an
// unknown link type, a record running past the end of the file or a datagram longer than its
// packet.
PcapContents ReadPcap(const std::filesystem::path& file);
PcapContents ParsePcap(const std::string& bytes, const std::string& file);

}  // namespace grove::importers

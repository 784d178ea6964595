#include "importers/pcap.h"

#include "core/error.h"
#include "core/file_io.h"

namespace grove::importers {
namespace {

constexpr std::uint32_t kMagicMicro = 0xa1b2c3d4, kMagicNano = 0xa1b23c4d;
constexpr std::uint32_t kLinkEthernet = 1, kLinkLinuxCooked = 113;

class Reader {
 public:
  Reader(const std::string& bytes, bool swap) : bytes_(bytes), swap_(swap) {}
  std::uint32_t U32(size_t at) const {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(Byte(at + i)) << (8 * (swap_ ? 3 - i : i));
    return v;
  }
  std::uint8_t Byte(size_t at) const { return static_cast<std::uint8_t>(bytes_[at]); }
  std::uint16_t Be16(size_t at) const { return static_cast<std::uint16_t>(Byte(at) << 8 | Byte(at + 1)); }

 private:
  const std::string& bytes_;
  bool swap_;
};

}  // namespace

PcapContents ParsePcap(const std::string& bytes, const std::string& file) {
  const auto fail = [&](const std::string& what) { throw core::InputError(core::Problem{file, 0, 0, "", what}); };
  if (bytes.size() < 24) fail("not a pcap file: " + std::to_string(bytes.size()) + " bytes, shorter than its 24-byte header");
  const Reader little(bytes, false);
  const std::uint32_t magic = little.U32(0);
  bool swap = false;
  if (magic != kMagicMicro && magic != kMagicNano) {
    const Reader big(bytes, true);
    if (big.U32(0) != kMagicMicro && big.U32(0) != kMagicNano)
      fail("not a classic pcap file (magic number unknown; pcapng is not read)");
    swap = true;
  }
  const Reader r(bytes, swap);
  const bool nano = r.U32(0) == kMagicNano;
  const std::uint32_t link = r.U32(20);
  if (link != kLinkEthernet && link != kLinkLinuxCooked)
    fail("link type " + std::to_string(link) + " is not Ethernet (1) or Linux cooked (113)");
  PcapContents out;
  size_t at = 24;
  while (at < bytes.size()) {
    const std::string where = "record " + std::to_string(out.records) + " at byte " + std::to_string(at) + ": ";
    if (at + 16 > bytes.size()) fail(where + "truncated record header");
    const std::uint32_t sec = r.U32(at), frac = r.U32(at + 4), captured = r.U32(at + 8);
    const size_t data = at + 16;
    if (data + captured > bytes.size())
      fail(where + "truncated: " + std::to_string(captured) + " bytes announced, " + std::to_string(bytes.size() - data) +
           " left");
    at = data + captured;
    const int record = out.records++;
    // Link layer → IPv4 → UDP.
    size_t ip = data + (link == kLinkEthernet ? 14 : 16);
    if (ip > at) {
      ++out.not_udp;
      continue;
    }
    const std::uint16_t ethertype = r.Be16(ip - 2);
    if (ethertype != 0x0800 || ip + 20 > at || (r.Byte(ip) >> 4) != 4) {
      ++out.not_udp;
      continue;
    }
    const size_t ihl = static_cast<size_t>(r.Byte(ip) & 0x0f) * 4;
    const bool fragment = (r.Be16(ip + 6) & 0x3fff) != 0;  // more-fragments flag or an offset
    if (r.Byte(ip + 9) != 17 || fragment || ihl < 20 || ip + ihl + 8 > at) {
      ++out.not_udp;
      continue;
    }
    const size_t udp = ip + ihl;
    const std::uint16_t length = r.Be16(udp + 4);
    if (length < 8 || udp + length > at) fail(where + "UDP length " + std::to_string(length) + " runs past the captured packet");
    UdpDatagram d;
    d.capture_unix_s = sec + frac * (nano ? 1e-9 : 1e-6);
    d.record = record;
    d.source_port = r.Be16(udp);
    d.destination_port = r.Be16(udp + 2);
    d.payload.assign(bytes.begin() + static_cast<std::ptrdiff_t>(udp + 8),
                     bytes.begin() + static_cast<std::ptrdiff_t>(udp + length));
    out.datagrams.push_back(std::move(d));
  }
  return out;
}

PcapContents ReadPcap(const std::filesystem::path& file) {
  return ParsePcap(core::ReadFile(file, core::kMaxLogBytes), file.string());
}

}  // namespace grove::importers

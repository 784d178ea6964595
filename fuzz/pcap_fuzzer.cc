// importers::ParsePcap, then importers::DecodeVlp16 on every datagram that is the size of a VLP-16
// data packet: a logged LiDAR stream.
#include "fuzz/fuzz_support.h"
#include "importers/pcap.h"
#include "importers/vlp16.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    const grove::importers::PcapContents pcap = grove::importers::ParsePcap(grove::fuzz::Text(data, size), "fuzz.pcap");
    grove::fuzz::Holds(static_cast<int>(pcap.datagrams.size()) + pcap.not_udp == pcap.records,
                       "datagrams and skipped records do not add up to the records");
    for (const grove::importers::UdpDatagram& d : pcap.datagrams) {
      grove::fuzz::Finite(d.capture_unix_s, "capture time");
      grove::fuzz::Refuses([&] {
        for (const grove::importers::Vlp16Firing& f : grove::importers::DecodeVlp16(d.payload, -1.0, "record")) {
          grove::fuzz::Holds(f.laser >= 0 && f.laser < 16, "a laser id is outside 0..15");
          grove::fuzz::Holds(f.azimuth_rad >= 0 && f.azimuth_rad < 6.2832, "an azimuth is outside [0, 2 pi)");
          grove::fuzz::Holds(std::isfinite(f.range_m) && f.range_m >= 0, "a range is negative or not finite");
          grove::fuzz::Finite(f.t_past_hour_s, "firing time");
        }
      });
    }
  });
  return 0;
}

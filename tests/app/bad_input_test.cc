// The bad-input catalogue (docs/troubleshooting.md): what goes wrong in practice with a Recording's
// files and with a real log, each case refused with a message naming the file (with its line, or
// key, where there is one) — by the reader, as InputError, and by the command, with exit code 2
// and nothing written. The scenario's and the sweep's cases are the tables of cli_test.cc.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>

#include "app/run_folder_reader.h"
#include "core/error.h"
#include "core/nmea.h"
#include "core/panorama.h"
#include "core/png.h"
#include "core/recording.h"
#include "core/tum.h"
#include "eval/metrics_json.h"
#include "support/test_support.h"
#include "support/vlp16_bytes.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// A Recording's own files, read back by the algorithms and the scores.

// A PNG of `width` x `height` grey pixels whose IDAT is cut after `idat_bytes` (all when < 0).
std::string GreyPng(std::uint32_t width, std::uint32_t height, int idat_bytes = -1) {
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& kind, const std::string& data) {
    const std::string body = kind + data;
    return be32(static_cast<std::uint32_t>(data.size())) + body +
           be32(
               static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  };
  std::string raw;
  for (std::uint32_t y = 0; y < std::min<std::uint32_t>(height, 4); ++y)
    raw += std::string(1, '\0') + std::string(std::min<std::uint32_t>(width, 64), 'x');
  std::string packed(compressBound(static_cast<uLong>(raw.size())), '\0');
  uLongf size = static_cast<uLongf>(packed.size());
  compress(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
           static_cast<uLong>(raw.size()));
  packed.resize(size);
  const std::string ihdr = be32(width) + be32(height) + std::string{8, 0, 0, 0, 0};
  const std::string png = "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + chunk("IDAT", packed) + chunk("IEND", "");
  return idat_bytes < 0 ? png : png.substr(0, 8 + 25 + 8 + static_cast<size_t>(idat_bytes));
}

// An input a fuzzer found, as committed in fuzz/regressions/ ("" when it is not there).
std::string Regression(const std::string& name) {
  std::ifstream in(std::string(GROVE_SOURCE_DIR) + "/fuzz/regressions/" + name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct BadFile {
  const char* label;
  std::function<void(const std::string& text)> read;  // the reader, on the file's text
  std::string text;
  const char* expected;  // exactly what InputError says
};

const auto kScans = [](const std::string& t) { core::ParseLadarScans(t, "ladar/scans.csv"); };
const auto kIntrinsics = [](const std::string& t) { core::ParseIntrinsics(t, "camera/intrinsics.yaml"); };
const auto kPoseSigma = [](const std::string& t) { core::ParsePoseUncertainty(t, "camera/pose_uncertainty.yaml"); };
const auto kNmea = [](const std::string& t) { core::ParseNmea(t, "gps/fixes.nmea"); };
const auto kTum = [](const std::string& t) { core::ParseTum(t, "truth/poses.tum"); };
const auto kPng = [](const std::string& t) { core::DecodePng(t, "camera/frame_000000.png"); };
const auto kMetrics = [](const std::string& t) { eval::FlattenMetrics(t, "metrics.json"); };
const auto kSummary = [](const std::string& t) { app::ParseSweepTable(t, "summary.csv", /*summary=*/true); };
const auto kPanorama = [](const std::string& t) { core::ParsePanoramaYaml(t, "truth/panorama.yaml"); };

const std::string kIntrinsicsOk = "width: 640\nheight: 480\nfx: 800\nfy: 800\ncx: 320\ncy: 240\nskew: 0\n";
const std::string kDistortion = "distortion: [0, 0, 0, 0, 0]\n";

const BadFile kBadFiles[] = {
    {"scans: empty file", kScans, "", "ladar/scans.csv:1:1: expected the header t_s,scan,beam,angle_rad,range_m[,elevation_rad]"},
    {"scans: a word for a number", kScans, "t_s,scan,beam,angle_rad,range_m\n0,0,0,0.1,4\n0,0,1,x,4\n",
     "ladar/scans.csv:3:1: malformed row '0,0,1,x,4'"},
    {"scans: NaN range", kScans, "t_s,scan,beam,angle_rad,range_m\n0,0,0,0.1,nan\n",
     "ladar/scans.csv:2:1: malformed row '0,0,0,0.1,nan'"},
    {"scans: NaN time", kScans, "t_s,scan,beam,angle_rad,range_m\nnan,0,0,0.1,4\n",
     "ladar/scans.csv:2:1: malformed row 'nan,0,0,0.1,4'"},
    {"scans: negative range", kScans, "t_s,scan,beam,angle_rad,range_m\n0,0,0,0.1,-4\n",
     "ladar/scans.csv:2:1: malformed row '0,0,0,0.1,-4'"},
    {"scans: missing elevation", kScans, "t_s,scan,beam,angle_rad,range_m,elevation_rad\n0,0,0,0.1,4\n",
     "ladar/scans.csv:2:1: malformed row '0,0,0,0.1,4'"},
    {"intrinsics: YAML syntax", kIntrinsics, "width: [640\n",
     "camera/intrinsics.yaml:2:1: YAML syntax error: end of sequence flow not found"},
    {"intrinsics: not a map", kIntrinsics, "- 640\n",
     "camera/intrinsics.yaml:1:1: expected a map of width, height, fx, fy, cx, cy, skew, distortion"},
    {"intrinsics: missing key", kIntrinsics, "width: 640\n", "camera/intrinsics.yaml: height: missing or not a number"},
    {"pose uncertainty: not a map", kPoseSigma, "- 1\n",
     "camera/pose_uncertainty.yaml:1:1: expected a map of position_sigma_m, rotation_sigma_deg"},
    {"pose uncertainty: missing key", kPoseSigma, "position_sigma_m: 0.001\n",
     "camera/pose_uncertainty.yaml: rotation_sigma_deg: missing or not a number"},
    {"pose uncertainty: negative", kPoseSigma, "position_sigma_m: -0.001\nrotation_sigma_deg: 0\n",
     "camera/pose_uncertainty.yaml:1: position_sigma_m: must be a finite number in [0, 1]"},
    {"pose uncertainty: NaN", kPoseSigma, "position_sigma_m: 0\nrotation_sigma_deg: .nan\n",
     "camera/pose_uncertainty.yaml:2: rotation_sigma_deg: must be a finite number in [0, 90]"},
    {"intrinsics: word for a number", kIntrinsics, "width: 640\nheight: tall\n",
     "camera/intrinsics.yaml:2: height: missing or not a number"},
    {"intrinsics: zero width", kIntrinsics, "width: 0\n" + kIntrinsicsOk.substr(11) + kDistortion,
     "camera/intrinsics.yaml:1: width: must be a whole number of pixels in [1, 100000]"},
    {"intrinsics: fractional height", kIntrinsics, "width: 640\nheight: 480.5\n" + kIntrinsicsOk.substr(23) + kDistortion,
     "camera/intrinsics.yaml:2: height: must be a whole number of pixels in [1, 100000]"},
    {"intrinsics: NaN focal length", kIntrinsics, "width: 640\nheight: 480\nfx: .nan\n" + kIntrinsicsOk.substr(31) + kDistortion,
     "camera/intrinsics.yaml:3: fx: must be a finite number"},
    {"intrinsics: negative focal length", kIntrinsics,
     "width: 640\nheight: 480\nfx: -800\n" + kIntrinsicsOk.substr(31) + kDistortion,
     "camera/intrinsics.yaml: fx: must be positive (pixels)"},
    {"intrinsics: four distortion terms", kIntrinsics, kIntrinsicsOk + "distortion: [0, 0, 0, 0]\n",
     "camera/intrinsics.yaml: distortion: expected a list of five: k1 k2 p1 p2 k3"},
    // Found by fuzz/recording_fuzzer: a missing key is an invalid node, whose type threw.
    {"intrinsics: no distortion key", kIntrinsics, kIntrinsicsOk + "distortiOn: [0, 0, 0, 0, 0]\n",
     "camera/intrinsics.yaml: distortion: expected a list of five: k1 k2 p1 p2 k3"},
    {"intrinsics: word in distortion", kIntrinsics, kIntrinsicsOk + "distortion: [0, 0, a, 0, 0]\n",
     "camera/intrinsics.yaml:8: distortion[2]: missing or not a number"},
    {"nmea: bad checksum", kNmea, "$GPGGA,120000.00,2824.1234,N,08145.6789,W,4,12,0.8,35.2,M,-28.1,M,,*00\n",
     "gps/fixes.nmea:1: NMEA checksum mismatch: the sentence says 00, its characters give 61"},
    {"nmea: not a sentence", kNmea, "GPGGA,120000.00\n", "gps/fixes.nmea:1: not an NMEA sentence ($…*HH)"},
    {"nmea: GGA cut short", kNmea, "$GPGGA,120000.00,2824.1234,N*3F\n", "gps/fixes.nmea:1: GGA needs 15 fields, has 4"},
    // Found by fuzz/nmea_fuzzer: a count too large for an int was cast regardless.
    {"nmea: satellite count beyond any receiver", kNmea,
     "$GPGGA,120000.20,2824.1235,N,08145.6790,W,5,92222222222,1.2,35.3,M,-28.1,M,,*5B\n",
     "gps/fixes.nmea:1: malformed satellite count '92222222222'"},
    {"nmea: NaN altitude", kNmea, "$GPGGA,120000.20,2824.1235,N,08145.6790,W,5,9,1.2,nan,M,-28.1,M,,*21\n",
     "gps/fixes.nmea:1: malformed altitude 'nan'"},
    {"nmea: minute 61", kNmea, "$GPGGA,126100.20,2824.1235,N,08145.6790,W,5,9,1.2,35.3,M,-28.1,M,,*5C\n",
     "gps/fixes.nmea:1: malformed UTC minute '61'"},
    {"tum: seven numbers", kTum, "0 1 2 3 0 0 0\n", "truth/poses.tum:1: expected 8 numbers: t tx ty tz qx qy qz qw"},
    {"tum: not a unit quaternion", kTum, "# t x y z qx qy qz qw\n0 1 2 3 0 0 0 2\n",
     "truth/poses.tum:2: the quaternion is not unit length"},
    {"png: not a PNG", kPng, "GIF89a....", "camera/frame_000000.png: not a PNG file"},
    {"png: truncated image data", kPng, GreyPng(64, 4, 10), "camera/frame_000000.png: corrupt PNG file: truncated PNG"},
    {"png: larger than any frame", kPng, GreyPng(40000, 1),
     "camera/frame_000000.png: 40000 x 1 pixels: larger than 32768 a side"},
    // Found by fuzz/png_fuzzer: libpng's error jumped back over the row buffer (a leak, and
    // undefined behaviour); the error itself was always right.
    {"png: corrupt image data", kPng, Regression("png/longjmp_over_row"),
     "camera/frame_000000.png: corrupt PNG file: IDAT: CRC error"},
    {"panorama: not a mapping", kPanorama, "- 1\n", "truth/panorama.yaml:1:1: expected a mapping of the panorama's fields"},
    {"panorama: zero scale", kPanorama, "px_per_m: 0\n",
     "truth/panorama.yaml:1:11: px_per_m: value 0 is out of range [0.001, 1000000]"},
    {"panorama: unknown key", kPanorama, "widht: 10\n",
     "truth/panorama.yaml:1:1: widht: unknown key 'widht' (did you mean 'width'?)"},
    {"metrics: truncated JSON", kMetrics, "{\"recon\": {\"median_mm\": 4",
     "metrics.json:1:26: not JSON: syntax error while parsing object - unexpected end of input; expected '}'"},
    {"metrics: an array", kMetrics, "[1, 2]", "metrics.json: not a JSON object (metrics.json as 'grove run' writes it)"},
    {"metrics: NaN (not JSON, though Python reads it)", kMetrics, "{\"recon\": {\"median_mm\": NaN}}",
     "metrics.json:1:25: not JSON: syntax error while parsing value - invalid literal; last read: '\"median_mm\": N'"},
    {"metrics: a section that is no object", kMetrics, "{\"recon\": [1, 2]}",
     "metrics.json: recon: expected an object (a stage's section), got array"},
    {"metrics: a number past a double's range", kMetrics, "{\"recon\": {\"median_mm\": 1e999}}",
     "metrics.json: not JSON we read: number overflow parsing '1e999'"},
    {"metrics: nested 50,000 deep", kMetrics, std::string(50000, '[') + std::string(50000, ']'),
     "metrics.json:1:33: nested deeper than 32 levels (metrics.json as 'grove run' writes it has 4)"},
    {"summary.csv: a NaN", kSummary, "point,status,recon.plucker.median_error_m\na,done,nan\n",
     "summary.csv:2: recon.plucker.median_error_m: 'nan' is not a measurement (one not measured is an empty field)"},
    {"summary.csv: a ragged row", kSummary, "point,status,seed\na,done,1,2\n", "summary.csv:2: has 4 fields, the header 3"},
    {"summary.csv: binary", kSummary, std::string("point,status\n\x01\x02\xff", 15),
     "summary.csv:2: a control byte (0x01): not a table 'grove sweep' writes"},
    {"summary.csv: not UTF-8", kSummary, "point,status\na,\xff\n",
     "summary.csv:2: bytes that are not UTF-8: not a table 'grove sweep' writes"},
    {"summary.csv: no point,status header", kSummary, "seed,x\n1,2\n",
     "summary.csv:1: not a summary.csv of 'grove sweep' (point,status,…)"},
};

void PrintTo(const BadFile& c, std::ostream* os) {
  *os << c.label;
}

class BadRecordingFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadRecordingFileTest, TheReaderRefusesItByFileLineAndKey) {
  const BadFile& c = GetParam();
  try {
    c.read(c.text);
    FAIL() << c.label << ": accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), c.expected) << c.label;
  }
}

std::string TestName(const std::string& label) {
  std::string name = label;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadRecordingFileTest, ::testing::ValuesIn(kBadFiles),
                         [](const auto& info) { return TestName(info.param.label); });

// A Recording whose frames are not all there: the loader names the first missing frame.
TEST(BadRecordingTest, AFrameThatPosesListButTheFolderLacksIsNamed) {
  testing::ScratchDir dir;
  fs::create_directories(dir.path() / "camera/frames");
  std::ofstream(dir.path() / "camera/intrinsics.yaml") << kIntrinsicsOk << kDistortion;
  std::ofstream(dir.path() / "camera/poses.tum") << "0 0 0 0 0 0 0 1\n0.2 0 0 0 0 0 0 1\n";
  try {
    core::LoadCameraRecording(dir.path());
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "camera/000000.png").string() + ": missing: camera/poses.tum lists 2 frames");
  }
}

// ---------------------------------------------------------------------------------------------
// Real logs, through `grove import` and `grove run` (platform.type recording).

struct BadLog {
  const char* label;
  std::vector<std::pair<const char*, std::string>> files;  // written into the scratch folder
  const char* command;                                     // grove's arguments there
  const char* expected;                                    // stderr, exactly ('@': the scratch folder)
  std::function<void(const fs::path&)> setup = {};         // what files cannot say: FIFOs, links, folders
};

void Fifo(const fs::path& dir) {
  ASSERT_EQ(::mkfifo((dir / "s.yaml").c_str(), 0644), 0);
}
void Folders(const fs::path& dir) {
  fs::create_directories(dir / "s.yaml");
  fs::create_directories(dir / "logs");
}
void Links(const fs::path& dir) {
  fs::create_symlink("loop2", dir / "loop");
  fs::create_symlink("loop", dir / "loop2");
  fs::create_symlink("nowhere", dir / "dangling");
}

const std::string kTiny = "grove: {trees_per_row: 1, leaves: {area_density_m2_per_m3: 0.2}}\n";

// Beams of one scan (x mm, y mm, z m), as many as asked.
std::string OneScan(int beams) {
  std::string text;
  for (int i = 0; i < beams; ++i) text += "80," + std::to_string(i) + ",0\n";
  return text;
}

// A classic pcap header (Ethernet) and one record announcing more bytes than follow.
std::string PcapHeader() {
  return std::string("\xd4\xc3\xb2\xa1\x02\x00\x04\x00", 8) + std::string(8, '\0') +
         std::string("\xff\xff\x00\x00\x01\x00\x00\x00", 8);
}
std::string TruncatedPcap() {
  return PcapHeader() + std::string(8, '\0') + std::string("\xd8\x04\x00\x00\xd8\x04\x00\x00", 8) + std::string(100, '\0');
}

// A capture of one VLP-16 data packet: good enough to reach the track.
const std::string kCapture = testing::Pcap({{2368, testing::Packet()}}, false);
const std::string kTrack = "80150.95\t1\t2\t3\t4\t5\n80151.10\t1\t2\t3\t4\t5\n";

const BadLog kBadLogs[] = {
    {"pcap: empty file",
     {{"cap.pcap", ""}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "cap.pcap: not a pcap file: 0 bytes, shorter than its 24-byte header\n"},
    {"pcap: not a pcap",
     {{"cap.pcap", std::string(40, 'x')}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "cap.pcap: not a classic pcap file (magic number unknown; pcapng is not read)\n"},
    {"pcap: truncated record",
     {{"cap.pcap", TruncatedPcap()}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "cap.pcap: record 0 at byte 24: truncated: 1240 bytes announced, 100 left\n"},
    {"pcap: no LiDAR data (empty scans)",
     {{"cap.pcap", PcapHeader()}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "cap.pcap: no VLP-16 data packets (UDP port 2368, 1206 bytes)\n"},
    {"pcap: missing file",
     {{"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "cap.pcap: cannot open: No such file or directory\n"},
    {"track: empty",
     {{"cap.pcap", kCapture}, {"t.txt", ""}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt: the track holds no fixes\n"},
    {"track: GPS gap",
     {{"cap.pcap", kCapture}, {"t.txt", "80150.95\t1\t2\t3\t4\t5\n80158.95\t1\t2\t3\t4\t5\n"}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt:2:1: a gap of 8.00 s after line 1 (at most 2.00 s allowed): the track has lost its fixes\n"},
    {"track: time steps back",
     {{"cap.pcap", kCapture}, {"t.txt", "80150.95\t1\t2\t3\t4\t5\n80150.85\t1\t2\t3\t4\t5\n"}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt:2:1: the time 28910.85 s of day does not follow line 1's 28910.95 s\n"},
    {"track: not a time of day",
     {{"cap.pcap", kCapture}, {"t.txt", "80190.95\t1\t2\t3\t4\t5\n"}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt:1:1: the first column is not a UTC time hhmmss.ss\n"},
    {"track: a column short",
     {{"cap.pcap", kCapture}, {"t.txt", "80150.95\t1\t2\t3\t4\n"}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt:1:1: expected 6 columns (utc hhmmss.ss, local s, easting m, northing m, altitude m, time s), found 5\n"},
    {"track: NaN easting",
     {{"cap.pcap", kCapture}, {"t.txt", "80150.95\t1\tnan\t3\t4\t5\n"}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt:1:12: expected a number\n"},
    {"import: offset of two numbers",
     {{"cap.pcap", kCapture}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --offset 1,2 --out out",
     "grove: --offset needs x,y,z in metres, each within ±100, got '1,2'\n"},
    {"import: UTM zone",
     {{"cap.pcap", PcapHeader()}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --utm-zone 99X --out out",
     "grove: --utm-zone needs a zone 1…60 and N or S, e.g. 31N, got '99X'\n"},
    {"sick: empty file (empty scans)", {{"row.csv", ""}}, "import sick-scans row.csv --out out", "row.csv: no scans\n"},
    {"sick: two numbers",
     {{"row.csv", "1,2\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:1:3: expected three comma-separated numbers: x mm, y mm, z m\n"},
    {"sick: NaN position",
     {{"row.csv", "0,-8191,nan\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:1:9: expected three comma-separated numbers: x mm, y mm, z m\n"},
    // Found by fuzz/sick_scans_fuzzer: a point behind the scanner gave an angle beyond ±90°, and a
    // NUL byte hid the rest of its line.
    {"sick: behind the scanner",
     {{"row.csv", "-80,3,0\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:1:1: x, the horizontal distance from the scanner, is negative\n"},
    {"sick: a NUL byte",
     {{"row.csv", std::string("80,3,0\0junk\n", 12)}},
     "import sick-scans row.csv --out out",
     "row.csv:1:7: a NUL byte: not a text line\n"},
    {"sick: steps back along the row",
     {{"row.csv", "0,-8191,0.1\n0,8191,0.1\n0,-8191,0.0\n0,8191,0.0\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:3: the position 0.000000 m steps back along the row from 0.100000 m\n"},
    {"sick: scans of different beam counts",
     {{"row.csv", "0,-8191,0.1\n0,8191,0.1\n0,-8191,0.2\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:3: this scan has 1 beams, the first 2\n"},
    {"import: max gap zero",
     {{"cap.pcap", kCapture}, {"t.txt", kTrack}},
     "import velodyne-pcap cap.pcap --gnss t.txt --max-gap 0 --out out",
     "grove: --max-gap needs seconds in (0, 3600], got '0'\n"},
    {"sick: row spacing zero",
     {{"row.csv", "80,3,0\n"}},
     "import sick-scans row.csv --row-spacing 0 --out out",
     "grove: --row-spacing needs metres in [0.5, 50], got '0'\n"},
    {"sick: row spacing not a number",
     {{"row.csv", "80,3,0\n"}},
     "import sick-scans row.csv --row-spacing 2m --out out",
     "grove: --row-spacing needs metres in [0.5, 50], got '2m'\n"},
    {"run: a recording's truncated pcap",
     {{"cap.pcap", TruncatedPcap()},
      {"t.txt", kTrack},
      {"real.yaml", "platform: {type: recording}\nrecording: {pcap: cap.pcap, gnss: t.txt}\n"}},
     "run real.yaml --out out",
     "@/cap.pcap: record 0 at byte 24: truncated: 1240 bytes announced, 100 left\n"},
    {"run: a recording's GPS gap",
     {{"cap.pcap", kCapture},
      {"t.txt", "80150.95\t1\t2\t3\t4\t5\n80158.95\t1\t2\t3\t4\t5\n"},
      {"real.yaml", "platform: {type: recording}\nrecording: {pcap: cap.pcap, gnss: t.txt}\n"}},
     "run real.yaml --out out",
     "@/t.txt:2:1: a gap of 8.00 s after line 1 (at most 2.00 s allowed): the track has lost its fixes\n"},
    {"run: a recording's empty scans",
     {{"row.csv", ""}, {"real.yaml", "platform: {type: recording}\nrecording: {format: sick_scans, csv: row.csv}\n"}},
     "run real.yaml --out out",
     "@/row.csv: no scans\n"},
    {"sick: a hex number",
     {{"row.csv", "0x50,3,0\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:1:1: expected three comma-separated numbers: x mm, y mm, z m\n"},
    {"sick: x past 1 km",
     {{"row.csv", "1e308,3,0\n"}},
     "import sick-scans row.csv --out out",
     "row.csv:1:1: x is 1e+308 mm, beyond the 1 km a scanner reads\n"},
    {"sick: one scan of 3601 beams",
     {{"row.csv", OneScan(3601)}},
     "import sick-scans row.csv --out out",
     "row.csv:3601: a scan of more than 3600 beams (one per 0.1° of a whole turn): does the third column give each scan's "
     "position along the row?\n"},
    {"sick: row spacing 1e-300",
     {{"row.csv", "80,3,0\n"}},
     "import sick-scans row.csv --row-spacing 1e-300 --out out",
     "grove: --row-spacing needs metres in [0.5, 50], got '1e-300'\n"},
    {"sick: row spacing in hex",
     {{"row.csv", "80,3,0\n"}},
     "import sick-scans row.csv --row-spacing 0x10 --out out",
     "grove: --row-spacing needs metres in [0.5, 50], got '0x10'\n"},
    {"track: an easting past UTM's",
     {{"cap.pcap", kCapture}, {"t.txt", "80150.95\t1\t1e300\t3\t4\t5\n"}},
     "import velodyne-pcap cap.pcap --gnss t.txt --out out",
     "t.txt:1:1: column 3, the easting, is 1e+300 m, outside [0, 1000000]\n"},
    // Inputs that are not regular files, or too large to be what they claim.
    {"scenario: a FIFO", {}, "validate s.yaml", "s.yaml: is a FIFO (a named pipe), expected a regular file\n", Fifo},
    {"scenario: a device", {}, "validate /dev/zero", "/dev/zero: is a device, expected a regular file\n"},
    {"scenario: a folder", {}, "run s.yaml --out out", "s.yaml: is a folder, expected a file\n", Folders},
    {"scenario: a loop of links", {}, "run loop --out out", "loop: is a loop of symbolic links\n", Links},
    {"scenario: over 1 MiB",
     {{"big.yaml", std::string(1 << 20, '#') + "\n"}},
     "validate big.yaml",
     "big.yaml: is larger than the 1048576 bytes this input may have\n"},
    {"recording.csv: a folder",
     {{"real.yaml", "platform: {type: recording}\nrecording: {format: sick_scans, csv: logs}\n"}},
     "validate real.yaml",
     "real.yaml: recording.csv: @/logs: is a folder, expected a file\n",
     Folders},
    {"recording.csv: a loop of links",
     {{"real.yaml", "platform: {type: recording}\nrecording: {format: sick_scans, csv: loop}\n"}},
     "run real.yaml --out out",
     "real.yaml: recording.csv: @/loop: is a loop of symbolic links\n",
     Links},
    {"report: a loop of links", {}, "report loop", "loop/claims.yaml: is a loop of symbolic links\n", Links},
    {"figures: a loop of links", {}, "figures loop", "loop/summary.csv: is a loop of symbolic links\n", Links},
    // The output path, checked before any work.
    {"--out empty", {{"tiny.yaml", kTiny}}, "run tiny.yaml --out ''", "grove: --out '': an empty path names no output folder\n"},
    {"--out with a newline (the printed path would be two lines)",
     {{"tiny.yaml", kTiny}},
     "run tiny.yaml --out \"$(printf 'a\\nb')\"",
     "grove: --out 'a\\x0ab': holds a control character (\\x0a), which an output folder's path may not\n"},
    {"import --out with a tab",
     {{"row.csv", "80,3,0\n"}},
     "import sick-scans row.csv --out \"$(printf 'a\\tb')\"",
     "grove: --out 'a\\x09b': holds a control character (\\x09), which an output folder's path may not\n"},
    {"--out a trailing slash on an existing folder",
     {{"tiny.yaml", kTiny}},
     "run tiny.yaml --out logs/",
     "logs: run folder exists already; choose another --out or remove it\n",
     Folders},
    {"merge --out existing, before any shard is read",
     {{"tiny.yaml", kTiny}},
     "merge nowhere --out tiny.yaml",
     "tiny.yaml: run folder exists already; choose another --out or remove it\n"},
    {"report --out an existing folder (its report.md is not overwritten)",
     {{"tiny.yaml", kTiny}},
     "report . --out logs",
     "logs: run folder exists already; choose another --out or remove it\n",
     Folders},
    {"report --out a dangling link (not written through)",
     {{"tiny.yaml", kTiny}},
     "report . --out dangling",
     "dangling: is a symbolic link to nothing; choose another --out\n",
     Links},
    {"--out given twice",
     {{"tiny.yaml", kTiny}},
     "run tiny.yaml --out a --out b",
     "grove: --out given twice ('--out a', '--out b'): give it once\n"},
    {"-j given twice",
     {{"tiny.yaml", kTiny}},
     "sweep tiny.yaml -j 1 -j 2",
     "grove: --jobs given twice ('-j 1', '-j 2'): give it once\n"},
    {"--quiet given twice",
     {{"tiny.yaml", kTiny}},
     "--quiet run tiny.yaml --quiet --out a",
     "grove: --quiet given 2 times: give it once\n"},
    {"a memory budget of 10^23 bytes",
     {{"tiny.yaml", kTiny}},
     "run tiny.yaml --memory-budget 100000000000000000000000 --out a",
     "grove: --memory-budget needs a size from 1M to 1000T such as 8G, 512M or 60% (of this machine's memory), not "
     "'100000000000000000000000'\n"},
    {"validate --out: a dangling link",
     {{"tiny.yaml", kTiny}},
     "validate tiny.yaml --out dangling",
     "dangling: is a symbolic link to nothing; choose another --out\n",
     Links},
    {"--out under a file",
     {{"tiny.yaml", kTiny}},
     "run tiny.yaml --out tiny.yaml/x",
     "tiny.yaml/x: @/tiny.yaml is not a folder: no run folder can be made under it\n"},
    {"--out a dangling link",
     {{"tiny.yaml", kTiny}},
     "run tiny.yaml --out dangling",
     "dangling: is a symbolic link to nothing; choose another --out\n",
     Links},
    {"render: a pose past 100 km",
     {{"tiny.yaml", kTiny}},
     "render tiny.yaml --pose 1e300,0,1,0,0,0 --out out",
     "grove: --pose needs x,y,z,roll,pitch,yaw (metres within ±100000, degrees within ±360), got '1e300,0,1,0,0,0'\n"},
    {"render: a pose under the ground",
     {{"tiny.yaml", kTiny}},
     "render tiny.yaml --pose 0,-3,-1,0,0,90 --out out",
     "grove: --pose '0,-3,-1,0,0,90': the camera is not above the ground (z must be over 0 m)\n"},
    {"render: a pose inside a trunk",
     {{"tiny.yaml", kTiny}},
     "render tiny.yaml --pose 0.01,0,0.3,0,0,90 --out out --quiet",
     "grove: --pose '0.01,0,0.3,0,0,90': the camera is inside tree 1's trunk (0.010 m from its axis; a trunk's radius is up "
     "to 0.09 m)\n"},
    {"a command that is not UTF-8 (shown escaped)",
     {},
     "\"$(printf 'frob\\377')\"",
     "grove: unknown command 'frob\\xff'; see 'grove --help'\n"},
};

void PrintTo(const BadLog& c, std::ostream* os) {
  *os << c.label;
}

class BadLogTest : public ::testing::TestWithParam<BadLog> {};

TEST_P(BadLogTest, TheCommandExits2NamingTheFileAndWritesNothing) {
  const BadLog& c = GetParam();
  testing::ScratchDir dir;
  for (const auto& [name, bytes] : c.files) std::ofstream(dir.path() / name, std::ios::binary) << bytes;
  if (c.setup) c.setup(dir.path());
  const auto entries = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> inputs = entries();
  const auto r = testing::RunGrove(c.command, dir.path());
  std::string expected = c.expected;
  for (size_t at = expected.find('@'); at != std::string::npos; at = expected.find('@', at + 1)) {
    expected.replace(at, 1, dir.path().string());
  }
  EXPECT_EQ(r.exit_code, 2) << c.label;
  EXPECT_EQ(r.err, expected) << c.label;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(entries(), inputs) << c.label << ": nothing but the inputs is left in the folder";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadLogTest, ::testing::ValuesIn(kBadLogs),
                         [](const auto& info) { return TestName(info.param.label); });

}  // namespace
}  // namespace grove

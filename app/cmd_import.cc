// `grove import`: a real log (a VLP-16 capture with its survey track, SICK LMS-200 row scans) into
// a Recording that the pipeline reads as it reads a simulated one.
#include "app/cli.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "importers/sick_scans.h"
#include "importers/velodyne_import.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kImportHelp = R"(usage: grove import velodyne-pcap PCAP --gnss TRACK [--offset x,y,z] [--utm-zone ZONE]
                                   [--max-gap S] [--out DIR]
       grove import sick-scans CSV [--row-spacing M] [--out DIR]

Makes a Recording of a real log, for the algorithms to read as they read a simulated one:
  ladar/scans.csv  every VLP-16 return (data packets on UDP port 2368; position packets skipped),
                   each firing with its own azimuth and time, on the track's clock (t = 0 at its
                   first fix), azimuth counter-clockwise from the sensor's forward axis
  gps/fixes.nmea   the track (text: UTC hhmmss.ss, local s, UTM easting, northing, altitude, s),
                   UTM → WGS84, moved from the antenna to the LiDAR, as GGA + RMC
  import.yaml      what was read and assumed: counts, the UTM zone, the offset, the origin and
                   the clock's UTC start (sensors.gps.utc_start_unix_s for a scenario)
Options:
  --offset x,y,z   antenna → LiDAR in metres, in the vehicle's frame (x along the travel, y left,
                   z up); default 0,0,0
  --utm-zone ZONE  the track's UTM zone and hemisphere, e.g. 31N (default) or 19S
  --max-gap S      the longest gap allowed between track fixes (default 2 s)
  --max-speed V    track fixes implying a faster move (m/s, 3D) are dropped, counted in
                   import.yaml; dropping more than 5 % refuses the track (default 10 m/s)
  --out DIR        the Recording's folder (default results/import/<pcap name>); never overwritten

sick-scans: SICK LMS-200 scans along a row (x mm from the scanner, y mm below it, z m along the
row; 8191 mm along a beam = no return) as a line_2d LADAR: ladar/scans.csv (t_s = the scan's
number: the log has no clock), odometry/positions.csv (the scanner's logged positions along +x,
instead of GPS) and import.yaml. --out as above (default results/import/<csv name>).
  --row-spacing M  the rows' spacing, the scanner driving the alley's centre: it stands at
                   y = -M/2 with the row's line at y = 0, and returns further than M from it (past
                   the far alley's centre: the next row, through gaps) are dropped as no return
)";

int ImportSick(const std::vector<std::string>& args) {
  const ParsedArgs a("import sick-scans", args, {{"--out", "a folder"}, {"--row-spacing", "metres"}});
  if (a.positional().size() > 1) throw UsageError("import sick-scans takes one CSV");
  if (a.positional().empty()) throw UsageError("import sick-scans needs a CSV file");
  const std::string csv = a.positional()[0];
  const std::optional<fs::path> out = a.OutPath("--out");
  const double row_spacing_m = a.Positive("--row-spacing", "metres", 50.0, 0.5).value_or(0.0);
  core::RunFolder run(out ? fs::path(*out) : fs::path("results/import") / fs::path(csv).stem());
  const importers::SickImportSummary s = importers::ImportSickScans(csv, run.dir(), row_spacing_m);
  run.Commit();
  std::fprintf(stderr, "grove import: %s: %d scans of %d beams (%ld returns) over %.2f m of row\n",
               fs::path(csv).filename().c_str(), s.scans, s.beams_per_scan, s.returns, s.row_length_m);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace

int ImportCommand(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (IsHelp(a)) {
      std::cout << kImportHelp;
      return 0;
    }
  }
  if (!args.empty() && args[0] == "sick-scans") return ImportSick({args.begin() + 1, args.end()});
  if (args.empty() || args[0] != "velodyne-pcap") {
    throw UsageError("import knows two formats: velodyne-pcap and sick-scans; see 'grove import --help'");
  }
  importers::VelodyneImportOptions o;
  const ParsedArgs a("import velodyne-pcap", {args.begin() + 1, args.end()},
                     {{"--gnss", "a track file"},
                      {"--out", "a folder"},
                      {"--offset", "x,y,z in metres"},
                      {"--utm-zone", "a zone such as 31N"},
                      {"--max-gap", "seconds"},
                      {"--max-speed", "metres per second"}});
  if (a.positional().size() > 1) throw UsageError("import velodyne-pcap takes one PCAP");
  if (a.positional().empty()) throw UsageError("import velodyne-pcap needs a PCAP file");
  const std::optional<std::string> pcap = a.positional()[0];
  const std::optional<fs::path> out = a.OutPath("--out");
  o.track = a.Value("--gnss").value_or("");
  if (const auto offset = a.Value("--offset")) {
    const std::string& text = *offset;
    double x = 0, y = 0, z = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &extra) != 3 || !std::isfinite(x + y + z) || std::abs(x) > 100 ||
        std::abs(y) > 100 || std::abs(z) > 100) {
      throw UsageError("--offset needs x,y,z in metres, each within ±100, got '" + text + "'");
    }
    o.antenna_to_lidar_m = Eigen::Vector3d(x, y, z);
  }
  if (const auto utm = a.Value("--utm-zone")) {
    const std::string& text = *utm;
    int zone = 0;
    char hemisphere = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%c", &zone, &hemisphere, &extra) != 2 || zone < 1 || zone > 60 ||
        (hemisphere != 'N' && hemisphere != 'S')) {
      throw UsageError("--utm-zone needs a zone 1…60 and N or S, e.g. 31N, got '" + text + "'");
    }
    o.utm_zone = zone;
    o.north = hemisphere == 'N';
  }
  o.max_gap_s = a.Positive("--max-gap", "seconds", 3600.0).value_or(o.max_gap_s);
  o.gate.max_speed_m_s = a.Positive("--max-speed", "m/s", 1000.0).value_or(o.gate.max_speed_m_s);
  if (o.track.empty()) throw UsageError("import velodyne-pcap needs --gnss TRACK");
  o.pcap = *pcap;
  const auto start = std::chrono::steady_clock::now();
  core::RunFolder run(out ? fs::path(*out) : fs::path("results/import") / o.pcap.stem());
  const importers::VelodyneImportSummary s = importers::ImportVelodynePcap(o, run.dir());
  run.Commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "grove import: %s: %d data packets (%d position packets skipped), %ld returns of %ld firings in %d "
               "rotations over %.2f s (%ld outside the track); %d fixes%s%s; %.2f s\n",
               o.pcap.filename().c_str(), s.data_packets, s.position_packets, s.returns, s.firings, s.scans, s.duration_s,
               s.outside_track, s.fixes, DroppedFixes(s, o.gate).c_str(), RepairedPackets(s).c_str(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace grove::app

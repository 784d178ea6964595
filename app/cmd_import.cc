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
  std::optional<std::string> csv, out;
  double row_spacing_m = 0.0;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw UsageError("--out needs a folder");
      out = args[++i];
    } else if (args[i] == "--row-spacing") {
      if (i + 1 >= args.size()) throw UsageError("--row-spacing needs metres");
      row_spacing_m = PositiveOption("--row-spacing", args[++i], "metres", 50.0);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("unknown option '" + args[i] + "' for import sick-scans");
    } else if (!csv) {
      csv = args[i];
    } else {
      throw UsageError("import sick-scans takes one CSV");
    }
  }
  if (!csv) throw UsageError("import sick-scans needs a CSV file");
  core::RunFolder run(out ? fs::path(*out) : fs::path("results/import") / fs::path(*csv).stem());
  const importers::SickImportSummary s = importers::ImportSickScans(*csv, run.dir(), row_spacing_m);
  run.Commit();
  std::fprintf(stderr, "grove import: %s: %d scans of %d beams (%ld returns) over %.2f m of row\n",
               fs::path(*csv).filename().c_str(), s.scans, s.beams_per_scan, s.returns, s.row_length_m);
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
  std::optional<std::string> pcap, out;
  for (size_t i = 1; i < args.size(); ++i) {
    const auto value = [&](const char* what) -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(args[i] + " needs " + what);
      return args[++i];
    };
    if (args[i] == "--gnss") {
      o.track = value("a track file");
    } else if (args[i] == "--out") {
      out = value("a folder");
    } else if (args[i] == "--offset") {
      const std::string text = value("x,y,z in metres");
      double x = 0, y = 0, z = 0;
      char extra = 0;
      if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &extra) != 3 || !std::isfinite(x + y + z) || std::abs(x) > 100 ||
          std::abs(y) > 100 || std::abs(z) > 100) {
        throw UsageError("--offset needs x,y,z in metres, each within ±100, got '" + text + "'");
      }
      o.antenna_to_lidar_m = Eigen::Vector3d(x, y, z);
    } else if (args[i] == "--utm-zone") {
      const std::string text = value("a zone such as 31N");
      int zone = 0;
      char hemisphere = 0, extra = 0;
      if (std::sscanf(text.c_str(), "%d%c%c", &zone, &hemisphere, &extra) != 2 || zone < 1 || zone > 60 ||
          (hemisphere != 'N' && hemisphere != 'S')) {
        throw UsageError("--utm-zone needs a zone 1…60 and N or S, e.g. 31N, got '" + text + "'");
      }
      o.utm_zone = zone;
      o.north = hemisphere == 'N';
    } else if (args[i] == "--max-gap") {
      o.max_gap_s = PositiveOption("--max-gap", value("seconds"), "seconds", 3600.0);
    } else if (args[i] == "--max-speed") {
      o.gate.max_speed_m_s = PositiveOption("--max-speed", value("metres per second"), "m/s", 1000.0);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UsageError("unknown option '" + args[i] + "' for import velodyne-pcap");
    } else if (!pcap) {
      pcap = args[i];
    } else {
      throw UsageError("import velodyne-pcap takes one PCAP");
    }
  }
  if (!pcap) throw UsageError("import velodyne-pcap needs a PCAP file");
  if (o.track.empty()) throw UsageError("import velodyne-pcap needs --gnss TRACK");
  o.pcap = *pcap;
  const auto start = std::chrono::steady_clock::now();
  core::RunFolder run(out ? fs::path(*out) : fs::path("results/import") / o.pcap.stem());
  const importers::VelodyneImportSummary s = importers::ImportVelodynePcap(o, run.dir());
  run.Commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "grove import: %s: %d data packets (%d position packets skipped), %ld returns of %ld firings in %d "
               "rotations over %.2f s (%ld outside the track); %d fixes%s; %.2f s\n",
               o.pcap.filename().c_str(), s.data_packets, s.position_packets, s.returns, s.firings, s.scans, s.duration_s,
               s.outside_track, s.fixes, DroppedFixes(s, o.gate).c_str(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace grove::app

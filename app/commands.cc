#include "app/commands.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/progress.h"
#include "core/error.h"
#include "core/version.h"

namespace grove::app {
namespace {

constexpr const char* kMainHelp = R"(usage: grove [--help] [--version] COMMAND [ARGS]

Virtual Grove: a simulated citrus grove whose sensors feed real algorithms, scored
against the ground truth only a simulator knows.

commands:
  validate FILE          check a scenario; print every problem as FILE:LINE:COL: key: message
  run [FILE] [--out DIR] run every stage the scenario asks for into a new run folder
                         (default scenario: scenarios/quickstart.yaml)
  scan FILE [--out DIR]  the grove, then the LADAR and GPS carried along the scenario's
                         straight `scan:` pass
  render FILE --pose x,y,z,roll,pitch,yaw [--pose ...] [--out DIR]
                         camera stills of the scenario's grove
  sweep FILE [-j N] [--out DIR] [--slurm [--submit] ...]
                         every point of the scenario's sweep: section, resumable, into
                         summary.csv; on this machine or as a Slurm job array
  figures DIR            matplotlib figures (PNG, SVG) of a run or sweep folder
  report DIR... [--out DIR]
                         one Markdown + HTML page of the headline numbers and figures of
                         every run and sweep folder at or under the DIRs
  import velodyne-pcap PCAP --gnss TRACK [--offset x,y,z] [--utm-zone 31N] [--out DIR]
                         a real VLP-16 capture and its survey track into a Recording
  import sick-scans CSV [--row-spacing M] [--out DIR]
                         real SICK LMS-200 scans along a row into a Recording

Run 'grove COMMAND --help' for a command's options. Any command takes --quiet: no progress
lines on standard error (the summary and errors stay).
exit codes: 0 ok, 2 bad input, 1 run-time failure
)";

// The subcommands by name; each prints its own --help.
struct Subcommand {
  const char* name;
  int (*run)(const std::string& command, const std::vector<std::string>& args);
};

const std::vector<Subcommand>& Subcommands() {
  static const std::vector<Subcommand> table = {
      {"validate", [](const std::string&, const std::vector<std::string>& a) { return ValidateCommand(a); }},
      {"run", RunCommand},
      {"scan", RunCommand},
      {"render", RunCommand},
      {"sweep", [](const std::string&, const std::vector<std::string>& a) { return SweepCommand(a); }},
      {"figures", [](const std::string&, const std::vector<std::string>& a) { return FiguresCommand(a); }},
      {"report", [](const std::string&, const std::vector<std::string>& a) { return ReportCommand(a); }},
      {"import", [](const std::string&, const std::vector<std::string>& a) { return ImportCommand(a); }},
  };
  return table;
}

}  // namespace

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const auto quiet = std::find(args.begin(), args.end(), "--quiet");
  if (quiet != args.end() && quiet != args.begin()) {  // any command's option: no progress lines
    Progress::SetQuiet(true);
    args.erase(quiet);
  }
  try {
    if (args.empty() || IsHelp(args[0])) {
      std::cout << kMainHelp;
      return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
      std::cout << "grove " << core::kVersion << "\n";
      return 0;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const Subcommand& s : Subcommands()) {
      if (command == s.name) return s.run(command, rest);
    }
    throw UsageError("unknown command '" + command + "'; see 'grove --help'");
  } catch (const UsageError& e) {
    std::cerr << "grove: " << e.what() << "\n";
    return 2;
  } catch (const core::InputError& e) {
    for (const core::Problem& p : e.problems()) std::cerr << p.ToString() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grove: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace grove::app

#include "app/commands.h"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/progress.h"
#include "core/error.h"
#include "core/version.h"

namespace grove::app {
namespace {

// The subcommands: name, their lines in `grove --help`, and the entry (given the command's name and
// the arguments after it). Each prints its own --help.
struct Subcommand {
  const char* name;
  const char* help;
  int (*run)(const std::string& command, const std::vector<std::string>& args);
};

int HelpCommand(const std::vector<std::string>& args);

const std::vector<Subcommand>& Subcommands() {
  using Args = const std::vector<std::string>&;
  static const std::vector<Subcommand> table = {
      {"validate", "  validate FILE          check a scenario; print every problem as FILE:LINE:COL: key: message\n",
       [](const std::string&, Args a) { return ValidateCommand(a); }},
      {"run",
       "  run [FILE] [--out DIR] run every stage the scenario asks for into a new run folder\n"
       "                         (default scenario: scenarios/quickstart.yaml)\n",
       RunCommand},
      {"scan",
       "  scan FILE [--out DIR]  the grove, then the LADAR and GPS carried along the scenario's\n"
       "                         straight `scan:` pass\n",
       RunCommand},
      {"render",
       "  render FILE --pose x,y,z,roll,pitch,yaw [--pose ...] [--out DIR]\n"
       "                         camera stills of the scenario's grove\n",
       RunCommand},
      {"sweep",
       "  sweep FILE [-j N] [--out DIR] [--slurm [--submit] ...]\n"
       "                         every point of the scenario's sweep: section, resumable, into\n"
       "                         summary.csv; on this machine or as a Slurm job array\n",
       [](const std::string&, Args a) { return SweepCommand(a); }},
      {"shard",
       "  shard FILE --shards N [--out DIR] [--submit ...]\n"
       "                         a vehicle's drive as a Slurm job array of N shards and a merge job\n",
       [](const std::string&, Args a) { return ShardCommand(a); }},
      {"merge",
       "  merge SHARD... --out DIR\n"
       "                         join the shards of one drive (run --shard K/N) into its run folder\n",
       [](const std::string&, Args a) { return MergeCommand(a); }},
      {"keys", "  keys [--markdown]      every scenario key: type, default, allowed values, unit\n",
       [](const std::string&, Args a) { return KeysCommand(a); }},
      {"files", "  files [--markdown]     every file of a run folder: side, contents and units, frame\n",
       [](const std::string&, Args a) { return FilesCommand(a); }},
      {"help",
       "  help [COMMAND] [--markdown]\n                         this text, a command's --help, or every one as Markdown\n",
       [](const std::string&, Args a) { return HelpCommand(a); }},
      {"figures", "  figures DIR            matplotlib figures (PNG, SVG) of a run or sweep folder\n",
       [](const std::string&, Args a) { return FiguresCommand(a); }},
      {"report",
       "  report DIR... [--out DIR]\n"
       "                         one Markdown + HTML page of the headline numbers and figures of\n"
       "                         every run and sweep folder at or under the DIRs\n",
       [](const std::string&, Args a) { return ReportCommand(a); }},
      {"import",
       "  import velodyne-pcap PCAP --gnss TRACK [--offset x,y,z] [--utm-zone 31N] [--out DIR]\n"
       "                         a real VLP-16 capture and its survey track into a Recording\n"
       "  import sick-scans CSV [--row-spacing M] [--out DIR]\n"
       "                         real SICK LMS-200 scans along a row into a Recording\n",
       [](const std::string&, Args a) { return ImportCommand(a); }},
      {"export",
       "  export RUN --format coco|yolo|yolo-seg|colmap|nerfstudio|kitti [--out DIR]\n"
       "                         a run folder in the field's formats, for algorithms made elsewhere\n",
       [](const std::string&, Args a) { return ExportCommand(a); }},
      {"score",
       "  score RUN --kind detections|points|volumes|tracks|trajectory RESULT [--out DIR]\n"
       "                         a result made elsewhere (COCO detections, a cloud, tree volumes,\n"
       "                         feature tracks, a TUM trajectory) scored against the truth\n",
       [](const std::string&, Args a) { return ScoreCommand(a); }},
  };
  return table;
}

std::string MainHelp() {
  std::string help =
      "usage: grove [--help] [--version] [--quiet] COMMAND [ARGS]\n\n"
      "Virtual Grove: a simulated citrus grove whose sensors feed real algorithms, scored\n"
      "against the ground truth only a simulator knows.\n\n"
      "commands:\n";
  for (const Subcommand& s : Subcommands()) help += s.help;
  return help +
         "\nRun 'grove COMMAND --help' for a command's options. Any command takes --quiet: no progress\n"
         "lines on standard error (the summary and errors stay).\n"
         "exit codes: 0 ok, 2 bad input, 1 run-time failure\n";
}

constexpr const char* kHelpHelp = R"(usage: grove help [COMMAND] [--markdown]

Prints `grove --help`, or COMMAND's --help; --markdown prints every command's as the page
docs/reference/cli.md, which a test holds equal to this output.
)";

// A command's --help text, as it prints it.
std::string HelpOf(const Subcommand& s) {
  std::ostringstream text;
  std::streambuf* const was = std::cout.rdbuf(text.rdbuf());
  try {
    s.run(s.name, {"--help"});
  } catch (...) {
    std::cout.rdbuf(was);
    throw;
  }
  std::cout.rdbuf(was);
  return text.str();
}

int HelpCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("help", args, {{"--markdown"}});
  if (a.help()) {
    std::cout << kHelpHelp;
    return 0;
  }
  if (a.positional().size() > 1) throw UsageError("help takes one command at most");
  if (a.positional().size() == 1) {
    if (a.Has("--markdown")) throw UsageError("--markdown prints every command: give no COMMAND with it");
    for (const Subcommand& s : Subcommands()) {
      if (a.positional()[0] == s.name) {
        std::cout << HelpOf(s);
        return 0;
      }
    }
    throw UsageError("unknown command '" + a.positional()[0] + "'; see 'grove --help'");
  }
  if (!a.Has("--markdown")) {
    std::cout << MainHelp();
    return 0;
  }
  std::cout << "# The `grove` command\n\n"
               "Every command's `--help`, as `grove help --markdown` prints it (a test keeps this page equal to that\n"
               "output: do not edit it by hand).\n\n```text\n"
            << MainHelp() << "```\n";
  for (const Subcommand& s : Subcommands()) {
    if (std::string(s.name) == "help") continue;
    std::cout << "\n## grove " << s.name << "\n\n```text\n" << HelpOf(s) << "```\n";
  }
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    // --quiet, before the command or among its arguments: no progress lines.
    const auto quiets = std::count(args.begin(), args.end(), "--quiet");
    if (quiets > 1) throw UsageError("--quiet given " + std::to_string(quiets) + " times: give it once");
    if (quiets == 1) {
      Progress::SetQuiet(true);
      args.erase(std::find(args.begin(), args.end(), "--quiet"));
    }
    if (args.empty() || IsHelp(args[0])) {
      std::cout << MainHelp();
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
    std::cerr << "grove: " << core::Printable(e.what(), /*keep_line_breaks=*/true) << "\n";
    return 2;
  } catch (const core::InputError& e) {
    for (const core::Problem& p : e.problems()) std::cerr << p.ToString() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that leads nowhere is bad input; the rest (a full disk) is not.
    const int code = e.code().value();
    const bool input = code == ELOOP || code == ENOTDIR || code == ENAMETOOLONG || code == ENOENT || code == EACCES;
    const std::string why = code == ELOOP ? "is a loop of symbolic links" : e.code().message();
    std::cerr << (input ? "" : "grove: error: ") << core::Printable(e.path1().string() + ": " + why) << "\n";
    return input ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "grove: error: " << core::Printable(e.what(), /*keep_line_breaks=*/true) << "\n";
    return 1;
  }
}

}  // namespace grove::app

// What the subcommands of `grove` share: their usage errors, the one option parser, and the entry of
// each (one file each: cmd_validate, cmd_run — run, scan and render —, cmd_sweep, cmd_report —
// report and figures —, cmd_import; commands.cc dispatches by name).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace grove::importers {
struct TrackGate;
struct VelodyneImportSummary;
}  // namespace grove::importers

namespace grove::app {

// Bad usage of the command line: printed as "grove: MESSAGE", exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool IsHelp(const std::string& arg);

// An option a command takes: `name` (and `alias`) with the value `takes` describes ("a folder"),
// or a flag where `takes` is null; given twice it is a UsageError unless `repeatable`.
struct OptionSpec {
  const char* name;
  const char* takes = nullptr;
  const char* alias = nullptr;
  bool repeatable = false;
};

// A command's arguments parsed against its options, the one parser every subcommand uses. A
// UsageError names an unknown option ("unknown option '--x' for sweep") or an option's missing
// value ("--out needs a folder") or one given twice ("--out given twice ('--out a', '--out b'):
// give it once"); anything not starting with '-' is positional. With --help or -h anywhere,
// help() is true and nothing else is checked.
class ParsedArgs {
 public:
  ParsedArgs(const std::string& command, const std::vector<std::string>& args, std::vector<OptionSpec> options);

  bool help() const { return help_; }
  const std::vector<std::string>& positional() const { return positional_; }
  bool Has(std::string_view option) const;
  std::optional<std::string> Value(std::string_view option) const;  // the one given
  // An output folder's path (core::NormalizedOutputPath), or a UsageError naming the option and
  // core::OutputPathProblem's reason.
  std::optional<std::filesystem::path> OutPath(std::string_view option) const;
  std::vector<std::string> Values(std::string_view option) const;  // every one, in order
  // The option's integer value from `low` to `high` (UsageError "-j needs WHAT from LOW to HIGH",
  // as the user spelled the option), or `fallback` when it is not given.
  int Int(std::string_view option, int low, int high, const std::string& what, int fallback) const;
  // The option's decimal number in (0, max], or [min, max] when min > 0 (UsageError "--max-gap needs
  // UNIT in (0, MAX], got 'X'").
  std::optional<double> Positive(std::string_view option, const char* unit, double max, double min = 0.0) const;

 private:
  std::string command_;
  std::vector<OptionSpec> options_;
  struct Given {
    std::string spelling;              // as the user wrote the option
    std::optional<std::string> value;  // none: a flag, or the value is missing at the end
  };
  std::vector<Given> given_;  // in order
  std::vector<std::string> positional_;
  bool help_ = false;
  const OptionSpec* Find(std::string_view spelling) const;
  // What was given of `option`, under either of its names; UsageError `missing` for one whose
  // value is missing ("" : "NAME needs TAKES").
  std::vector<const Given*> Occurrences(std::string_view option, const std::string& missing = "") const;
};

// The decimal number an option's `text` gives, in (0, max] or [min, max]; else a UsageError naming
// the option and its range.
double PositiveOption(const std::string& option, const std::string& text, const char* unit, double max, double min = 0.0);

// "; N dropped (…)": the track fixes the gate dropped, the first lines named, or nothing.
std::string DroppedFixes(const importers::VelodyneImportSummary& s, const importers::TrackGate& gate);
// "; repaired: …": the data packets put back in time order or kept once, or nothing.
std::string RepairedPackets(const importers::VelodyneImportSummary& s);

// An InputError naming the run folder when it is none, or when `missing` (paths under it) is not
// empty: "RUN: WHAT needs A, B, which the run lacks".
void RefuseLacking(const std::filesystem::path& run, const std::vector<std::string>& missing, const std::string& what);

// Each subcommand, given its own arguments (those after its name).
int ValidateCommand(const std::vector<std::string>& args);
int RunCommand(const std::string& command, const std::vector<std::string>& args);  // run, scan, render
int SweepCommand(const std::vector<std::string>& args);
int ReportCommand(const std::vector<std::string>& args);
int FiguresCommand(const std::vector<std::string>& args);
int ImportCommand(const std::vector<std::string>& args);
int ExportCommand(const std::vector<std::string>& args);
int ScoreCommand(const std::vector<std::string>& args);
int MergeCommand(const std::vector<std::string>& args);
int ShardCommand(const std::vector<std::string>& args);
int KeysCommand(const std::vector<std::string>& args);
int FilesCommand(const std::vector<std::string>& args);

}  // namespace grove::app

// What the subcommands of `grove` share: their usage errors, the option helpers, and the entry of
// each (one file each: cmd_validate, cmd_run — run, scan and render —, cmd_sweep, cmd_report —
// report and figures —, cmd_import; commands.cc dispatches by name).
#pragma once

#include <stdexcept>
#include <string>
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

// The number an option's `text` gives, in (0, max]; else a UsageError naming the option and range.
double PositiveOption(const std::string& option, const std::string& text, const char* unit, double max);

// The number after option `args[i]`, from `low` to `high`.
int IntOption(const std::vector<std::string>& args, size_t i, int low, int high, const std::string& what);

// "; N dropped (…)": the track fixes the gate dropped, the first lines named, or nothing.
std::string DroppedFixes(const importers::VelodyneImportSummary& s, const importers::TrackGate& gate);

// Each subcommand, given its own arguments (those after its name).
int ValidateCommand(const std::vector<std::string>& args);
int RunCommand(const std::string& command, const std::vector<std::string>& args);  // run, scan, render
int SweepCommand(const std::vector<std::string>& args);
int ReportCommand(const std::vector<std::string>& args);
int FiguresCommand(const std::vector<std::string>& args);
int ImportCommand(const std::vector<std::string>& args);

}  // namespace grove::app

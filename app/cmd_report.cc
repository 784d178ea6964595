// `grove report` (the results page of run and sweep folders, with the dissertation's claims) and
// `grove figures` (their matplotlib figures).
#include "app/cli.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/report.h"
#include "app/run_folder_reader.h"
#include "core/data_dir.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/recording.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFiguresHelp = R"(usage: grove figures DIR

Draws the figures of a sweep folder (its summary.csv, and summary_by_seed.csv over a seed axis:
every headline metric against every swept parameter, each other axis as a series or a panel,
means with 95 % intervals over the seeds) or of a run folder (its metrics.json and stage files:
each method's errors, the reconstruction, the canopies and their GIS layers, tracking errors by
age, the mosaics, and what the sensors saw: frames beside their true depth and ids, the LADAR
cloud from above and from the side) into DIR/figures/ as PNG and SVG, with matplotlib
(/usr/bin/python3, Debian's python3-matplotlib). A figure that answers one of the dissertation's
is named after it (fig8-11_…, table9-1_…); figures/captions.json holds each one's caption (what
is shown, under which settings, n), which 'grove report' prints beneath it. They are made from
the folder's files alone: anyone with the folder can redraw them.
)";

constexpr const char* kReportHelp = R"(usage: grove report DIR... [--out DIR] [--claims FILE]

Finds the run folders (metrics.json or scenario.yaml) and sweep folders (summary.csv) at or under each DIR (four
levels down at most; a sweep's points count as the sweep) and writes, into --out (default
results/report; a new folder, made whole or not at all, like a run folder),
  report.md     Markdown: per run, its scenario and a table of headline numbers per stage
                (reconstruction, volume, tracking, detection, mosaicing; a row per method);
                per sweep, a row per point with its parameters and each method's headline
  report.html   the same as one HTML page, with each run's grove in 3-D (three.js, offline):
                the glb, the LADAR returns, the reconstructed points and the paths, toggled
  viewer/       the 3-D view's script and each run's data (run-N.data.js)
  claims.md, claims.html
                with --claims FILE (or a DIR holding claims.yaml, as results/reference does):
                each dissertation claim, its quote, the published figure, what the testbed
                measured (mean ± 95 % over the seeds, n), the test and the verdict
                (reproduced, refuted, inconclusive, not measurable); report.* open with a
                one-line-a-claim summary
Each run's section says what drives its numbers (the camera's range and parallax, how many
trees were seen from enough sides, the truth control beside the real front end).
Each folder's figures/*.png (from 'grove figures') are linked, relative to the report. The
report is made from the folders alone, the same bytes each time.
)";

// The figure script shipped with the program (core/data_dir.h).
fs::path FiguresScript() {
  return core::DataFile("scripts/grove_figures.py");
}

}  // namespace

int ReportCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("report", args, {{"--out", "a folder"}, {"--claims", "a claims.yaml"}});
  if (a.help()) {
    std::cout << kReportHelp;
    return 0;
  }
  const std::vector<fs::path> dirs(a.positional().begin(), a.positional().end());
  const fs::path out = a.OutPath("--out").value_or(fs::path("results") / "report");
  core::CheckNewRunFolder(out);  // before reading a folder
  core::WatchInterrupts();       // Ctrl-C and SIGTERM remove the unfinished report
  std::optional<fs::path> claims;
  if (const auto file = a.Value("--claims")) {
    claims = *file;
    if (!fs::is_regular_file(*claims)) throw UsageError("--claims: no file " + claims->string());
  }
  if (dirs.empty()) throw UsageError("report takes one or more DIRs");
  for (const fs::path& d : dirs) {  // a folder of reference sweeps brings its claims
    if (!claims && fs::is_regular_file(d / "claims.yaml")) claims = d / "claims.yaml";
  }
  const ReportFiles r = WriteReport(FindResultFolders(dirs), out, claims);
  std::fprintf(stderr, "grove report: %d runs, %d sweeps%s\n", r.runs, r.sweeps,
               claims ? (", " + std::to_string(r.claims) + " dissertation claims").c_str() : "");
  std::cout << r.markdown.string() << "\n" << r.html.string() << std::endl;
  return 0;
}

int FiguresCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("figures", args, {});
  if (a.help()) {
    std::cout << kFiguresHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError("figures takes exactly one DIR");
  const fs::path dir = a.positional()[0];
  if (!fs::exists(dir / "summary.csv") && !core::Has(dir, core::files::kMetrics) && !core::Has(dir, core::files::kScenario)) {
    throw core::InputError(core::Problem{dir.string(), 0, 0, "",
                                         "neither a sweep folder (summary.csv) nor a run folder (metrics.json, scenario.yaml)"});
  }
  CheckFiguresInputs(dir);  // through the readers `grove report` uses: a damaged file is refused here
  const std::string script = FiguresScript().string(), python = "/usr/bin/python3";
  // Debian's interpreter, isolated from whatever environment is active (a venv, conda, pyenv):
  // named by its absolute path (its prefix comes from argv[0]), -I (no PYTHON* variables, no user
  // site, no script folder on sys.path), and an environment without the variables they set.
  std::vector<std::string> environment = {"PATH=/usr/bin:/bin"};
  for (char** e = environ; *e; ++e) {
    const std::string_view entry(*e);
    bool drop = entry.rfind("PATH=", 0) == 0;
    for (const char* prefix : {"PYTHON", "VIRTUAL_ENV", "CONDA", "PYENV", "MPL", "__PYVENV"})
      drop = drop || entry.rfind(prefix, 0) == 0;
    if (!drop) environment.emplace_back(entry);
  }
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw core::RuntimeError("grove figures: cannot start " + python);
  if (pid == 0) {
    ::execle(python.c_str(), python.c_str(), "-I", script.c_str(), dir.c_str(), static_cast<char*>(nullptr), envp.data());
    std::fprintf(stderr, "grove figures: cannot run %s (install python3 and python3-matplotlib)\n", python.c_str());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return 1;
  return WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 2 ? WEXITSTATUS(status) : 1;  // 2: the script refused a file
}

}  // namespace grove::app

#include "app/commands.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/rng.h"
#include "core/version.h"
#include "scenes/grove.h"
#include "scenes/truth_writer.h"

namespace grove::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultScenario = "scenarios/quickstart.yaml";

// The quickstart in the working folder, else the one of the source tree this was built from.
fs::path DefaultScenario() {
  if (fs::exists(kDefaultScenario)) return kDefaultScenario;
  const fs::path built_from = fs::path(GROVE_SOURCE_DIR) / kDefaultScenario;
  return fs::exists(built_from) ? built_from : fs::path(kDefaultScenario);
}

constexpr const char* kMainHelp = R"(usage: grove [--help] [--version] COMMAND [ARGS]

Virtual Grove: a simulated citrus grove whose sensors feed real algorithms, scored
against the ground truth only a simulator knows.

commands:
  validate FILE          check a scenario; print every problem as FILE:LINE:COL: key: message
  run [FILE] [--out DIR] build the scenario into a new run folder (default scenario:
                         scenarios/quickstart.yaml)

Run 'grove COMMAND --help' for a command's options.
exit codes: 0 ok, 2 bad input, 1 run-time failure
)";

constexpr const char* kValidateHelp = R"(usage: grove validate FILE

Checks a scenario file: syntax, keys (unknown ones get a "did you mean"), types and ranges.
Prints nothing and exits 0 when it is valid; prints every problem as
FILE:LINE:COL: key.path: message and exits 2 otherwise.
)";

constexpr const char* kRunHelp = R"(usage: grove run [FILE] [--out DIR]

Runs a scenario (default scenarios/quickstart.yaml) into a new run folder:
  scenario.yaml   the resolved scenario (every default, the seed, the program version)
  truth/          grove.glb, canopies.csv, fruits.csv, ids.yaml
The folder is results/<name>/<UTC time>-<hash>/ unless --out names one; an existing folder is
never reused. The run folder's path is the last line of standard output.
)";

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool IsHelp(const std::string& arg) { return arg == "--help" || arg == "-h"; }

// Shows progress on stderr only when it is a terminal.
class Progress {
 public:
  Progress() : enabled_(::isatty(STDERR_FILENO) == 1) {}
  ~Progress() { Done(); }
  void Update(const std::string& what, int done, int total) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s %d/%d", what.c_str(), done, total);
    std::fflush(stderr);
    shown_ = true;
  }
  void Done() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

std::string UtcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%SZ", &utc);
  return text;
}

fs::path DefaultRunPath(const Scenario& scenario, const std::string& resolved) {
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx",
                static_cast<unsigned long long>(core::Fnv1a64(resolved)));
  const fs::path base = fs::path("results") / scenario.name / (UtcStamp() + "-" + std::string(hash, 8));
  fs::path path = base;
  for (int n = 2; fs::exists(path); ++n) path = base.string() + "-" + std::to_string(n);
  return path;
}

int Validate(const std::vector<std::string>& args) {
  if (args.size() == 1 && IsHelp(args[0])) {
    std::cout << kValidateHelp;
    return 0;
  }
  if (args.size() != 1) throw UsageError("validate takes exactly one FILE");
  LoadScenario(args[0]);
  return 0;
}

int Run(const std::vector<std::string>& args) {
  std::optional<std::string> file, out;
  for (size_t i = 0; i < args.size(); ++i) {
    if (IsHelp(args[i])) {
      std::cout << kRunHelp;
      return 0;
    }
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw UsageError("--out needs a folder");
      out = args[++i];
    } else if (args[i].rfind("--", 0) == 0) {
      throw UsageError("unknown option '" + args[i] + "' for run");
    } else if (!file) {
      file = args[i];
    } else {
      throw UsageError("run takes one FILE");
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = LoadScenario(file ? fs::path(*file) : DefaultScenario());
  const std::string resolved = ResolvedScenarioYaml(scenario);
  core::RunFolder run(out ? fs::path(*out) : DefaultRunPath(scenario, resolved));

  Progress progress;
  const scenes::Grove grove = scenes::BuildGrove(scenario.grove, scenario.seed, [&](int done, int total) {
    progress.Update("building trees", done, total);
  });
  progress.Done();
  core::WriteFileAtomic(run.dir() / "scenario.yaml", resolved);
  scenes::WriteGroveTruth(grove, run.dir());
  run.Commit();

  long leaves = 0;
  for (const auto& t : grove.trees) leaves += t.leaves;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "grove run: %s: %zu trees, %ld leaves, %zu fruit (%d not placed), %zu triangles in %.2f s\n",
               scenario.name.c_str(), grove.trees.size(), leaves, grove.fruits.size(),
               grove.fruit_placement_failures, grove.TriangleCount(), seconds);
  std::cout << run.final_path().string() << std::endl;
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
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
    if (command == "validate") return Validate(rest);
    if (command == "run") return Run(rest);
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

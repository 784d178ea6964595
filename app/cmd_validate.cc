// `grove validate FILE`: the scenario (and every point of its sweep) checked, nothing run.
#include "app/cli.h"

#include <iostream>
#include <optional>

#include "app/scenario.h"
#include "app/sweep.h"
#include "core/error.h"
#include "core/file_io.h"

namespace grove::app {
namespace {

constexpr const char* kValidateHelp = R"(usage: grove validate FILE [--out DIR]

Checks a scenario file as `grove run` does before any work: the file (a regular file of at most
1 MiB, UTF-8 YAML with each key once), its keys (unknown ones get a "did you mean"), types and
ranges, the real log's files, and each tree's layout (leaves per tree); with a sweep: every point,
and no two values that make one point. Prints nothing and exits 0 when it is valid; prints every
problem as FILE:LINE:COL: key.path: message and exits 2 otherwise. --out DIR checks, as
`grove run --out DIR` would, that a new run folder can be made there.
)";

}  // namespace

int ValidateCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("validate", args, {{"--out", "a folder"}});
  if (a.help()) {
    std::cout << kValidateHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError("validate takes exactly one FILE");
  const std::string& file = a.positional()[0];
  if (!LoadScenario(file).sweep.empty()) ExpandSweep(file);  // every point a valid scenario
  if (const std::optional<std::string> out = a.Value("--out")) {
    if (const std::string problem = core::RunFolderProblem(*out); !problem.empty()) {
      throw core::InputError(core::Problem{out->empty() ? "--out" : *out, 0, 0, "", problem});
    }
  }
  return 0;
}

}  // namespace grove::app

// app::ParsedArgs, the one option parser of every subcommand: arguments (split at NUL bytes) against
// an option table like `grove sweep`'s; a bad command line must end in UsageError.
#include <vector>

#include "app/cli.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text = grove::fuzz::Text(data, size);
  std::vector<std::string> args;
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find('\0', start), text.size());
    args.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  const std::vector<grove::app::OptionSpec> options = {
      {"--out", "a folder"}, {"--jobs", "a number", "-j"}, {"--pose", "x,y,z"}, {"--row-spacing", "metres"}, {"--slurm"}};
  try {
    const grove::app::ParsedArgs a("sweep", args, options);
    if (a.help()) return 0;
    const int jobs = a.Int("--jobs", 1, 256, "a number of processes", 1);
    grove::fuzz::Holds(jobs >= 1 && jobs <= 256, "a number outside its range");
    if (const auto m = a.Positive("--row-spacing", "metres", 50.0, 0.5)) {
      grove::fuzz::Holds(*m >= 0.5 && *m <= 50.0, "a row spacing outside its range");
    }
    (void)a.Values("--pose");
    (void)a.Value("--out");
    (void)a.Has("--slurm");
  } catch (const grove::app::UsageError&) {
  }
  return 0;
}

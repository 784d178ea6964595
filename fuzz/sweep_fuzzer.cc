// app::ExpandSweep: a scenario with a sweep: section, into its points, each a valid scenario
// with its own id, and no two points alike.
#include <algorithm>
#include <set>

#include "app/sweep.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text = grove::fuzz::Text(data, size);
  grove::fuzz::Refuses([&] {
    const grove::app::Scenario base = grove::app::ParseScenario(text, "fuzz.yaml");
    // Each point's grove layout is checked (seconds under the sanitizers for a big grove): keep
    // an input's points × trees small, so the fuzzer explores the expansion, not the layout.
    size_t count = 1;
    for (const grove::app::SweepAxis& axis : base.sweep) count = std::min<size_t>(count * axis.values.size(), 1000);
    if (count * static_cast<size_t>(base.grove.rows * base.grove.trees_per_row) > 64) return;
    const std::vector<grove::app::SweepPoint> points = grove::app::ExpandSweep(base, text, "fuzz.yaml");
    std::set<std::string> ids;
    for (const grove::app::SweepPoint& p : points) {
      grove::fuzz::Holds(p.params.size() == base.sweep.size(), "a point without a value of each key");
      grove::fuzz::Holds(ids.insert(p.id).second, "two points with one id");
      try {
        grove::app::ParseScenario(p.scenario_yaml, "point.yaml");
      } catch (const grove::core::InputError& e) {
        std::fprintf(stderr, "fuzz: a point's scenario is refused: %s\n%s", e.what(), p.scenario_yaml.c_str());
        std::abort();
      }
    }
  });
  return 0;
}

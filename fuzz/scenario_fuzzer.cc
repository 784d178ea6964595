// app::ParseScenario: a scenario file, and the resolved scenario it gives, parsed again.
#include "app/scenario.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    const grove::app::Scenario s = grove::app::ParseScenario(grove::fuzz::Text(data, size), "fuzz.yaml");
    // What a valid scenario resolves to must itself be a valid scenario, with the same meaning.
    const std::string resolved = grove::app::ResolvedScenarioYaml(s);
    try {
      const grove::app::Scenario again = grove::app::ParseScenario(resolved, "resolved.yaml");
      grove::fuzz::Holds(grove::app::ResolvedScenarioYaml(again) == resolved, "the resolved scenario does not resolve to itself");
    } catch (const grove::core::InputError& e) {
      std::fprintf(stderr, "fuzz: the resolved scenario is refused: %s\n%s", e.what(), resolved.c_str());
      std::abort();
    }
  });
  return 0;
}

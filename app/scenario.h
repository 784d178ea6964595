// A scenario file: its name and seed and one section per stage, every key defaulted and
// range-checked. Later stages add their sections (platform, sensors, pipeline, sweep) here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "algos/recon/two_view_pipeline.h"
#include "app/scan_pass.h"
#include "core/config.h"
#include "scenes/grove_options.h"
#include "sim/platform_options.h"
#include "sim/simulate.h"

namespace grove::app {

// The scenario's pipeline: section — the algorithms run on the Recording.
struct PipelineOptions {
  algos::ReconstructOptions reconstruct;
  void Visit(core::FieldVisitor& v);
};

struct Scenario {
  std::string name = "scenario";  // defaults to the file's stem when loaded from a file
  std::uint64_t seed = 1;
  scenes::GroveOptions grove;
  sim::PlatformOptions platform;
  sensors::SensorOptions sensors;
  ScanOptions scan;
  PipelineOptions pipeline;

  void Visit(core::FieldVisitor& v);
};

// Reads and validates a scenario. Throws core::InputError listing every problem, each with
// file, line, column and key path.
Scenario LoadScenario(const std::filesystem::path& file);
// Same, from text: `file` names it in messages, `default_name` (if not empty) names a
// scenario that has no `name:`.
Scenario ParseScenario(const std::string& text, const std::string& file,
                       const std::string& default_name = "");

// What the simulation loop needs of a scenario, over its built grove.
sim::SimulationInputs SimulationInputsOf(const Scenario& scenario, const scenes::Grove& grove);

// The scenario with every default filled in, the seed and the program version.
std::string ResolvedScenarioYaml(const Scenario& scenario);

}  // namespace grove::app

// `grove keys [--markdown]`: every scenario key with its type, default, allowed values and unit,
// walked from the same Visit() the reader walks; `grove files [--markdown]`: every file of a run
// folder, from core/recording.h's table — so neither reference can drift from the code.
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli.h"
#include "app/scenario.h"
#include "core/config.h"
#include "core/ids.h"
#include "core/recording.h"

namespace grove::app {
namespace {

constexpr const char* kKeysHelp = R"(usage: grove keys [--markdown]

Prints every key a scenario may set: its dotted path, its type, its default (as `grove run`
resolves a scenario that does not set it), the values it allows and its unit (from the key's
suffix: _m metres, _deg degrees, _s seconds, …); then the checks across keys that `validate`
and `run` make. --markdown prints the same as the tables of docs/reference/scenario.md, which a
test holds equal to this output. A preset (sensors.camera.preset, sensors.gps.preset) sets the
defaults of the keys after it; the defaults shown are those without one.
)";

struct Key {
  std::string path, type, value, allowed;
};

// The unit a key's name says, "" when it says none.
std::string UnitOf(std::string_view key) {
  const std::pair<std::string_view, std::string_view> suffixes[] = {
      {"_m2_per_m3", "m²/m³"}, {"_rad_s", "rad/s"}, {"_per_m", "per m"}, {"_m_s", "m/s"}, {"_mps", "m/s"},
      {"_m2", "m²"},           {"_m3", "m³"},       {"_mm", "mm"},       {"_deg", "°"},   {"_hz", "Hz"},
      {"_px", "px"},           {"_pct", "%"},       {"_in", "in"},       {"_m", "m"},     {"_s", "s"}};
  for (const auto& [suffix, unit] : suffixes) {
    if (key.size() > suffix.size() && key.substr(key.size() - suffix.size()) == suffix) return std::string(unit);
  }
  if (key.ends_with("fraction") || key.ends_with("probability") || key.ends_with("share")) return "share of 1";
  return "";
}

// What a tree key's default rests on (issue 41): the published citrus measurement, or that none
// was found and the value is an assumption. Found with the search tool, 2026-12-25.
std::string SourceOf(std::string_view key) {
  static const std::pair<std::string_view, std::string_view> sources[] = {
      {"grove.canopy.structure",
       "shoots: a branch skeleton, radii by the pipe model (Shinozaki et al. 1964); shell: the dissertation's canopy, "
       "the default before 2026-12-25"},
      {"grove.canopy.height_m", "Valencia at 9 years: about 3.8 m tall, 3.3–4.4 m by rootstock (Proc. Fla. State Hort. Soc.)"},
      {"grove.canopy.skirt_height_m",
       "trees for mechanical harvest skirted to 36 in (0.9 m) (Roka & Rouse, Proc. Fla. State Hort. Soc.)"},
      {"grove.trunk.radius_m", "trunk cross-sections of 65–172 cm², 9–15 cm across (Morgan et al. 2006 as quoted, not verified)"},
      {"grove.leaves.area_density_m2_per_m3", "assumption: no citrus leaf area density found"},
      {"grove.leaves.leaf_length_m", "sweet orange leaves are 6.5–15 cm long (Morton 1987): the default is at the short end"},
      {"grove.shoots.leaf_length_m", "sweet orange leaves 6.5–15 cm long, 2.5–9.5 cm wide (Morton 1987)"},
      {"grove.shoots.depth_efold_m",
       "assumption: no citrus leaf area profile found; fruit set falls from the outside in (orange light study, "
       "core.ac.uk/works/4969565)"},
      {"grove.shoots.depth_max_m", "assumption: no citrus leaf area profile found"},
      {"grove.shoots.tip_depth_min_m",
       "calibration: the default puts the leaves' convex hull within 5 % of the envelope's (GroveTest), so the "
       "canopy's true volume is its foliage's outline"},
      {"grove.shoots.leaves_per_shoot", "assumption: no citrus measurement found"},
      {"grove.shoots.length_m", "assumption: no citrus measurement found"},
      {"grove.shoots.petiole_length_m", "assumption: no citrus measurement found"},
      {"grove.shoots.phyllotaxis_deg", "assumption: 2/5 phyllotaxis"},
      {"grove.shoots.scaffolds", "assumption: no scaffold count for orange found; scaffolds start 60–120 cm up (uncited)"},
      {"grove.shoots.twig_radius_m", "assumption: no citrus measurement found"},
      {"grove.shoots.peduncle_length_m", "assumption: no citrus measurement found"},
      {"grove.shoots.fruit_south_share",
       "most fruit on the south half (Boswell & Burns 1973, Calif. Agric. 27(12):3–5); the share is not stated: assumed"},
      {"grove.fruit.per_tree",
       "mature orange: 342–639 fruit a tree (NASS: California Valencia 2008–15, Florida 2023–24); the default is "
       "2008–09's Valencia survey; with canopy.structure: shell the default is 60, as the shell always had"},
      {"grove.fruit.radius_m",
       "California Valencia: mean diameter 65.3–65.7 mm (NASS 2008–15); the default's mean is 66 mm, its ±12 % "
       "spread assumed (no distribution found); with canopy.structure: shell the default is 0.035–0.045"},
  };
  for (const auto& [k, source] : sources) {
    if (k == key) return std::string(source);
  }
  return "";
}

std::string Range(double min, double max) {
  return core::FormatReal(min) + " … " + core::FormatReal(max);
}

// Records each field as it is visited, with the path of the sections it lies in.
class KeyLister final : public core::FieldVisitor {
 public:
  std::vector<Key> keys;
  std::vector<std::pair<std::string, std::string>> checks;  // (key, the rule's message)

  void Real(std::string_view key, double& value, double min, double max) override {
    Add(key, "number", core::FormatReal(value), Range(min, max));
  }
  void Integer(std::string_view key, int& value, int min, int max) override {
    Add(key, "integer", std::to_string(value), Range(min, max));
  }
  void Seed(std::string_view key, std::uint64_t& value) override { Add(key, "integer", std::to_string(value), "0 … 2^64 − 1"); }
  void Boolean(std::string_view key, bool& value) override { Add(key, "boolean", value ? "true" : "false", "true, false"); }
  void Name(std::string_view key, std::string& value) override { Add(key, "name", value, "letters, digits, _ . -"); }
  void Path(std::string_view key, std::string& value) override {
    Add(key, "path", value, "a file, relative to the scenario's folder");
  }
  void Choice(std::string_view key, std::string& value, std::span<const std::string_view> allowed) override {
    std::string names;
    for (const std::string_view name : allowed) names += (names.empty() ? "" : ", ") + std::string(name);
    Add(key, "choice", value, names);
  }
  using FieldVisitor::Choice;
  void RealInterval(std::string_view key, core::Interval& value, double min, double max) override {
    Add(key, "[min, max] or a number", "[" + core::FormatReal(value.min) + ", " + core::FormatReal(value.max) + "]",
        "within " + Range(min, max));
  }
  void IntegerInterval(std::string_view key, core::IntInterval& value, int min, int max) override {
    Add(key, "[min, max] or an integer", "[" + std::to_string(value.min) + ", " + std::to_string(value.max) + "]",
        "within " + Range(min, max));
  }
  void Section(std::string_view key, const std::function<void(FieldVisitor&)>& fields) override {
    const std::string outer = prefix_;
    prefix_ = Join(key) + ".";
    fields(*this);
    prefix_ = outer;
  }
  void Require(bool, std::string_view key, std::string_view message) override { checks.emplace_back(Join(key), message); }

 private:
  std::string Join(std::string_view key) const { return prefix_ + std::string(key); }
  void Add(std::string_view key, std::string type, std::string value, std::string allowed) {
    if (Join(key) == "program_version") return;  // written for the record, never read
    keys.push_back({Join(key), std::move(type), std::move(value), std::move(allowed)});
  }
  std::string prefix_;
};

// The checks made before a run that no single key's range says (FindingProblems and the layout).
std::vector<std::string> RunChecks() {
  return {
      "each tree's leaves (its crown's shell area × grove.leaves.area_density_m2_per_m3 ÷ the leaf's area) at most " +
          std::to_string(core::kMaxInstance) +
          ", the id scheme's 16 instance bits: a dense grove of large crowns is refused "
          "at the density key",
      "the run's estimated peak memory within the memory budget, and its estimated writes within the disk budget",
      "a camera stage (reconstruct, tracking, detection, mosaic) only with frames: an arm, a vehicle with its camera, or "
      "the scan: pass with camera: true; the volumetry only with a LADAR: a vehicle or the scan: pass",
      "a vehicle's camera and LADAR above the ground; a LADAR that drops fewer than every beam and reaches the nearest "
      "crown (half the row spacing less the largest crown radius)",
      "an arm's shots above the ground; a tracking or mosaic first_frame before the last frame",
      "not every tree missing; a tree spacing at least the smallest crown radius when the volumetry scores tree by tree",
      "every key a sweep varies read by some point's run",
  };
}

std::string Cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

int KeysCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("keys", args, {{"--markdown"}});
  if (a.help()) {
    std::cout << kKeysHelp;
    return 0;
  }
  if (!a.positional().empty()) throw UsageError("keys takes no FILE");
  Scenario scenario;
  KeyLister lister;
  scenario.Visit(lister);
  if (!a.Has("--markdown")) {
    for (const Key& k : lister.keys) {
      const std::string unit = UnitOf(k.path);
      std::cout << k.path << "  " << k.type << "  default " << (k.value.empty() ? "(none)" : k.value) << "  allowed " << k.allowed
                << (unit.empty() ? "" : "  unit " + unit) << "\n";
    }
    std::cout << "\nchecked across keys:\n";
    for (const auto& [key, message] : lister.checks) std::cout << "  " << key << ": " << message << "\n";
    for (const std::string& check : RunChecks()) std::cout << "  " << check << "\n";
    return 0;
  }
  std::cout << "# Scenario keys\n\n"
               "Every key a scenario may set, as `grove keys --markdown` prints it from the code (a test keeps this page\n"
               "equal to that output: do not edit it by hand). The default is what `grove run` resolves when the key is\n"
               "not set; a preset (`sensors.camera.preset`, `sensors.gps.preset`) sets the defaults of the keys after it.\n";
  std::string section;
  for (size_t i = 0; i < lister.keys.size(); ++i) {
    const Key& k = lister.keys[i];
    const size_t dot = k.path.find('.');
    const std::string top = dot == std::string::npos ? "" : k.path.substr(0, dot);
    if (i == 0 || top != section) {
      section = top;
      std::cout << "\n## " << (top.empty() ? std::string("The top level") : "`" + top + "`") << "\n\n"
                << "| key | type | default | allowed | unit | source |\n|---|---|---|---|---|---|\n";
    }
    std::cout << "| `" << k.path << "` | " << Cell(k.type) << " | " << (k.value.empty() ? "" : "`" + Cell(k.value) + "`") << " | "
              << Cell(k.allowed) << " | " << UnitOf(k.path) << " | " << Cell(SourceOf(k.path)) << " |\n";
  }
  std::cout << "\n## Checked across keys\n\n";
  for (const auto& [key, message] : lister.checks) std::cout << "- `" << key << "`: " << message << "\n";
  for (const std::string& check : RunChecks()) std::cout << "- " << check << "\n";
  return 0;
}

namespace {

constexpr const char* kFilesHelp = R"(usage: grove files [--markdown]

Prints every file a run folder may hold, as core/recording.h names it (the one place the code
spells a run-folder path): its path (NNNNNN a frame's number, <name> a method's), its side —
run (about the run), sensor (what a robot logs: the algorithms' only input), truth (what only
the simulator knows: the scores' input), stage (a pipeline stage's output) —, what it holds with
its units, and the coordinate frame and clock of its values. --markdown prints the same as
docs/reference/recording.md, which a test holds equal to this output.
)";

}  // namespace

int FilesCommand(const std::vector<std::string>& args) {
  const ParsedArgs a("files", args, {{"--markdown"}});
  if (a.help()) {
    std::cout << kFilesHelp;
    return 0;
  }
  if (!a.positional().empty()) throw UsageError("files takes no argument but --markdown");
  if (!a.Has("--markdown")) {
    for (const core::RecordingFile& f : core::RecordingFiles()) {
      std::cout << f.path << "  " << core::SideName(f.side) << "\n  holds: " << f.contents << "\n";
      if (!f.frame.empty()) std::cout << "  frame: " << f.frame << "\n";
    }
    return 0;
  }
  std::cout << "# The Recording's files\n\n"
               "Every file of a run folder, as `grove files --markdown` prints it from `core/recording.h` (a test keeps\n"
               "this page equal to that output: do not edit it by hand). Each is named once there, with the one function\n"
               "that writes it and the one that reads it back. `sensor` files are what a robot logs (the algorithms'\n"
               "only input), `truth` what only the simulator knows (the scores' input), `stage` the pipeline's outputs,\n"
               "`run` about the run. NNNNNN is a frame's number, `<name>` a method's.\n";
  for (const std::string_view side : {"run", "sensor", "truth", "stage"}) {
    std::cout << "\n## " << side << "\n\n| file | holds | frame |\n|---|---|---|\n";
    for (const core::RecordingFile& f : core::RecordingFiles()) {
      if (core::SideName(f.side) != side) continue;
      std::cout << "| `" << f.path << "` | " << Cell(std::string(f.contents)) << " | " << Cell(std::string(f.frame)) << " |\n";
    }
  }
  return 0;
}

}  // namespace grove::app

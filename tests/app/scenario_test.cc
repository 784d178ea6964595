#include "app/scenario.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace grove::app {
namespace {

TEST(ScenarioTest, DefaultsResolveAndReadBackIdentically) {
  const Scenario s = ParseScenario("name: t\nseed: 5\ngrove: {rows: 2}\n", "t.yaml");
  EXPECT_EQ(s.grove.rows, 2);
  EXPECT_EQ(s.grove.trees_per_row, 3);
  const std::string resolved = ResolvedScenarioYaml(s);
  EXPECT_NE(resolved.find("program_version: "), std::string::npos);
  EXPECT_NE(resolved.find("sun_azimuth_deg: 135"), std::string::npos);
  const Scenario again = ParseScenario(resolved, "resolved.yaml");
  EXPECT_EQ(ResolvedScenarioYaml(again), resolved);
}

TEST(ScenarioTest, NameDefaultsToTheGivenName) {
  EXPECT_EQ(ParseScenario("seed: 1\n", "x.yaml", "from_stem").name, "from_stem");
  EXPECT_EQ(ParseScenario("name: own\n", "x.yaml", "from_stem").name, "own");
}

TEST(ScenarioTest, CrossFieldChecksNameTheirKey) {
  try {
    ParseScenario("grove:\n  canopy:\n    height_m: [1.0, 2.0]\n    skirt_height_m: [0.5, 0.9]\n", "c.yaml");
    FAIL();
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].line, 4);
    EXPECT_EQ(e.problems()[0].key, "grove.canopy.skirt_height_m");
  }
}

}  // namespace
}  // namespace grove::app

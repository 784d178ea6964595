// The layers' contract, checked on the sources: each folder includes the project's headers of
// the layers below it only (docs/concepts.md, "Layout"). The algorithms read what a robot logs, so they
// see core/ alone; scoring reads truth and the Recording (core/) alone; only app/ wires modules.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

const std::map<std::string, std::set<std::string>>& Allowed() {
  static const std::map<std::string, std::set<std::string>> allowed = {
      {"core", {"core"}},
      {"scenes", {"core", "scenes"}},
      {"sensors", {"core", "scenes", "sensors"}},
      {"sim", {"core", "scenes", "sensors", "sim"}},
      {"algos", {"core", "algos"}},
      {"eval", {"core", "eval"}},
      {"importers", {"core", "importers"}},
      {"exporters", {"core", "exporters"}},
  };
  return allowed;
}

// "file:line: includes layer/header.h" for every include of `root`'s layers that crosses the
// contract.
std::vector<std::string> Violations(const fs::path& root) {
  std::vector<std::string> found;
  const std::regex include(R"(^\s*#\s*include\s*"([a-z_]+)/([^"]+)\")");
  for (const auto& [layer, may] : Allowed()) {
    if (!fs::is_directory(root / layer)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(root / layer)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".h" || ext == ".cc")) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      std::ifstream in(file);
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        if (std::regex_search(line, m, include) && Allowed().count(m[1]) + (m[1] == "app") > 0 && !may.count(m[1])) {
          found.push_back(fs::relative(file, root).string() + ":" + std::to_string(number) + ": includes " + m[1].str() + "/" +
                          m[2].str());
        }
      }
    }
  }
  return found;
}

TEST(LayersTest, NoLayerIncludesAHeaderAboveIt) {
  const std::vector<std::string> found = Violations(GROVE_SOURCE_DIR);
  std::ostringstream text;
  for (const std::string& v : found) text << v << "\n";
  EXPECT_TRUE(found.empty()) << text.str();
}

TEST(LayersTest, ACrossingIsFoundWithItsFileAndLine) {
  testing::ScratchDir dir;
  fs::create_directories(dir.path() / "algos/recon");
  fs::create_directories(dir.path() / "eval");
  std::ofstream(dir.path() / "algos/recon/a.cc")
      << "#include \"algos/recon/a.h\"\n#include <vector>\n#include \"eval/score.h\"\n";
  std::ofstream(dir.path() / "eval/b.h")
      << "#pragma once\n  #  include \"sim/arm.h\"\n#include \"core/pose.h\"\n#include \"app/x.h\"\n";
  EXPECT_EQ(Violations(dir.path()), (std::vector<std::string>{"algos/recon/a.cc:3: includes eval/score.h",
                                                              "eval/b.h:2: includes sim/arm.h", "eval/b.h:4: includes app/x.h"}));
}

}  // namespace
}  // namespace grove

// metrics.json as numbers by dotted key, for the integration tests (which link grove_eval).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "core/file_io.h"
#include "eval/metrics_json.h"

namespace grove::testing {

inline std::map<std::string, double> ReadMetrics(const std::filesystem::path& file) {
  std::map<std::string, double> out;
  for (const auto& [key, value] : eval::FlattenMetrics(core::ReadFile(file), file.string())) {
    out[key] = std::strtod(value.c_str(), nullptr);
  }
  return out;
}

}  // namespace grove::testing

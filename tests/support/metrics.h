// metrics.json as numbers by dotted key, for the integration tests (which link grove_eval).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "core/file_io.h"
#include "eval/metrics_json.h"

namespace grove::testing {

// Numbers only: a text (a front end's name, a status) or a null (not measured) has no entry, so
// that .at() on it fails instead of reading 0.
inline std::map<std::string, double> ReadMetrics(const std::filesystem::path& file) {
  std::map<std::string, double> out;
  for (const auto& [key, value] : eval::FlattenMetrics(core::ReadFile(file), file.string())) {
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (!value.empty() && *end == '\0') out[key] = x;
  }
  return out;
}

}  // namespace grove::testing

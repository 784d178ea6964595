// metrics.json, read back: every leaf as a dotted key (recon.plucker.rms_error_m) and its value
// as JSON text, in file order — what summary.csv and the figures are made of.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace grove::eval {

// Throws InputError naming `file` when `text` is not a JSON object.
std::vector<std::pair<std::string, std::string>> FlattenMetrics(const std::string& text, const std::string& file);

}  // namespace grove::eval

// The one translation unit that includes nlohmann/json.
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "eval/recon_score.h"

namespace grove::eval {

void WriteReconMetrics(const std::map<std::string, ReconScore>& scores, const std::filesystem::path& file) {
  nlohmann::ordered_json recon = nlohmann::ordered_json::object();
  for (const auto& [name, s] : scores) {
    nlohmann::ordered_json m;
    m["rms_error_m"] = s.rms_error_m;
    m["median_error_m"] = s.median_error_m;
    m["p95_error_m"] = s.p95_error_m;
    m["rms_error_in"] = s.rms_error_m / 0.0254;  // for comparison with the dissertation
    m["reconstructed_fraction"] = s.reconstructed_fraction;
    m["points"] = s.points;
    m["attempted"] = s.attempted;
    m["no_truth"] = s.no_truth;
    nlohmann::ordered_json failures = nlohmann::ordered_json::object();
    for (const auto& [cause, n] : s.failures) failures[cause] = n;
    m["failures"] = failures;
    recon[name] = m;
  }
  nlohmann::ordered_json root;
  root["recon"] = recon;
  core::WriteFileAtomic(file, root.dump(2) + "\n");
}

}  // namespace grove::eval

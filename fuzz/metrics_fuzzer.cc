// eval::FlattenMetrics: metrics.json of a run folder, as summary.csv, grove report and grove
// figures (before Python) read it: bounded nesting, every section an object.
#include "eval/metrics_json.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] { grove::eval::FlattenMetrics(grove::fuzz::Text(data, size), "metrics.json"); });
  return 0;
}

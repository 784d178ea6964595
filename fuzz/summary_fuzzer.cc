// app::ParseSweepTable: a sweep's summary.csv, as grove report and grove figures read it. What it
// accepts is a table: every row as long as the header, no field a NaN or an infinity.
#include <cctype>
#include <string>

#include "app/run_folder_reader.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  grove::fuzz::Refuses([&] {
    const grove::app::SweepTable t = grove::app::ParseSweepTable(grove::fuzz::Text(data, size), "summary.csv", size % 2 == 0);
    grove::fuzz::Holds(t.rows.size() == t.lines.size(), "a row without its line");
    for (const auto& row : t.rows) {
      grove::fuzz::Holds(row.size() == t.header.size(), "a ragged row accepted");
      for (std::string field : row) {
        for (char& c : field) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        grove::fuzz::Holds(field != "nan" && field != "inf" && field != "-inf", "a NaN or infinity accepted");
      }
    }
  });
  return 0;
}

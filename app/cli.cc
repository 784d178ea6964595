#include "app/cli.h"

#include <cstdio>
#include <cstdlib>

#include "importers/velodyne_import.h"

namespace grove::app {

bool IsHelp(const std::string& arg) {
  return arg == "--help" || arg == "-h";
}

double PositiveOption(const std::string& option, const std::string& text, const char* unit, double max) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(x > 0.0 && x <= max)) {
    char range[48];
    std::snprintf(range, sizeof(range), "%g", max);
    throw UsageError(option + " needs " + unit + " in (0, " + range + "], got '" + text + "'");
  }
  return x;
}

int IntOption(const std::vector<std::string>& args, size_t i, int low, int high, const std::string& what) {
  char* end = nullptr;
  const long n = i + 1 < args.size() ? std::strtol(args[i + 1].c_str(), &end, 10) : 0;
  if (i + 1 >= args.size() || args[i + 1].empty() || *end != '\0' || n < low || n > high) {
    throw UsageError(args[i] + " needs " + what + " from " + std::to_string(low) + " to " + std::to_string(high));
  }
  return static_cast<int>(n);
}

std::string DroppedFixes(const importers::VelodyneImportSummary& s, const importers::TrackGate& gate) {
  if (s.dropped_lines.empty()) return "";
  std::string lines;
  for (size_t i = 0; i < s.dropped_lines.size() && i < 3; ++i) lines += (i ? ", " : "") + std::to_string(s.dropped_lines[i]);
  if (s.dropped_lines.size() > 3) lines += ", …";
  char text[160];
  std::snprintf(text, sizeof(text), " (%zu dropped: over %.1f m/s, track line%s %s)", s.dropped_lines.size(), gate.max_speed_m_s,
                s.dropped_lines.size() > 1 ? "s" : "", lines.c_str());
  return text;
}

}  // namespace grove::app

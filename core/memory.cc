#include "core/memory.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace grove::core {
namespace {

// A "Key:   123 kB" line of /proc/self/status, in bytes; 0 when absent.
std::uint64_t StatusKilobytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0 || line.size() <= key.size() || line[key.size()] != ':') continue;
    return std::stoull(line.substr(key.size() + 1)) * 1024;
  }
  return 0;
}

// The cgroup (v2, then v1) memory limit, or 0 when there is none.
std::uint64_t CgroupLimitBytes() {
  for (const char* path : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") continue;
    try {
      return std::stoull(text);
    } catch (const std::exception&) {
      continue;
    }
  }
  return 0;
}

}  // namespace

std::uint64_t PhysicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  const std::uint64_t physical = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
  const std::uint64_t cgroup = CgroupLimitBytes();
  return cgroup > 0 && (physical == 0 || cgroup < physical) ? cgroup : physical;
}

std::uint64_t CurrentRssBytes() {
  return StatusKilobytes("VmRSS");
}

std::uint64_t PeakRssBytes() {
  return StatusKilobytes("VmHWM");
}

bool ResetPeakRss() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

std::string FormatBytes(double bytes) {
  char text[32];
  if (bytes >= 1e9) {
    std::snprintf(text, sizeof(text), "%.2f GB", bytes / 1e9);
  } else if (bytes >= 1e6) {
    std::snprintf(text, sizeof(text), "%.0f MB", bytes / 1e6);
  } else {
    std::snprintf(text, sizeof(text), "%.0f kB", bytes / 1e3);
  }
  return text;
}

}  // namespace grove::core

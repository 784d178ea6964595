// This process's memory as Linux reports it, and the machine's: for the memory budget
// (app/memory_model.h), the run's summary and the benchmarks' per-stage peaks.
#pragma once

#include <cstdint>
#include <string>

namespace grove::core {

// Physical memory of the machine (or the cgroup's limit when lower), bytes.
std::uint64_t PhysicalMemoryBytes();
// The resident set now and its peak since the start or the last ResetPeakRss(), bytes (0 where
// /proc/self/status cannot be read).
std::uint64_t CurrentRssBytes();
std::uint64_t PeakRssBytes();
// Starts a new peak from the resident set now (/proc/self/clear_refs); false where not allowed.
bool ResetPeakRss();
// "1.23 GB" (10^9 bytes), "456 MB", "789 kB".
std::string FormatBytes(double bytes);

}  // namespace grove::core

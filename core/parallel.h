// A fork-join loop on our own threads. Work is split into fixed blocks by index, so what a
// block computes never depends on the thread count or on which thread ran it.
#pragma once

#include <cstddef>
#include <functional>

namespace grove::core {

// Calls body(begin, end) over [0, n) in blocks of `block` indices on `threads` threads (≥ 1).
// Each thread sets flush-to-zero and denormals-are-zero while it works (Embree wants them); the
// calling thread, which works too, gets its modes back. The first
// exception thrown by a body is rethrown after all threads have stopped.
void ParallelFor(size_t n, size_t block, int threads, const std::function<void(size_t, size_t)>& body);

// Threads to use when the user asked for `requested` (0 = all cores).
int ResolveThreads(int requested);

}  // namespace grove::core

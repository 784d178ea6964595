#include "core/parallel.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace grove::core {

void ParallelFor(size_t n, size_t block, int threads, const std::function<void(size_t, size_t)>& body) {
  block = std::max<size_t>(block, 1);
  const size_t blocks = (n + block - 1) / block;
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    const unsigned int saved_csr = _mm_getcsr();
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    for (size_t b = next++; b < blocks; b = next++) {
      try {
        body(b * block, std::min(n, (b + 1) * block));
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = blocks;
      }
    }
    _mm_setcsr(saved_csr);  // the calling thread gets its own modes back
  };
  const int count = std::max(1, std::min<int>(threads, static_cast<int>(std::max<size_t>(blocks, 1))));
  std::vector<std::thread> pool;
  for (int i = 1; i < count; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

int ResolveThreads(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace grove::core

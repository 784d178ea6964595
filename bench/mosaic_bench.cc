// Frames per second of the crop-edge mosaicing stage at Table 7-1's 320×240 (flow measurement,
// crop and paste into 640×480 tiles) against OpenCV's Stitcher (SCANS) on the same 40 frames of a
// textured strip moving 12 px a frame, and against it on every 4th frame as the pipeline runs it.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "algos/mosaic/sequence_mosaic.h"
#include "core/rng.h"

namespace grove::algos {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<core::Image> Frames(int n) {
  const int width = 320 + 12 * n, height = 260;
  core::Image strip = core::Image::Make(width, height, 3);
  core::Rng rng = core::Rng::Stream(1, "bench.strip");
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = strip.Pixel8(x, y);
      p[0] = static_cast<std::uint8_t>(90 + 40 * std::sin(x * 0.05)),
      p[1] = static_cast<std::uint8_t>(110 + 40 * std::cos(y * 0.07)), p[2] = 80;
    }
  }
  for (int k = 0; k < width * height / 500; ++k) {
    const int x0 = rng.UniformInt(0, width - 12), y0 = rng.UniformInt(0, height - 12);
    const auto c = static_cast<std::uint8_t>(rng.UniformInt(0, 255));
    for (int y = y0; y < y0 + 8; ++y) {
      for (int x = x0; x < x0 + 8; ++x) strip.Pixel8(x, y)[k % 3] = c;
    }
  }
  std::vector<core::Image> frames;
  for (int k = 0; k < n; ++k) {
    core::Image f = core::Image::Make(320, 240, 3);
    const int y0 = 10 + static_cast<int>(std::lround(5 * std::sin(0.3 * k)));
    for (int y = 0; y < 240; ++y) std::copy(strip.Pixel8(12 * k, y0 + y), strip.Pixel8(12 * k, y0 + y) + 960, f.Pixel8(0, y));
    frames.push_back(std::move(f));
  }
  return frames;
}

double CropEdgeSeconds(const std::vector<core::Image>& frames) {
  const auto start = Clock::now();
  benchmark::DoNotOptimize(CropEdgeMosaic(frames, 0, MosaicOptions{}, {}));  // tiles kept in memory
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double StitcherSeconds(const std::vector<core::Image>& frames, int every) {
  std::vector<core::Image> subset;
  for (size_t k = 0; k < frames.size(); k += static_cast<size_t>(every)) subset.push_back(frames[k]);
  const auto start = Clock::now();
  std::string status;
  benchmark::DoNotOptimize(StitchScans(subset, &status));
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void BM_CropEdgeVsStitcher(benchmark::State& state) {
  const std::vector<core::Image> frames = Frames(40);
  const int every = static_cast<int>(state.range(0));
  double crop = 0.0, stitch = 0.0;
  int rounds = 0;
  for (auto _ : state) {
    crop += CropEdgeSeconds(frames);
    stitch += StitcherSeconds(frames, every);
    ++rounds;
    state.SetIterationTime(crop / rounds);
  }
  const double n = static_cast<double>(frames.size());
  state.counters["crop_edge_fps"] = n * rounds / crop;
  state.counters["stitcher_fps"] = n * rounds / stitch;  // frames of the sequence covered per second
  state.counters["crop_edge_vs_stitcher"] = stitch / crop;
}
BENCHMARK(BM_CropEdgeVsStitcher)->Arg(1)->Arg(4)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace grove::algos

BENCHMARK_MAIN();

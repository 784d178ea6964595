// Seeded random streams: each component draws from its own stream keyed by
// (scenario seed, component name, work-item index), never by thread or time.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace grove::core {

// xoshiro256** seeded through SplitMix64; samplers are our own so results do not
// depend on the standard library's distributions.
class Rng {
 public:
  static Rng Stream(std::uint64_t seed, std::string_view component, std::uint64_t index = 0);
  // The same streams, with the (seed, component) part hashed once for many indices:
  // Stream(seed, c, i) equals Stream(StreamKey(seed, c), i).
  static std::uint64_t StreamKey(std::uint64_t seed, std::string_view component);
  static Rng Stream(std::uint64_t key, std::uint64_t index);
  explicit Rng(std::uint64_t seed);

  std::uint64_t NextU64();
  double Uniform();                      // [0, 1), 53 random bits
  double Uniform(double lo, double hi);  // [lo, hi)
  int UniformInt(int lo, int hi);        // [lo, hi], unbiased
  double Normal();                       // standard normal (Box–Muller)
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  std::uint64_t s_[4];
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

// Vectors of standard normals, drawn in a fixed order: the last component first. (Written as
// Vector3d(rng.Normal(), rng.Normal(), rng.Normal()) the order would be the compiler's: g++
// evaluates such arguments right to left, clang left to right, and a clang build drew other noise
// from the same seed. Last first is what every g++ build drew, so their runs reproduce.)
Eigen::Vector2d NormalVector2(Rng& rng);
Eigen::Vector3d NormalVector3(Rng& rng);

// FNV-1a of a byte string (stable across platforms and runs); `hash` continues an earlier one,
// so that a file can be digested in pieces.
inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ULL;
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash = kFnv1a64Offset);

// One step of SplitMix64: a well-mixed 64-bit value of `x`.
std::uint64_t SplitMix64(std::uint64_t x);

}  // namespace grove::core

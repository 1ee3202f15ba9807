#pragma once
// Seeded random streams. There is no global generator: each match owns its streams, one per
// purpose (physics noise, see noise, hetero types, ...), derived from the match seed so that
// adding draws to one purpose never shifts another. Draw helpers follow rcssserver's
// src/random.h semantics (drand's no-draw shortcut for empty ranges, irand's no-draw for n<=1).
#include <cstdint>
#include <random>
#include <string_view>

namespace gliders {

class Rng {
 public:
  explicit Rng(std::uint32_t seed) : engine_(seed) {}

  /// A stream for `purpose` derived from `seed`; different purposes give unrelated streams.
  static Rng derive(std::uint64_t seed, std::string_view purpose) {
    std::uint64_t h = seed ^ 0x9E3779B97F4A7C15ULL;
    for (char c : purpose) h = mix(h ^ static_cast<unsigned char>(c));
    return Rng(static_cast<std::uint32_t>(mix(h) >> 32));
  }

  /// Uniform in [lo, hi); swaps reversed bounds; returns the midpoint without drawing if the
  /// range is narrower than 1e-10 (as rcssserver's drand).
  double drand(double lo, double hi) {
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1e-10) return (lo + hi) / 2.0;
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  /// Uniform integer in [0, n-1]; 0 without drawing when n <= 1.
  int irand(int n) {
    if (n <= 1) return 0;
    return std::uniform_int_distribution<int>(0, n - 1)(engine_);
  }
  double ndrand(double mean, double stddev) {
    return std::normal_distribution<double>(mean, stddev)(engine_);
  }
  bool bernoulli(double p) {
    if (p <= 0.0) return false;
    if (p >= 1.0) return true;
    return std::bernoulli_distribution(p)(engine_);
  }
  std::mt19937& engine() { return engine_; }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64 finaliser
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::mt19937 engine_;
};

}  // namespace gliders

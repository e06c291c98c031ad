/// @file seeded_random.h
/// The project's one deterministic random number generator. Its output is the same on every platform and
/// standard library (std::uniform_int_distribution, std::normal_distribution and std::shuffle are not), so a
/// seed names the same random map (thesis ch. 5), tie-breaking, channel faults, perturbations and wind gusts
/// everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>

namespace swarm_coverage {

/// One step of SplitMix64 (Steele, Lea, Flood 2014): advances `state` and returns a well-mixed word.
/// Used to expand a seed into generator states and per-robot streams.
inline std::uint64_t splitMix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// xoshiro256** (Blackman, Vigna 2018) seeded through SplitMix64, with exact integer, real, Bernoulli,
/// Gaussian and shuffle helpers built only on its 64-bit output. Deterministic given the seed.
class SeededRandom {
 public:
  /// A generator whose whole output sequence is determined by `seed`.
  explicit SeededRandom(std::uint64_t seed = 0) { reseed(seed); }

  /// A generator started from the raw xoshiro256** state {s0, s1, s2, s3} (bypassing SplitMix64), e.g. to
  /// compare with published reference output. @throw std::invalid_argument if all four words are 0.
  static SeededRandom fromState(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3) {
    if ((s0 | s1 | s2 | s3) == 0) throw std::invalid_argument("SeededRandom::fromState: the state must not be 0");
    SeededRandom r;
    r.s_[0] = s0;
    r.s_[1] = s1;
    r.s_[2] = s2;
    r.s_[3] = s3;
    return r;
  }

  /// Restarts the sequence of `seed`.
  void reseed(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (std::uint64_t& word : s_) word = splitMix64(&sm);
  }

  /// The next 64 random bits.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform integer in [0, bound), exactly uniform (Lemire's multiply-shift with rejection).
  /// @throw std::invalid_argument if bound == 0.
  std::uint32_t below(std::uint32_t bound) {
    if (bound == 0) throw std::invalid_argument("SeededRandom::below: bound must be positive");
    std::uint64_t m = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next() >> 32)) * bound;
    std::uint32_t low = static_cast<std::uint32_t>(m);
    if (low < bound) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-bound) % bound;
      while (low < threshold) {
        m = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next() >> 32)) * bound;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  /// Uniform double in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

  /// True with probability p (p <= 0: never, p >= 1: always; no draw is consumed in those cases).
  bool bernoulli(double p) {
    if (p <= 0.0) return false;
    if (p >= 1.0) return true;
    return uniform() < p;
  }

  /// A standard normal sample (mean 0, standard deviation 1) by Marsaglia's polar method: a point uniform in
  /// the square [-1, 1)^2 is redrawn until it falls strictly inside the unit disc (probability pi/4), then
  /// x * sqrt(-2 ln(s) / s) with s = x^2 + y^2. The second sample of the pair is discarded, so the state
  /// after a call depends only on the draws it consumed. Uses only +, *, /, std::sqrt (exact in IEEE 754) and
  /// std::log, so it reproduces wherever std::log does (unlike std::normal_distribution, whose algorithm is
  /// left to the standard library).
  double normal() {
    for (;;) {
      const double x = 2.0 * uniform() - 1.0;
      const double y = 2.0 * uniform() - 1.0;
      const double s = x * x + y * y;
      if (s > 0.0 && s < 1.0) return x * std::sqrt(-2.0 * std::log(s) / s);
    }
  }

  /// A normal sample with mean `mean` and standard deviation `stddev` (same units as both).
  /// @throw std::invalid_argument if stddev < 0 or is not finite.
  double normal(double mean, double stddev) {
    if (!(stddev >= 0.0) || !std::isfinite(stddev)) {
      throw std::invalid_argument("SeededRandom::normal: stddev must be finite and >= 0");
    }
    return mean + stddev * normal();
  }

  /// Shuffles [first, last) uniformly (Fisher-Yates from the back, drawing below(i) for i = n .. 2), the
  /// same permutation on every platform (unlike std::shuffle).
  /// @throw std::invalid_argument if the range holds more than 2^32 - 1 elements.
  template <typename RandomIt>
  void shuffle(RandomIt first, RandomIt last) {
    const auto n = std::distance(first, last);
    if (n < 2) return;
    if (static_cast<std::uint64_t>(n) > std::numeric_limits<std::uint32_t>::max()) {
      throw std::invalid_argument("SeededRandom::shuffle: range too long");
    }
    using std::swap;
    for (auto i = static_cast<std::uint32_t>(n); i > 1; --i) swap(first[i - 1], first[below(i)]);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// The seed of robot `robot`'s own stream derived from a run seed (independent streams per robot).
inline std::uint64_t robotSeed(std::uint64_t run_seed, int robot) {
  std::uint64_t state = run_seed ^ (0xD1B54A32D192ED03ULL * (static_cast<std::uint64_t>(robot) + 1));
  return splitMix64(&state);
}

}  // namespace swarm_coverage

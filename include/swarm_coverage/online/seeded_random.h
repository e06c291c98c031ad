/// @file seeded_random.h
/// A small deterministic random number generator whose output is the same on every platform and
/// standard library (std::uniform_int_distribution is not), used for tie-breaking and channel faults.
#pragma once

#include <cstdint>
#include <stdexcept>

namespace swarm_coverage {

/// One step of SplitMix64 (Steele, Lea, Flood 2014): advances `state` and returns a well-mixed word.
/// Used to expand a seed into generator states and per-robot streams.
inline std::uint64_t splitMix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// xoshiro256** (Blackman, Vigna 2018) seeded through SplitMix64. Deterministic given the seed.
class SeededRandom {
 public:
  /// A generator whose whole output sequence is determined by `seed`.
  explicit SeededRandom(std::uint64_t seed = 0) { reseed(seed); }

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

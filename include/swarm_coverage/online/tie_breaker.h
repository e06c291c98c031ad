/// @file tie_breaker.h
/// How the online coverage algorithms break a tie between equally good next vertices (thesis ch. 3:
/// "chooses randomly one of the equally best values").
#pragma once

#include <cstdint>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/seeded_random.h"

namespace swarm_coverage {

/// Breaks a tie between equally good next vertices.
class TieBreaker {
 public:
  virtual ~TieBreaker() = default;
  /// Index in [0, n) of the chosen one of `candidates[0..n)` (listed in increasing vertex id; n >= 2).
  virtual int pick(const VertexId* candidates, int n) = 0;
};

/// Uniformly random tie-breaking from a seeded SeededRandom (same seed, same choices, on every platform).
class RandomTieBreaker : public TieBreaker {
 public:
  explicit RandomTieBreaker(std::uint64_t seed = 0) : random_(seed) {}
  int pick(const VertexId* /*candidates*/, int n) override { return static_cast<int>(random_.below(n)); }
  SeededRandom& random() { return random_; }

 private:
  SeededRandom random_;
};

}  // namespace swarm_coverage

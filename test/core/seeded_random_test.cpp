#include "swarm_coverage/core/seeded_random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace swarm_coverage {
namespace {

TEST(SeededRandom, SplitMix64MatchesReferenceOutput) {
  // Reference sequence of SplitMix64 for seed 1234567 (Vigna's splitmix64.c).
  std::uint64_t state = 1234567;
  EXPECT_EQ(splitMix64(&state), 6457827717110365317ULL);
  EXPECT_EQ(splitMix64(&state), 3203168211198807973ULL);
  EXPECT_EQ(splitMix64(&state), 9817491932198370423ULL);
}

TEST(SeededRandom, Xoshiro256StarStarMatchesReferenceOutput) {
  // Published output of the reference xoshiro256starstar.c from the state {1, 2, 3, 4}.
  SeededRandom r = SeededRandom::fromState(1, 2, 3, 4);
  const std::uint64_t expected[] = {11520ULL,
                                    0ULL,
                                    1509978240ULL,
                                    1215971899390074240ULL,
                                    1216172134540287360ULL,
                                    607988272756665600ULL,
                                    16172922978634559625ULL,
                                    8476171486693032832ULL,
                                    10595114339597558777ULL,
                                    2904607092377533576ULL};
  for (std::uint64_t x : expected) EXPECT_EQ(r.next(), x);
  EXPECT_THROW(SeededRandom::fromState(0, 0, 0, 0), std::invalid_argument);
}

TEST(SeededRandom, SameSeedSameSequenceDifferentSeedDifferent) {
  SeededRandom a(42), b(42), c(43);
  int differences = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differences += x != c.next();
  }
  EXPECT_GT(differences, 95);
  // reseed restarts the sequence.
  SeededRandom d(42);
  const std::uint64_t first = d.next();
  d.next();
  d.reseed(42);
  EXPECT_EQ(d.next(), first);
}

TEST(SeededRandom, BelowIsInRangeAndRoughlyUniform) {
  SeededRandom r(7);
  int histogram[3] = {0, 0, 0};
  const int draws = 30000;
  for (int i = 0; i < draws; ++i) {
    const std::uint32_t x = r.below(3);
    ASSERT_LT(x, 3u);
    ++histogram[x];
  }
  for (int h : histogram) EXPECT_NEAR(h, draws / 3, 500);  // ~ 6 standard deviations
  EXPECT_THROW(r.below(0), std::invalid_argument);
  EXPECT_EQ(r.below(1), 0u);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(SeededRandom, BelowALargeBoundRejectsAndStaysUniform) {
  // bound = 2^31 + 1 rejects about half of the 32-bit draws; values must still split evenly around bound / 2.
  SeededRandom r(5);
  const std::uint32_t bound = (1u << 31) + 1;
  int upper_half = 0;
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) {
    const std::uint32_t x = r.below(bound);
    ASSERT_LT(x, bound);
    upper_half += x > bound / 2;
  }
  EXPECT_NEAR(upper_half, draws / 2, 400);  // sd ~71: more than 5 sd margin
}

TEST(SeededRandom, BernoulliFrequencyAndEdgeCases) {
  SeededRandom r(9);
  int hits = 0;
  const int draws = 40000;
  for (int i = 0; i < draws; ++i) hits += r.bernoulli(0.3);
  EXPECT_NEAR(hits, 0.3 * draws, 460);  // sd ~92: 5 sd margin
  SeededRandom a(1), b(1);
  EXPECT_FALSE(a.bernoulli(0.0));
  EXPECT_TRUE(a.bernoulli(1.0));
  EXPECT_EQ(a.next(), b.next());  // the edge cases consumed no draw
}

TEST(SeededRandom, NormalHasMeanZeroAndUnitStandardDeviation) {
  SeededRandom r(11);
  const int n = 100000;
  double sum = 0.0;
  double sum_sq = 0.0;
  int within_one = 0;
  int beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum_sq += x * x;
    within_one += std::abs(x) < 1.0;
    beyond_two += std::abs(x) > 2.0;
  }
  const double mean = sum / n;
  const double stddev = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.016);    // 5 standard errors (1 / sqrt(n) = 0.0032)
  EXPECT_NEAR(stddev, 1.0, 0.011);  // 5 standard errors (1 / sqrt(2 n) = 0.0022)
  // The shape is Gaussian, not just the first two moments: P(|x| < 1) = 0.6827, P(|x| > 2) = 0.0455.
  EXPECT_NEAR(static_cast<double>(within_one) / n, 0.6827, 0.0074);
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 0.0033);
}

TEST(SeededRandom, NormalWithMeanAndStddev) {
  SeededRandom r(13);
  const int n = 40000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(3.0, 2.0);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 3.0, 0.05);                                  // 5 standard errors (2 / sqrt(n) = 0.01)
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 2.0, 0.036);  // 5 standard errors (0.0071)
  EXPECT_EQ(r.normal(4.0, 0.0), 4.0);
  EXPECT_THROW(r.normal(0.0, -1.0), std::invalid_argument);
  EXPECT_THROW(r.normal(0.0, INFINITY), std::invalid_argument);
  // Same seed, same samples.
  SeededRandom a(21), b(21);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.normal(), b.normal());
}

TEST(SeededRandom, ShuffleIsAPermutationAndUniform) {
  SeededRandom r(17);
  std::vector<int> items = {5, 1, 4, 1, 3};
  r.shuffle(items.begin(), items.end());
  std::vector<int> sorted = items;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{1, 1, 3, 4, 5}));

  // All 6 orders of 3 items, each with probability 1/6: expected 10000 each, sd ~91, 5 sd margin.
  std::map<std::vector<int>, int> orders;
  for (int i = 0; i < 60000; ++i) {
    std::vector<int> three = {0, 1, 2};
    r.shuffle(three.begin(), three.end());
    ++orders[three];
  }
  EXPECT_EQ(orders.size(), 6u);
  for (const auto& order : orders) {
    EXPECT_GT(order.second, 9540);
    EXPECT_LT(order.second, 10460);
  }

  // Ranges of 0 or 1 element consume no draw; the same seed gives the same permutation.
  SeededRandom a(3), b(3);
  std::vector<int> one = {7};
  a.shuffle(one.begin(), one.end());
  a.shuffle(one.begin(), one.begin());
  EXPECT_EQ(one, std::vector<int>{7});
  EXPECT_EQ(a.next(), b.next());
  std::vector<int> x = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<int> y = x;
  a.shuffle(x.begin(), x.end());
  b.shuffle(y.begin(), y.end());
  EXPECT_EQ(x, y);
}

TEST(SeededRandom, RobotSeedsDiffer) {
  EXPECT_NE(robotSeed(1, 0), robotSeed(1, 1));
  EXPECT_NE(robotSeed(1, 0), robotSeed(2, 0));
  EXPECT_EQ(robotSeed(5, 3), robotSeed(5, 3));
}

}  // namespace
}  // namespace swarm_coverage

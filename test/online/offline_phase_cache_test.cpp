// The disk cache of PatrolGRAPH*'s offline phase (issue 16).
#include "swarm_coverage/online/offline_phase_cache.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {
namespace {

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(SWARM_COVERAGE_TEST_TMP) + "/offline_cache_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

TEST(OfflinePhaseCache, KeyDependsOnTheMapAndTheOptions) {
  const NavigationGraph a(loadMap("maps/omega1_6x6.txt"));
  const NavigationGraph b(loadMap("maps/omega2_6x6.txt"));
  TransitionOptimizerOptions options;
  const std::string key = offlinePhaseCacheKey(a, {}, options);
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(key, offlinePhaseCacheKey(NavigationGraph(loadMap("maps/omega1_6x6.txt")), {}, options));
  EXPECT_NE(key, offlinePhaseCacheKey(b, {}, options));
  EXPECT_NE(key, offlinePhaseCacheKey(a, std::vector<double>(a.vertexCount(), 2.0), options));
  TransitionOptimizerOptions other = options;
  other.epsilon = 0.05;
  EXPECT_NE(key, offlinePhaseCacheKey(a, {}, other));
  other = options;
  other.method = OfflinePhaseMethod::kProjectedGradient;
  EXPECT_NE(key, offlinePhaseCacheKey(a, {}, other));
}

TEST(OfflinePhaseCache, SecondRunReadsTheFirstRunsResult) {
  const NavigationGraph g(loadMap("maps/city_20x20.txt"));
  const std::string dir = freshDir("second_run");
  const CachedOfflinePhase first = optimizeTransitionMatrixCached(g, {}, {}, dir);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(first.warning.empty()) << first.warning;
  ASSERT_FALSE(first.file.empty());
  EXPECT_TRUE(std::ifstream(first.file).good());
  const CachedOfflinePhase second = optimizeTransitionMatrixCached(g, {}, {}, dir);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.result.p.probabilities(), first.result.p.probabilities());
  EXPECT_EQ(second.result.residual, first.result.residual);
  EXPECT_EQ(second.result.lower_bound, first.result.lower_bound);
  EXPECT_EQ(second.result.certified, first.result.certified);
  EXPECT_EQ(second.result.method, first.result.method);
  // Other options: a miss, computed again.
  TransitionOptimizerOptions other;
  other.epsilon = 0.05;
  EXPECT_FALSE(optimizeTransitionMatrixCached(g, {}, other, dir).from_cache);
}

TEST(OfflinePhaseCache, BrokenEntryIsRecomputedAndRepaired) {
  const NavigationGraph g(loadMap("maps/omega1_6x6.txt"));
  const std::string dir = freshDir("broken");
  const CachedOfflinePhase first = optimizeTransitionMatrixCached(g, {}, {}, dir);
  std::ofstream(first.file) << "swarm_coverage-transition-matrix 1\ngrid 6 6\nedges 3\n";
  const CachedOfflinePhase second = optimizeTransitionMatrixCached(g, {}, {}, dir);
  EXPECT_FALSE(second.from_cache);
  EXPECT_NE(second.warning.find(first.file + ":3:"), std::string::npos) << second.warning;
  EXPECT_EQ(second.result.p.probabilities(), first.result.p.probabilities());
  EXPECT_TRUE(optimizeTransitionMatrixCached(g, {}, {}, dir).from_cache);  // rewritten
}

TEST(OfflinePhaseCache, UnwritableFolderIsAWarningNotAnError) {
  const NavigationGraph g(loadMap("maps/omega1_4x4.txt"));
  const std::string blocker = freshDir("blocker");
  std::ofstream(blocker) << "a file, not a folder\n";
  const CachedOfflinePhase r = optimizeTransitionMatrixCached(g, {}, {}, blocker + "/sub");
  EXPECT_FALSE(r.from_cache);
  EXPECT_NE(r.warning.find("not written"), std::string::npos) << r.warning;
  EXPECT_TRUE(r.file.empty());
  EXPECT_TRUE(r.result.certified);
  // No folder: no cache at all.
  const CachedOfflinePhase none = optimizeTransitionMatrixCached(g, {}, {}, "");
  EXPECT_TRUE(none.file.empty());
  EXPECT_TRUE(none.warning.empty());
}

TEST(OfflinePhaseCache, DefaultFolderFollowsTheEnvironment) {
  const char* saved_own = std::getenv("SWARM_COVERAGE_CACHE_DIR");
  const char* saved_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string own = saved_own ? saved_own : "", xdg = saved_xdg ? saved_xdg : "";
  ::setenv("SWARM_COVERAGE_CACHE_DIR", "/tmp/own", 1);
  EXPECT_EQ(defaultOfflinePhaseCacheDir(), "/tmp/own");
  ::unsetenv("SWARM_COVERAGE_CACHE_DIR");
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(defaultOfflinePhaseCacheDir(), "/tmp/xdg/swarm_coverage/offline-phase");
  if (saved_own) ::setenv("SWARM_COVERAGE_CACHE_DIR", own.c_str(), 1);
  if (saved_xdg) {
    ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  } else {
    ::unsetenv("XDG_CACHE_HOME");
  }
}

}  // namespace
}  // namespace swarm_coverage

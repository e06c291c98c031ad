#include "swarm_coverage/online/count_map.h"

#include <gtest/gtest.h>

#include <memory>

#include "swarm_coverage/core/seeded_random.h"

namespace swarm_coverage {
namespace {

// 3x2 grid:  0 1 2 / 3 # 5
NavigationGraph smallGraph() {
  GridMap map(3, 2);
  map.setBlocked(1, 1, true);
  return NavigationGraph(map);
}

TEST(EdgeIndex, NumbersEveryDirectedEdgeOnce) {
  const NavigationGraph g = smallGraph();
  const EdgeIndex index(g);
  EXPECT_EQ(index.directedEdgeCount(), 2 * g.edgeCount());
  EXPECT_EQ(index.directedEdgeCount(), 8);  // 0-1, 1-2, 0-3, 2-5
  EXPECT_EQ(index.edgeId(0, 4), -1);
  EXPECT_EQ(index.edgeId(1, 4), -1);
  EXPECT_EQ(index.edgeId(0, 1), index.offset(0));
  EXPECT_EQ(index.edgeId(0, 3), index.offset(0) + 1);
  EXPECT_EQ(index.target(index.edgeId(2, 5)), 5);
  EXPECT_EQ(index.offset(4), index.offset(5));  // blocked cell: no edges
  EXPECT_THROW(index.offset(6), std::out_of_range);
}

TEST(CountMap, AppliesIncrementsAndMaxMergesLrta) {
  const NavigationGraph g = smallGraph();
  auto index = std::make_shared<const EdgeIndex>(g);
  CountMap counts(index, CountFields{true, true, true});
  counts.countStarts({0, 0, 5});
  EXPECT_EQ(counts.visits(0), 2);
  EXPECT_EQ(counts.visits(5), 1);
  CountUpdate u;
  u.robot = 0;
  u.seq = 1;
  u.from = 0;
  u.to = 1;
  u.visit_increment = 1;
  u.edge_increment = 1;
  u.departure_increment = 1;
  u.lrta_value = 3;
  counts.apply(u);
  EXPECT_EQ(counts.visits(1), 1);
  EXPECT_EQ(counts.edgeCount(index->edgeId(0, 1)), 1);
  EXPECT_EQ(counts.edgeCount(index->edgeId(1, 0)), 0);
  EXPECT_EQ(counts.departures(0), 1);
  EXPECT_EQ(counts.lrta(0), 3);
  u.lrta_value = 2;  // a stale, smaller value does not lower it
  counts.apply(u);
  EXPECT_EQ(counts.lrta(0), 3);
  EXPECT_EQ(counts.visits(1), 2);
}

TEST(CountMap, RejectsBrokenUpdates) {
  const NavigationGraph g = smallGraph();
  auto index = std::make_shared<const EdgeIndex>(g);
  CountMap nc(index, CountFields{});
  CountUpdate u;
  u.from = 0;
  u.to = 7;
  u.visit_increment = 1;
  EXPECT_THROW(nc.apply(u), std::out_of_range);
  u.to = 1;
  u.edge_increment = 1;
  EXPECT_THROW(nc.apply(u), std::invalid_argument);  // NC maps keep no edge counts
  CountMap ec(index, CountFields{false, false, true});
  u.to = 5;  // not adjacent to 0
  EXPECT_THROW(ec.apply(u), std::invalid_argument);
}

TEST(UpdateFilter, AcceptsEachMessageOnceToleratingReorder) {
  UpdateFilter filter(2);
  EXPECT_TRUE(filter.accept(0, 1));
  EXPECT_FALSE(filter.accept(0, 1));
  EXPECT_TRUE(filter.accept(0, 3));  // 2 is late
  EXPECT_TRUE(filter.accept(1, 1));  // senders are independent
  EXPECT_TRUE(filter.accept(0, 2));  // the late one is still accepted once
  EXPECT_FALSE(filter.accept(0, 2));
  EXPECT_FALSE(filter.accept(0, 3));
  EXPECT_TRUE(filter.accept(0, 3 + UpdateFilter::kWindow));
  EXPECT_TRUE(filter.accept(0, 4));                                 // exactly at the window's edge
  EXPECT_TRUE(filter.accept(0, 200));                               // a jump beyond the window
  EXPECT_FALSE(filter.accept(0, 200 - UpdateFilter::kWindow - 1));  // too old: treated as lost
  EXPECT_TRUE(filter.accept(0, 200 - UpdateFilter::kWindow));
  EXPECT_THROW(filter.accept(2, 1), std::out_of_range);
  EXPECT_THROW(filter.accept(0, 0), std::invalid_argument);
}

TEST(UpdateFilter, RandomDuplicatesAreAllRejected) {
  UpdateFilter filter(1);
  SeededRandom r(3);
  std::vector<bool> accepted(400, false);
  // Deliver seq 1..399 each twice, shuffled within small blocks (reordering < window).
  for (std::uint32_t block = 0; block < 20; ++block) {
    std::vector<std::uint32_t> batch;
    for (std::uint32_t s = 1 + block * 20; s < 1 + (block + 1) * 20 && s < 400; ++s) {
      batch.push_back(s);
      batch.push_back(s);
    }
    r.shuffle(batch.begin(), batch.end());
    for (std::uint32_t s : batch) {
      const bool ok = filter.accept(0, s);
      EXPECT_NE(ok, accepted[s]) << "seq " << s;
      accepted[s] = accepted[s] || ok;
    }
  }
  for (std::uint32_t s = 1; s < 400; ++s) EXPECT_TRUE(accepted[s]) << s;
}

}  // namespace
}  // namespace swarm_coverage

/// @file test_graphs.h
/// Small hand-checkable graphs shared by the online tests (the offline phase's tests above all).
#pragma once

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace testing_support {

/// 5x4 map with dead ends (delta = 1):
///   . . . . .
///   . # . # .
///   . # . # .
///   # # . # #
inline NavigationGraph deadEndsGraph() {
  GridMap map(5, 4);
  for (int c : {1, 3}) {
    map.setBlocked(1, c, true);
    map.setBlocked(2, c, true);
  }
  for (int c : {0, 1, 3, 4}) map.setBlocked(3, c, true);
  return NavigationGraph(map);
}

}  // namespace testing_support
}  // namespace swarm_coverage

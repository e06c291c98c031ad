// The factory of the online coverage algorithms: the four command-line names.
#include "swarm_coverage/online/online_algorithm_factory.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "online/scripted_run.h"

namespace swarm_coverage {
namespace {

using testing_support::free4x4;

TEST(Factory, KnowsTheFourNamesAndRejectsOthers) {
  const NavigationGraph g = free4x4();
  for (const std::string& name : onlineAlgorithmNames()) EXPECT_EQ(makeOnlineAlgorithm(name, g)->name(), name);
  EXPECT_THROW(makeOnlineAlgorithm("astar", g), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage

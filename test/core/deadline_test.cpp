#include "swarm_coverage/core/deadline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swarm_coverage {
namespace {

TEST(Deadline, HugeAndInfiniteBudgetsSaturateInsteadOfOverflowing) {
  for (double seconds : {1e300, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::max()}) {
    const Deadline deadline = Deadline::after(seconds);
    EXPECT_FALSE(deadline.passed()) << seconds;
    EXPECT_EQ(deadline.timePoint(), Deadline::Clock::time_point::max()) << seconds;
    EXPECT_TRUE(std::isinf(deadline.secondsLeft())) << seconds;
  }
  EXPECT_FALSE(Deadline::never().passed());
  EXPECT_EQ(Deadline::never().timePoint(), Deadline::after(1e300).timePoint());
}

TEST(Deadline, ZeroNegativeAndNanBudgetsHaveAlreadyPassed) {
  for (double seconds : {0.0, -1.0, -1e300, std::nan("")}) {
    const Deadline deadline = Deadline::after(seconds);
    EXPECT_TRUE(deadline.passed()) << seconds;
    EXPECT_LE(deadline.secondsLeft(), 0.0) << seconds;
  }
}

TEST(Deadline, WithinAndEarliestTakeTheEarlierPoint) {
  const Deadline hour = Deadline::after(3600.0);
  EXPECT_FALSE(hour.passed());
  EXPECT_GT(hour.secondsLeft(), 3500.0);
  EXPECT_LE(hour.secondsLeft(), 3600.0);
  const Deadline minute = hour.within(60.0);
  EXPECT_LT(minute.timePoint(), hour.timePoint());
  EXPECT_EQ(minute.within(3600.0).timePoint(), minute.timePoint());  // a later bound changes nothing
  EXPECT_TRUE(hour.within(-1.0).passed());
  EXPECT_EQ(hour.earliest(minute).timePoint(), minute.timePoint());
  EXPECT_EQ(minute.earliest(hour).timePoint(), minute.timePoint());
  EXPECT_EQ(Deadline::never().earliest(hour).timePoint(), hour.timePoint());
}

TEST(Stopwatch, CountsUpFromZeroAndRestarts) {
  Stopwatch watch;
  const double first = watch.seconds();
  EXPECT_GE(first, 0.0);
  EXPECT_GE(watch.seconds(), first);  // steady clock: never backwards
  watch.restart();
  EXPECT_GE(watch.seconds(), 0.0);
  EXPECT_LT(watch.seconds(), 3600.0);
}

}  // namespace
}  // namespace swarm_coverage

// The choice of OpenMP's wait policy (run/wait_policy.hpp): /proc/stat parsed, idle CPUs between
// two readings, and the rule that a run whose threads would not find idle CPUs waits passively.
#include "run/wait_policy.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing;

TEST(WaitPolicy, ReadsTheCpuLineOfProcStat) {
  const CpuTimes t = parse_cpu_times("cpu  100 5 20 300 7 1 2 0 0 0\ncpu0 50 2 10 150 3 0 1 0 0 0\n");
  EXPECT_EQ(t.total, 435);
  EXPECT_EQ(t.idle, 307);  // idle + iowait
  EXPECT_EQ(parse_cpu_times("intr 1 2 3\n").total, 0);
}

TEST(WaitPolicy, CountsTheIdleCpusBetweenTwoReadings) {
  // 2 CPUs, 100 jiffies in all, 50 idle: one CPU idle.
  EXPECT_DOUBLE_EQ(idle_cpus({1000, 400}, {1100, 450}, 2), 1.0);
  EXPECT_DOUBLE_EQ(idle_cpus({1000, 400}, {1100, 500}, 2), 2.0);
  EXPECT_DOUBLE_EQ(idle_cpus({1000, 400}, {1000, 400}, 2), 2.0);  // no time passed: nothing known, idle
}

TEST(WaitPolicy, ABusyMachineMeansPassiveWaiting) {
  EXPECT_FALSE(busy_for(2.0, 2));  // idle: spin, a lone run keeps its speed
  EXPECT_FALSE(busy_for(1.6, 2));  // the sampling's own shell
  EXPECT_TRUE(busy_for(1.0, 2));   // another 1-thread run
  EXPECT_TRUE(busy_for(0.0, 2));   // another 2-thread run
  EXPECT_FALSE(busy_for(0.0, 1));  // one thread never spins for another
}

}  // namespace

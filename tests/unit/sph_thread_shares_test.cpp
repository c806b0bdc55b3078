// The split of the SPH pair sums between threads (plugins/fuel_sph/thread_shares.hpp): equal work
// to start with, then more work to a thread that was faster, within bounds.
#include "fuel_sph/thread_shares.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

using sloshwing::fuel_sph::ThreadShares;

// Running work of n items of one unit each.
std::vector<std::uint64_t> unit_work(std::size_t n) {
  std::vector<std::uint64_t> w(n + 1);
  for (std::size_t k = 0; k <= n; ++k) w[k] = k;
  return w;
}

TEST(ThreadShares, StartsEqualAndCoversEveryItemOnce) {
  ThreadShares s;
  s.prepare(2);
  const auto w = unit_work(1000);
  EXPECT_EQ(s.start(0, w), 0u);
  EXPECT_EQ(s.start(1, w), 500u);
  EXPECT_EQ(s.start(2, w), 1000u);
}

TEST(ThreadShares, MovesWorkToTheFasterThreadWithinBounds) {
  ThreadShares s;
  s.prepare(2);
  const auto w = unit_work(1000);
  // Thread 1 took twice as long for the same work: it is half as fast.
  s.record({1.0, 2.0});
  EXPECT_GT(s.shares()[0], 0.5);
  EXPECT_NEAR(s.shares()[0] + s.shares()[1], 1.0, 1e-12);
  const std::size_t split = s.start(1, w);
  EXPECT_GT(split, 500u);
  // Repeated, the split settles where the times are equal (2/3 to the thread twice as fast)...
  for (int k = 0; k < 40; ++k) {
    const double a = s.shares()[0] / 2.0, b = s.shares()[1] / 1.0;  // speeds 2 and 1
    s.record({a, b});
  }
  EXPECT_NEAR(s.shares()[0], 2.0 / 3.0, 1e-6);
  // ... and a thread ten times slower still keeps half of its equal share.
  for (int k = 0; k < 40; ++k) s.record({s.shares()[0] / 10.0, s.shares()[1] / 1.0});
  EXPECT_NEAR(s.shares()[0], 0.75, 1e-9);
  EXPECT_NEAR(s.shares()[1], 0.25, 1e-9);
}

TEST(ThreadShares, ANewThreadCountStartsEqualAgain) {
  ThreadShares s;
  s.prepare(2);
  s.record({1.0, 3.0});
  s.prepare(3);
  for (double share : s.shares()) EXPECT_NEAR(share, 1.0 / 3.0, 1e-15);
  s.record({0.0, 1.0, 1.0});  // a thread with no measured time: nothing learnt
  for (double share : s.shares()) EXPECT_NEAR(share, 1.0 / 3.0, 1e-15);
}

}  // namespace

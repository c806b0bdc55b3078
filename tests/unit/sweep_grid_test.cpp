// Sweep grids from --vary specifications, and the boundary search on constructed runs with known
// boundaries: a smooth growth curve (a hard crossing) and a band of limit cycles (a soft one).
#include "sweep/sweep_grid.hpp"
#include "constructed_records.hpp"
#include "io/history_file.hpp"
#include "sweep/boundary_search.hpp"
#include "sweep/child_process.hpp"
#include "test_support.hpp"

#include <sloshwing/errors.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using namespace sloshwing::sweep;
using sloshwing::analysis::CycleShape;
using sloshwing::analysis::ResponseKind;

TEST(SweepGrid, RangeIncludesBothEnds) {
  const auto a = parse_vary("structure.speed_index=0.5:1.5:5");
  EXPECT_EQ(a.key, "structure.speed_index");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0.5", "0.75", "1", "1.25", "1.5"}));
}

TEST(SweepGrid, ListOfTomlValues) {
  const auto a = parse_vary("coupling.relaxation=\"aitken\",\"constant\"");
  EXPECT_EQ(a.values, (std::vector<std::string>{"\"aitken\"", "\"constant\""}));
}

TEST(SweepGrid, CartesianProductLastAxisFastest) {
  const auto grid = cartesian_grid({parse_vary("a.x=1,2"), parse_vary("b.y=10:30:3")});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].set_argument(0), "a.x=1");
  EXPECT_EQ(grid[0].set_argument(1), "b.y=10");
  EXPECT_EQ(grid[1].set_argument(1), "b.y=20");
  EXPECT_EQ(grid[3].set_argument(0), "a.x=2");
  EXPECT_EQ(grid[5].index, 5);
}

TEST(SweepGrid, MalformedSpecificationsAreRefused) {
  for (const char* bad : {"speed_index=1:2:3", "a.b", "a.b=1:2", "a.b=1:x:3", "a.b=1:2:0", "a.b=1:2:2.5", "a.b="})
    EXPECT_THROW(parse_vary(bad), sloshwing::InputError) << bad;
}

// A run's verdict made from a growth curve: decaying below zero growth, growing above, except in a
// band [lco_from, lco_to) where the response is a limit cycle of amplitude 0.1 (v - lco_from).
RunVerdict verdict(double v, double growth, double lco_from = INFINITY, double lco_to = INFINITY) {
  RunVerdict r;
  r.frequency = 2.0;
  if (v >= lco_from && v < lco_to) {
    r.kind = ResponseKind::limit_cycle;
    r.shape = CycleShape::steady;
    r.growth = 0.001;
    r.amplitude = 0.1 * (v - lco_from);
    return r;
  }
  r.growth = growth;
  r.kind = growth < -1e-3 ? ResponseKind::decaying : growth > 1e-3 ? ResponseKind::growing : ResponseKind::neutral;
  return r;
}

// A search of [low, high] to `tolerance`, its coarse scan of `scan` runs (0: the options' own).
BoundaryOptions interval(double low, double high, double tolerance, int scan = 0) {
  BoundaryOptions o;
  o.speed_low = low;
  o.speed_high = high;
  o.tolerance = tolerance;
  if (scan > 0) o.scan_points = scan;
  return o;
}

// A run stopped before its end, with the growth rate its record had up to the stop (NaN: none).
RunVerdict stopped_run(double growth) {
  RunVerdict r;
  r.kind = ResponseKind::stopped;
  r.growth = growth;
  r.problem = "stopped at 8 deg after 12 periods";
  return r;
}

TEST(BoundarySearch, FindsTheCrossingOfASmoothGrowthCurve) {
  const BoundaryOptions o = interval(0.5, 3.0, 1e-6, 6);
  auto run = [](double v) { return verdict(v, 0.3 * (v - 2.37) + 0.05 * (v - 2.37) * (v - 2.37)); };
  const auto b = search_boundaries(run, o);
  ASSERT_TRUE(b.found) << b.problem;
  EXPECT_NEAR(b.speed, 2.37, 1e-5);
  EXPECT_LT(b.evaluations, 20);
  EXPECT_EQ(b.frequency, 2.0);
  EXPECT_FALSE(b.soft);  // no limit cycles: the band has no width
  EXPECT_EQ(b.band_end, b.speed);
}

TEST(BoundarySearch, FindsBothEndsOfABandOfLimitCycles) {
  // Decay below 0.8 (growth -0.1 there), limit cycles on [0.8, 1.05), growth above.
  const BoundaryOptions o = interval(0.5, 1.5, 0.005, 5);
  auto run = [](double v) { return verdict(v, v < 0.8 ? -0.1 : 0.2, 0.8, 1.05); };
  const auto b = search_boundaries(run, o);
  ASSERT_TRUE(b.found) << b.problem;
  EXPECT_TRUE(b.soft);
  // Bisection on both: each within its final bracket, half the tolerance either side.
  EXPECT_NEAR(b.speed, 0.8, 0.005 * 0.8);
  EXPECT_NEAR(b.band_end, 1.05, 0.005 * 1.05);
  EXPECT_LE(b.evaluations, o.max_evaluations);
  int cycles = 0;
  for (const auto& r : b.runs) cycles += r.kind == ResponseKind::limit_cycle;
  EXPECT_GE(cycles, 2);
}

TEST(BoundarySearch, ABracketLeftWideByARunThatCouldNotBeJudgedSaysSo) {
  // The 40 % tank at M 0.825 in miniature: decay at 0.5, a swing that no 50-period record can
  // judge between 0.6 and 0.7, limit cycles from 0.7 to 1.05. The scan brackets the onset in
  // 0.5-0.8 (its 0.65 undetermined), and the bisection's first run, 0.65 again, cannot narrow it.
  const BoundaryOptions o = interval(0.5, 1.4, 0.02, 7);
  auto run = [](double v) {
    if (v > 0.6 && v < 0.7) {
      RunVerdict r;
      r.kind = ResponseKind::undetermined;
      r.growth = -0.02;
      r.problem = "the record beats and its window holds fewer than three envelope periods";
      return r;
    }
    return verdict(v, v < 0.6 ? -0.06 : 0.2, 0.7, 1.05);
  };
  const auto b = search_boundaries(run, o);
  ASSERT_TRUE(b.found) << b.problem;
  EXPECT_NEAR(b.speed, 0.65, 1e-9);
  EXPECT_NE(b.problem.find("the onset lies between speed 0.5 and 0.8, not narrowed"), std::string::npos) << b.problem;
  EXPECT_NE(b.problem.find("could not be judged: the record beats"), std::string::npos) << b.problem;
  // The band's end was narrowed: nothing said of it.
  EXPECT_EQ(b.problem.find("band's end"), std::string::npos) << b.problem;
  EXPECT_NEAR(b.band_end, 1.05, 0.02 * 1.05);
}

TEST(BoundarySearch, ReportsLimitCyclesThatReachTheTopOfTheInterval) {
  const BoundaryOptions o = interval(0.5, 1.0, 0.01);
  const auto b = search_boundaries([](double v) { return verdict(v, -0.1, 0.7, INFINITY); }, o);
  ASSERT_TRUE(b.found) << b.problem;
  EXPECT_TRUE(b.soft);
  EXPECT_TRUE(std::isnan(b.band_end));
  EXPECT_NE(b.problem.find("top of the interval"), std::string::npos) << b.problem;
}

TEST(BoundarySearch, StoppedRunsEndTheBandAndTheBoundarySaysItRestsOnThem) {
  // Decay below 0.8, limit cycles on [0.8, 1.05), and above that every run stops at its pitch
  // limit before its end (its growth rate unknown: NaN).
  const BoundaryOptions o = interval(0.5, 1.5, 0.005);
  auto run = [](double v) { return v < 1.05 ? verdict(v, -0.1, 0.8, 1.05) : stopped_run(NAN); };
  const auto b = search_boundaries(run, o);
  ASSERT_TRUE(b.found) << b.problem;
  EXPECT_TRUE(b.soft);
  EXPECT_NEAR(b.band_end, 1.05, 0.005 * 1.05);
  EXPECT_TRUE(b.rests_on_stopped);
  for (const auto& r : b.runs) EXPECT_NE(r.kind, ResponseKind::growing) << r.speed;
}

TEST(BoundarySearch, AStoppedRunIsPastTheOnsetWhateverItsTrendBeforeTheStop) {
  // Above 1.0 every run stops (its trend before the stop read as a slow decay, -0.05 /s): it left
  // the small amplitudes, so the onset lies below it, never above.
  const BoundaryOptions o = interval(0.5, 1.5, 0.005);
  auto run = [](double v) { return v < 1.0 ? verdict(v, -0.1) : stopped_run(-0.05); };
  const auto b = search_boundaries(run, o);
  ASSERT_TRUE(b.found) << b.problem;
  EXPECT_LE(b.speed, 1.0 + 0.005);
  EXPECT_GE(b.speed, 0.75);
  EXPECT_TRUE(b.rests_on_stopped);
}

TEST(BoundarySearch, ABoundaryOfDecayingAndGrowingRunsDoesNotRestOnStoppedOnes) {
  const BoundaryOptions o = interval(0.5, 1.5, 0.005);
  EXPECT_FALSE(search_boundaries([](double v) { return verdict(v, v - 1.0); }, o).rests_on_stopped);
}

std::filesystem::path constructed_history(const std::string& name, const std::function<double(double)>& envelope) {
  return sloshwing::test::history_of_pitch(name, envelope);
}

TEST(BoundarySearch, TwoStartsThatCloseOnOneAmplitudeMakeALimitCycleWithItsBand) {
  // The small start alone is bounded but at its start's amplitude (neutral, from 0.018 onto
  // 0.02); with the start from 0.04 the two close on 0.02: a limit cycle.
  const auto small = constructed_history("small", [](double t) { return 0.02 - 0.002 * std::exp(-t / 20); });
  const auto high = constructed_history("high", [](double t) { return 0.02 + 0.02 * std::exp(-t / 20); });
  const RunVerdict alone = verdict_of_run(0.95, small, "structure/alpha");
  EXPECT_EQ(alone.kind, ResponseKind::neutral);
  BoundaryOptions o;
  o.high_start = "structure.initial_alpha_rate=0.06";
  EXPECT_TRUE(needs_high_start(alone, o));
  const RunVerdict both = verdict_of_two_starts(0.95, small, high, "structure/alpha");
  EXPECT_EQ(both.kind, ResponseKind::limit_cycle);
  EXPECT_EQ(both.both_starts, "limit-cycle");
  EXPECT_NEAR(both.band_low, 0.02, 0.001);
  EXPECT_NEAR(both.band_high, 0.02, 0.001);
  // A decaying or fast-growing run needs no second start, nor does any without a high start.
  RunVerdict decaying = alone;
  decaying.kind = ResponseKind::decaying;
  EXPECT_FALSE(needs_high_start(decaying, o));
  RunVerdict fast = alone;
  fast.kind = ResponseKind::growing;
  fast.log_change = 2.0;
  EXPECT_FALSE(needs_high_start(fast, o));
  EXPECT_FALSE(needs_high_start(alone, BoundaryOptions{}));
}

TEST(BoundarySearch, AVerdictInOneLineSaysWhatTheRunDid) {
  RunVerdict cycle;
  cycle.kind = ResponseKind::limit_cycle;
  cycle.amplitude = 0.0104;
  cycle.growth = -0.00132;
  cycle.both_starts = "bistable";
  EXPECT_EQ(describe_verdict(cycle), "limit-cycle, amplitude 0.0104, growth -0.00132 /s; both starts: bistable");
  RunVerdict failed;
  failed.growth = NAN;
  failed.problem = "the run ended with exit code 1";
  EXPECT_EQ(describe_verdict(failed), "undetermined; the run ended with exit code 1");
}

TEST(BoundarySearch, ReportsWhenThereIsNoCrossing) {
  BoundaryOptions o;
  o.speed_low = 0.5;
  o.speed_high = 1.0;
  EXPECT_FALSE(search_boundaries([](double v) { return verdict(v, -1.0); }, o).found);
  const auto b = search_boundaries([](double v) { return verdict(v, 1.0); }, o);
  EXPECT_FALSE(b.found);
  EXPECT_NE(b.problem.find("lower end"), std::string::npos) << b.problem;
}

TEST(SweepRunner, ARebuiltExecutableIsStartedFromItsPath) {
  EXPECT_EQ(path_of_rebuilt("/opt/sw/bin/sloshwing (deleted)"), "/opt/sw/bin/sloshwing");
  EXPECT_EQ(path_of_rebuilt("/opt/sw/bin/sloshwing"), "/opt/sw/bin/sloshwing");
  EXPECT_EQ(path_of_rebuilt(" (deleted)"), " (deleted)");  // nothing before it: left alone
}

}  // namespace

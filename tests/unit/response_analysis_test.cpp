// Classification of a response (the rule in analysis/response_analysis.hpp) on constructed records
// whose kind is known by construction: decay, growth, a linear system at its boundary (neutral), a
// limit cycle grown from rest, a steady amplitude reached from above (quickly, or slowly enough that
// the window decays), exponential decay and slow growth that must not be taken for settling, growth
// that settles inside the window, early or late, a short record judged on its halves, a stopped
// run, a beating limit cycle (two close frequencies), an irregular one (amplitude scattered from
// cycle to cycle), a beating record too short to judge, and a history judged over its first periods
// alone (analyze --until).
#include "analysis/response_analysis.hpp"
#include "constructed_records.hpp"

#include <sloshwing/errors.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

namespace {

using namespace sloshwing::analysis;

QuantityResponse classify(const std::function<double(double)>& signal, double duration = 200, double dt = 0.02) {
  const auto r = sloshwing::test::sampled(signal, duration, dt);
  return analyze_series("x", r.t, r.y, ResponseOptions{});
}

TEST(ResponseAnalysis, DecayGrowthAndNeutral) {
  EXPECT_EQ(classify([](double t) { return std::exp(-0.02 * t) * std::sin(3 * t); }).kind, ResponseKind::decaying);
  EXPECT_EQ(classify([](double t) { return std::exp(0.02 * t) * std::sin(3 * t); }).kind, ResponseKind::growing);
  const auto neutral = classify([](double t) { return 0.01 * std::sin(3 * t); });
  EXPECT_EQ(neutral.kind, ResponseKind::neutral);
  EXPECT_EQ(neutral.shape, CycleShape::none);
}

TEST(ResponseAnalysis, LimitCycleGrownFromRest) {
  // Van der Pol-like: grows from 0.01 and saturates at amplitude 1 by t = 40.
  const auto lco = classify([](double t) { return std::sin(3 * t) / std::sqrt(1 + 1e4 * std::exp(-0.25 * t)); });
  EXPECT_EQ(lco.kind, ResponseKind::limit_cycle);
  EXPECT_EQ(lco.shape, CycleShape::steady);
  EXPECT_NEAR(lco.amplitude, 1.0, 0.01);
  // Grown from rest within the record's first fifth: the window sees a steady amplitude, and the
  // start it is compared with is the record's first period, not the window's.
  const auto quick = classify([](double t) { return 0.05 * (1 - std::exp(-t / 10)) * std::sin(3 * t); });
  EXPECT_EQ(quick.kind, ResponseKind::limit_cycle);
  EXPECT_NEAR(quick.amplitude, 0.05, 0.001);
}

TEST(ResponseAnalysis, SettlingFromAboveIsALimitCycle) {
  // A steady amplitude reached from a larger start within the transient: bounded over the window,
  // with an amplitude five times below the first period's.
  const auto r = classify([](double t) { return 0.2 * std::sin(3 * t) + 0.8 * std::exp(-t / 10) * std::sin(2 * t); });
  EXPECT_EQ(r.kind, ResponseKind::limit_cycle);
  EXPECT_EQ(r.approach, Approach::from_above);
  EXPECT_NEAR(r.amplitude, 0.2, 0.01);
}

TEST(ResponseAnalysis, SlowSettlingFromAboveIsALimitCycleNotADecay) {
  // From 0.04 onto a steady 0.02 with a time constant of 40 s: over the window (50-200 s) the
  // amplitude falls by a fifth, beyond the bounded threshold, but all of that in the first half.
  const auto r = classify([](double t) { return (0.02 + 0.02 * std::exp(-t / 40)) * std::sin(3 * t); });
  EXPECT_LT(r.log_change, -0.1);
  EXPECT_EQ(r.kind, ResponseKind::limit_cycle) << r.early_log_change << " " << r.late_log_change;
  EXPECT_EQ(r.approach, Approach::from_above);
  EXPECT_NEAR(r.amplitude, 0.02, 0.001);
}

TEST(ResponseAnalysis, DecayToZeroStaysADecay) {
  // Exponential decay, fast and slow: the second half decays as the first, so it has not settled.
  EXPECT_EQ(classify([](double t) { return std::exp(-0.05 * t) * std::sin(3 * t); }).kind, ResponseKind::decaying);
  const auto slow = classify([](double t) { return std::exp(-0.0012 * t) * std::sin(3 * t); });
  EXPECT_EQ(slow.kind, ResponseKind::decaying) << slow.log_change << " " << slow.late_log_change;
  EXPECT_EQ(slow.approach, Approach::none);
}

TEST(ResponseAnalysis, SlowGrowthStaysGrowth) {
  const auto r = classify([](double t) { return 0.01 * std::exp(0.004 * t) * std::sin(3 * t); });
  EXPECT_EQ(r.kind, ResponseKind::growing) << r.log_change << " " << r.late_log_change;
}

TEST(ResponseAnalysis, GrowthThatSettlesInTheWindowIsALimitCycleFromBelow) {
  // Grows through the first half of the window (saturating near t = 100 s) and holds in the second.
  const auto r = classify([](double t) { return std::sin(3 * t) / std::sqrt(1 + 1e4 * std::exp(-0.1 * t)); });
  EXPECT_GT(r.log_change, 0.1);
  EXPECT_EQ(r.kind, ResponseKind::limit_cycle) << r.early_log_change << " " << r.late_log_change;
  EXPECT_EQ(r.approach, Approach::from_below);
}

TEST(ResponseAnalysis, GrowthThatSettlesLateInTheWindowIsALimitCycleFromBelow) {
  // A plateau at 0.4 to t = 125 s, growth to 0.63 by t = 145 s, then 0.63 held for the last 55 s,
  // the last 37 % of the window (50-200 s): the second half (125-200 s) still holds the growth, so
  // the halves alone call it growing; the stretch that holds still is found at the window's end.
  const auto r = classify([](double t) {
    const double rise = 1 / (1 + std::exp(-(t - 135) / 3));
    return (0.4 + 0.23 * rise) * std::sin(3 * t);
  });
  EXPECT_GT(r.log_change, 0.1);
  EXPECT_EQ(r.kind, ResponseKind::limit_cycle) << r.early_log_change << " " << r.late_log_change;
  EXPECT_EQ(r.approach, Approach::from_below);
  EXPECT_NEAR(r.amplitude, 0.63, 0.01);
  EXPECT_GT(r.settled_from, 135);
  EXPECT_LT(r.settled_from, 155);
  // The same growth ending later, so that the part held still is a sixth of the window: too short
  // to tell from growth that goes on.
  const auto late = classify([](double t) {
    const double rise = 1 / (1 + std::exp(-(t - 162) / 3));
    return (0.4 + 0.23 * rise) * std::sin(3 * t);
  });
  EXPECT_EQ(late.kind, ResponseKind::growing) << late.early_log_change << " " << late.late_log_change;
  EXPECT_TRUE(std::isnan(late.settled_from));
}

TEST(ResponseAnalysis, AShortRecordIsJudgedOnItsHalvesAlone) {
  // Ten periods whose amplitude falls from 1 to 0.4 around 65 % of the record and then holds: the
  // last third of the window holds still but spans 2.5 periods, too few to tell holding from a
  // slowing decay, so the halves decide (the second half still holds the fall): decaying. Without
  // the periods' floor the short end would call it a limit cycle.
  const double period = 2 * std::numbers::pi / 3, duration = 10 * period;
  auto signal = [&](double t) {
    const double fall = 1 / (1 + std::exp(-(t - 0.65 * duration) / (0.03 * duration)));
    return (1 - 0.6 * fall) * std::sin(3 * t);
  };
  const auto r = sloshwing::test::sampled(signal, duration, 0.01);
  const auto judged = analyze_series("x", r.t, r.y, ResponseOptions{});
  EXPECT_EQ(judged.kind, ResponseKind::decaying) << judged.early_log_change << " " << judged.late_log_change;
  ResponseOptions no_floor;
  no_floor.min_settled_periods = 0;
  EXPECT_EQ(analyze_series("x", r.t, r.y, no_floor).kind, ResponseKind::limit_cycle);
}

TEST(ResponseAnalysis, AStoppedRunIsStoppedNotGrowing) {
  // Growth cut off at 120 s by a pitch limit: the record grows, the run is stopped, and what it
  // reached is the last period's excursion.
  const auto r = sloshwing::test::sampled([](double t) { return 0.001 * std::exp(0.03 * t) * std::sin(3 * t); }, 120);
  QuantityResponse q = analyze_series("structure/alpha", r.t, r.y, ResponseOptions{});
  ASSERT_EQ(q.kind, ResponseKind::growing);
  mark_stopped(q, r.t, r.y, 2 * M_PI / 3);
  EXPECT_EQ(q.kind, ResponseKind::stopped);
  EXPECT_EQ(q.before_stop, ResponseKind::growing);
  // Within the last period the envelope is at most 6 % below its value at the end.
  const double end_amplitude = 0.001 * std::exp(0.03 * 120);
  EXPECT_NEAR(q.last_amplitude, end_amplitude, 0.07 * end_amplitude);
  ResponseSummary s;
  s.t_end = r.t.back();
  s.reference_period = 2.0;
  s.stop = sloshwing::io::StopRecord{"structure", "the section left the range of the linear model", 120};
  // 0.0366 rad after 119.98 s of 2 s periods.
  const std::string line = describe_stop(q, s);
  EXPECT_EQ(line.rfind("stopped at 2.", 0), 0u) << line;
  EXPECT_NE(line.find(" deg after 60 periods"), std::string::npos) << line;
  EXPECT_NE(line.find("structure: the section left"), std::string::npos) << line;
}

TEST(ResponseAnalysis, AHistoryCutToItsFirstPeriodsIsJudgedAsIfTheRunHadEndedThere) {
  // Growth at 0.02 /s from rest that stops at 120 s and holds (95 periods of 2 pi / 3 s in all),
  // and the same record stopped by a pitch limit at its end. Whole, the first is a limit cycle
  // reached from below and the second stopped; over their first 50 periods (104.7 s), before the
  // growth stopped, both grow at the rate they were made with.
  const auto envelope = [](double t) { return 0.001 * std::exp(0.02 * std::min(t, 120.0)); };
  const auto held = sloshwing::test::history_of_pitch("held", envelope);
  const auto stopped = sloshwing::test::history_of_pitch(
      "stopped", envelope, 200, true, sloshwing::io::StopRecord{"structure", "the pitch limit", 200});
  ResponseOptions whole;
  whole.quantities = {"structure/alpha"};
  EXPECT_EQ(analyze_history(held, whole).quantities[0].kind, ResponseKind::limit_cycle);
  EXPECT_EQ(analyze_history(stopped, whole).quantities[0].kind, ResponseKind::stopped);
  ResponseOptions first = whole;
  first.until_periods = 50;
  for (const auto& file : {held, stopped}) {
    const ResponseSummary s = analyze_history(file, first);
    EXPECT_TRUE(s.cut);
    EXPECT_FALSE(s.stop.has_value()) << "the stop lies after the part judged";
    EXPECT_NEAR(s.t_end, 50 * 2 * std::numbers::pi / 3, 0.02);
    EXPECT_EQ(s.steps, long(std::floor(s.t_end / 0.02 + 0.5)));
    const QuantityResponse& q = s.quantities[0];
    EXPECT_EQ(q.kind, ResponseKind::growing) << file;
    // The rms over spans of whole periods follows the envelope's rate to within 2 %.
    EXPECT_NEAR(q.rms_growth, 0.02, 0.0004) << file;
  }
  // A cut longer than the record judges it whole.
  ResponseOptions longer = whole;
  longer.until_periods = 500;
  const ResponseSummary all = analyze_history(held, longer);
  EXPECT_FALSE(all.cut);
  EXPECT_EQ(all.quantities[0].kind, ResponseKind::limit_cycle);
}

TEST(ResponseAnalysis, ACutNeedsAReferencePeriodAndRowsToJudge) {
  const auto unperiodic = sloshwing::test::history_of_pitch(
      "no_period", [](double) { return 0.01; }, 20, false);
  ResponseOptions o;
  o.quantities = {"structure/alpha"};
  o.until_periods = 5;
  EXPECT_THROW(analyze_history(unperiodic, o), sloshwing::InputError);
  const auto periodic = sloshwing::test::history_of_pitch(
      "period", [](double) { return 0.01; }, 20);
  o.until_periods = 0.01;  // 0.021 s: two rows
  EXPECT_THROW(analyze_history(periodic, o), sloshwing::InputError);
  o.until_periods = 5;
  EXPECT_NO_THROW(analyze_history(periodic, o));
}

TEST(ResponseAnalysis, BeatingLimitCycle) {
  // Two close frequencies, 10 and 11 rad/s, of amplitudes 1 and 0.6, grown from rest: the envelope
  // swings between 0.4 and 1.6 with the period 2 pi / 1.
  const auto r =
      classify([](double t) { return (1 - std::exp(-t / 5)) * (std::sin(10 * t) + 0.6 * std::sin(11 * t + 0.3)); });
  ASSERT_TRUE(r.beating.beating);
  EXPECT_NEAR(r.beating.first.frequency, 10, 0.02);
  EXPECT_NEAR(r.beating.second.frequency, 11, 0.02);
  EXPECT_NEAR(r.beating.envelope_period, 2 * M_PI, 0.05);
  EXPECT_NEAR(r.beating.second.amplitude / r.beating.first.amplitude, 0.6, 0.02);
  EXPECT_EQ(r.kind, ResponseKind::limit_cycle) << r.log_change;
  EXPECT_EQ(r.shape, CycleShape::beating);
  EXPECT_NEAR(r.peak, 1.6, 0.02);
}

TEST(ResponseAnalysis, BeatingRecordTooShortToJudgeSaysSo) {
  // 12 s: the window (9 s) resolves 10 and 11.2 rad/s but holds fewer than three envelope
  // periods (2 pi / 1.2 = 5.2 s).
  const auto r = classify([](double t) { return std::sin(10 * t) + 0.6 * std::sin(11.2 * t); }, 12, 0.005);
  EXPECT_EQ(r.kind, ResponseKind::undetermined);
  EXPECT_NE(r.problem.find("envelope"), std::string::npos) << r.problem;
}

TEST(ResponseAnalysis, IrregularLimitCycle) {
  // A steady mean amplitude whose cycles scatter by +/-40 % at random (a slamming fuel's kicks).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> scatter(0.6, 1.4);
  std::vector<double> cycle_amplitude(400);
  for (auto& a : cycle_amplitude) a = scatter(random);
  const double period = 2 * M_PI / 3;
  const auto r = classify([&](double t) {
    const double grown = 1 - std::exp(-t / 10);
    return grown * cycle_amplitude[std::size_t(t / period)] * std::sin(3 * t);
  });
  EXPECT_EQ(r.kind, ResponseKind::limit_cycle) << r.log_change;
  EXPECT_EQ(r.shape, CycleShape::irregular) << r.amplitude_spread;
  EXPECT_GT(r.amplitude_spread, 0.15);
}

}  // namespace

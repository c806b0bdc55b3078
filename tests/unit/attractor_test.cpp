// The verdict of two starts together (analysis/attractor.hpp) on constructed records whose answer
// is known by construction: one limit cycle approached from below and from above, a decay to zero
// from both, growth from both, two starts still closing on one amplitude (not decided, with the
// periods that would decide it), two starts that hold apart, two attractors (a small start that
// decays below a limit cycle that holds; a limit cycle that holds the small start while the high
// start grows; two cycles, the high start's held until its run stopped), a small start that still
// decays at the high start's cycle (not decided), and a stopped small start.
#include "analysis/attractor.hpp"
#include "constructed_records.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using namespace sloshwing::analysis;
using sloshwing::test::sampled;

constexpr double period = 2 * M_PI / 3;  // of the constructed records' sin(3 t)

QuantityResponse record(const std::function<double(double)>& envelope, double duration = 200) {
  const auto r = sampled([&](double t) { return envelope(t) * std::sin(3 * t); }, duration);
  return analyze_series("structure/alpha", r.t, r.y, ResponseOptions{});
}

TEST(Attractor, OneBandFromBothSidesIsALimitCycle) {
  // From 0.005 and from 0.04 onto 0.02.
  const auto small = record([](double t) { return 0.02 - 0.015 * std::exp(-t / 20); });
  const auto high = record([](double t) { return 0.02 + 0.02 * std::exp(-t / 20); });
  const auto v = classify_attractor(small, high, period);
  EXPECT_EQ(v.kind, AttractorKind::limit_cycle) << v.evidence << " | " << v.to_decide;
  EXPECT_NEAR(v.band_low, 0.02, 0.001);
  EXPECT_NEAR(v.band_high, 0.02, 0.001);
  EXPECT_NE(v.evidence.find("from above"), std::string::npos) << v.evidence;
}

TEST(Attractor, DecayFromBothStartsIsADecayToZero) {
  const auto v = classify_attractor(record([](double t) { return 0.005 * std::exp(-0.02 * t); }),
                                    record([](double t) { return 0.04 * std::exp(-0.02 * t); }), period);
  EXPECT_EQ(v.kind, AttractorKind::decaying) << v.evidence;
}

TEST(Attractor, GrowthFromBothStartsIsGrowth) {
  const auto v = classify_attractor(record([](double t) { return 0.005 * std::exp(0.01 * t); }),
                                    record([](double t) { return 0.04 * std::exp(0.01 * t); }), period);
  EXPECT_EQ(v.kind, AttractorKind::growing) << v.evidence;
}

TEST(Attractor, StartsStillClosingAreNotDecidedAndSayHowLongToRun) {
  // The small start grows at 0.004 /s, the high one decays at 0.004 /s, still a factor 2.5 apart:
  // ln 2.5 + ln 0.8 = 0.693 closes at 0.008 /s in about 87 s, 41 periods of 2.09 s.
  const auto small = record([](double t) { return 0.01 * std::exp(0.004 * (t - 200)); });
  const auto high = record([](double t) { return 0.025 * std::exp(-0.004 * (t - 200)); });
  const auto v = classify_attractor(small, high, period);
  EXPECT_EQ(v.kind, AttractorKind::not_decided) << v.evidence;
  EXPECT_NEAR(v.periods_to_decide, std::log(2.5 * 0.8) / 0.008 / period, 10) << v.to_decide;
  EXPECT_NE(v.to_decide.find("closing"), std::string::npos) << v.to_decide;
}

TEST(Attractor, StartsThatHoldApartAreNotDecided) {
  const auto v = classify_attractor(record([](double t) { return 0.01 + 0.0 * t; }),
                                    record([](double t) { return 0.03 + 0.0 * t; }), period);
  EXPECT_EQ(v.kind, AttractorKind::not_decided) << v.evidence;
  EXPECT_NE(v.to_decide.find("without closing"), std::string::npos) << v.to_decide;
}

TEST(Attractor, ASmallStartThatDecaysBelowAHeldCycleIsBistable) {
  const auto v = classify_attractor(record([](double t) { return 0.005 * std::exp(-0.02 * t); }),
                                    record([](double t) { return 0.02 + 0.02 * std::exp(-t / 20); }), period);
  EXPECT_EQ(v.kind, AttractorKind::bistable) << v.evidence;
  EXPECT_NEAR(v.band_low, 0.02, 0.001);
  EXPECT_NE(v.note.find("decays to rest"), std::string::npos) << v.note;
}

TEST(Attractor, ASmallStartThatStillDecaysAtTheHighStartsCycleIsNotDecided) {
  // The 40 % tank at dx 4 cm, V_f 0.8 in miniature: the small start overshoots to 0.012 and still
  // decays (-0.0016 /s, 24 % over the window) to 0.009 at the end of its record, where the high
  // start, from 0.04, has settled onto 0.0091. Neither rest nor the cycle is shown for the small
  // start: it is not a small start "decaying to rest" below a held cycle.
  const auto small = record([](double t) { return t < 20 ? 0.012 * t / 20 : 0.012 * std::exp(-0.0016 * (t - 20)); });
  const auto high = record([](double t) { return 0.0091 + 0.03 * std::exp(-t / 20); });
  ASSERT_EQ(small.kind, ResponseKind::decaying);
  ASSERT_EQ(high.kind, ResponseKind::limit_cycle);
  const auto v = classify_attractor(small, high, period);
  EXPECT_EQ(v.kind, AttractorKind::not_decided) << v.evidence << " | " << v.note;
  EXPECT_NE(v.to_decide.find("still decays at the high start's cycle"), std::string::npos) << v.to_decide;
}

TEST(Attractor, ACycleThatHoldsTheSmallStartWhileTheHighStartGrowsIsBistable) {
  // The 40 % tank at dx 4 cm, V_f 0.95 in miniature: the small start settles at 0.015, the one
  // from 0.03 grows.
  const auto small = record([](double t) { return 0.015 - 0.01 * std::exp(-t / 15); });
  const auto high = record([](double t) { return 0.03 * std::exp(0.01 * t); });
  const auto v = classify_attractor(small, high, period);
  EXPECT_EQ(v.kind, AttractorKind::bistable) << v.evidence;
  EXPECT_NEAR(v.band_low, 0.015, 0.001);
  EXPECT_NE(v.note.find("unstable cycle"), std::string::npos) << v.note;
}

TEST(Attractor, TwoStartsThatSettleOntoCyclesOfTheirOwnAreBistable) {
  // From 0.005 onto 0.015 and from 0.1 onto 0.2: two limit cycles, each reached and held.
  const auto small = record([](double t) { return 0.015 - 0.01 * std::exp(-t / 15); });
  const auto high = record([](double t) { return 0.2 - 0.1 * std::exp(-t / 15); });
  const auto v = classify_attractor(small, high, period);
  EXPECT_EQ(v.kind, AttractorKind::bistable) << v.evidence;
  EXPECT_NEAR(v.band_low, 0.015, 0.001);
  EXPECT_NEAR(v.second_cycle, 0.2, 0.005);
  EXPECT_NE(v.note.find("two limit cycles"), std::string::npos) << v.note;
}

TEST(Attractor, AHighStartStoppedAfterItSettledStillShowsItsCycle) {
  // As above, but the high start's run is stopped at its end (the 40 % tank at dx 2.8 cm, V_f 0.95:
  // fuel driven through the lid in the 12 deg cycle's slams after 8 periods on it): still two
  // cycles. A high start stopped while it grew is not one (rule 5's first case, or rule 6).
  const auto small = record([](double t) { return 0.015 - 0.01 * std::exp(-t / 15); });
  auto held = record([](double t) { return 0.2 - 0.1 * std::exp(-t / 15); });
  const auto r = sampled([](double t) { return (0.2 - 0.1 * std::exp(-t / 15)) * std::sin(3 * t); }, 200);
  mark_stopped(held, r.t, r.y, period);
  ASSERT_EQ(held.before_stop, ResponseKind::limit_cycle);
  const auto v = classify_attractor(small, held, period);
  EXPECT_EQ(v.kind, AttractorKind::bistable) << v.evidence << " | " << v.to_decide;
  EXPECT_NEAR(v.second_cycle, 0.2, 0.005);
  EXPECT_NE(v.note.find("until the run stopped"), std::string::npos) << v.note;
}

TEST(Attractor, AStoppedSmallStartIsStopped) {
  const auto r = sampled([](double t) { return 0.001 * std::exp(0.03 * t) * std::sin(3 * t); }, 100);
  QuantityResponse small = analyze_series("structure/alpha", r.t, r.y, ResponseOptions{});
  mark_stopped(small, r.t, r.y, period);
  const auto v = classify_attractor(small, record([](double s) { return 0.04 * std::exp(0.01 * s); }), period);
  EXPECT_EQ(v.kind, AttractorKind::stopped) << v.evidence;
}

}  // namespace

// Relaxation and the convergence measure of the coupling iterations, on problems whose fixed point
// and contraction rate are known.
#include "coupling/convergence.hpp"
#include "coupling/relaxation.hpp"

#include <sloshwing/errors.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace {

using sloshwing::CouplingSettings;
using sloshwing::Motion;
using sloshwing::Relaxation;
using sloshwing::RelaxationKind;

// A linear fixed-point map y -> c + k (y - c) in every component: the fixed point is c and the
// plain iteration converges only for |k| < 1.
Motion linear_map(const Motion& y, double k) {
  auto a = y.as_array();
  for (int i = 0; i < Motion::size; ++i) a[i] = (i + 1.0) + k * (a[i] - (i + 1.0));
  return Motion::from_array(a);
}

double distance_to_fixed_point(const Motion& y) {
  double d = 0;
  const auto a = y.as_array();
  for (int i = 0; i < Motion::size; ++i) d = std::max(d, std::abs(a[i] - (i + 1.0)));
  return d;
}

int iterations_to_converge(RelaxationKind kind, double factor, double k) {
  CouplingSettings s;
  s.relaxation = kind;
  s.relaxation_factor = factor;
  Relaxation r(s);
  r.restart();
  Motion y;
  for (int it = 1; it <= 200; ++it) {
    y = r.next(y, linear_map(y, k));
    if (distance_to_fixed_point(y) < 1e-12) return it;
  }
  return 1000;
}

TEST(Relaxation, AitkenFindsTheFixedPointOfALinearMapAtOnce) {
  // For a scalar-like linear map Aitken's secant step is exact after two iterations, even where the
  // plain iteration diverges (k = -1.5).
  EXPECT_LE(iterations_to_converge(RelaxationKind::aitken, 0.5, -1.5), 3);
  EXPECT_LE(iterations_to_converge(RelaxationKind::aitken, 0.5, 0.9), 3);
}

TEST(Relaxation, AitkenStartsTheNextStepFromTheFactorItEndedWith) {
  // The map y -> c + k (y - c) with k = -0.6: the best factor is 1 / (1 - k) = 0.625. A step run
  // to convergence leaves that factor, and the next step's first relaxed guess, from it, lands on
  // the fixed point at once; with aitken_start = "factor" it starts again from 0.5. A factor above
  // 1 (k = 0.5: 2) is carried limited to 1, and restart files restore it through set_carried().
  CouplingSettings s;
  s.relaxation = RelaxationKind::aitken;
  s.relaxation_factor = 0.5;
  auto run_step = [](Relaxation& r, double k) {
    r.restart();
    Motion y;
    const double first = r.omega();
    for (int it = 0; it < 5; ++it) y = r.next(y, linear_map(y, k));
    r.end_step();
    return first;
  };
  Relaxation carried(s);
  EXPECT_DOUBLE_EQ(run_step(carried, -0.6), 0.5);
  EXPECT_NEAR(carried.carried(), 0.625, 1e-9);
  carried.restart();
  EXPECT_NEAR(distance_to_fixed_point(carried.next(Motion{}, linear_map(Motion{}, -0.6))), 0.0, 1e-9);

  s.aitken_carry_over = false;
  Relaxation fresh(s);
  run_step(fresh, -0.6);
  EXPECT_EQ(fresh.carried(), 0.0);
  fresh.restart();
  EXPECT_DOUBLE_EQ(fresh.omega(), 0.5);

  s.aitken_carry_over = true;
  Relaxation limited(s);
  run_step(limited, 0.5);
  EXPECT_DOUBLE_EQ(limited.carried(), 1.0);
  Relaxation restored(s);
  restored.set_carried(0.625);
  restored.restart();
  EXPECT_DOUBLE_EQ(restored.omega(), 0.625);
}

// A map whose groups contract at different rates and live on different scales, as the motion's do:
// the displacement (x, y; errors of 1e-3 m) flips sign and shrinks by 0.8 per iteration, the
// accelerations (ax, ay, alpha; errors of 1e3) shrink by 0.5, the rest by 0.2. Iterations until
// every group has fallen 1e-6 below its first error, as the convergence measure asks.
int grouped_iterations(RelaxationKind kind, bool scaled) {
  const std::array<double, Motion::size> rate{-0.8, -0.8, 0.2, 0.2, 0.2, 0.2, 0.5, 0.5, 0.5};
  const std::array<double, Motion::size> size{1e-3, 1e-3, 1e-2, 1e-1, 1e-1, 1e-1, 1e3, 1e3, 1e3};
  auto map = [&](const Motion& y) {
    auto a = y.as_array();
    for (int i = 0; i < Motion::size; ++i) a[i] = rate[i] * a[i];  // the fixed point is 0
    return Motion::from_array(a);
  };
  CouplingSettings s;
  s.relaxation = kind;
  s.relaxation_factor = 0.5;
  s.group_scaling = scaled;
  Relaxation r(s);
  r.restart();
  Motion y = Motion::from_array(size);
  for (int it = 1; it <= 200; ++it) {
    y = r.next(y, map(y));
    const auto a = y.as_array();
    bool done = true;
    for (int i = 0; i < Motion::size; ++i) done = done && std::abs(a[i]) < 1e-6 * size[i];
    if (done) return it;
  }
  return 1000;
}

TEST(Relaxation, GroupsThatContractAtDifferentRates) {
  // One factor cannot suit three rates, so Aitken takes several iterations either way. Unscaled,
  // the accelerations' thousands decide its factor first; once they have converged the next
  // largest group does, and so on: a secant step per group in turn, 7 iterations here. Scaled by
  // each group's first residual, every group weighs alike and the factor is a compromise between
  // them: 13 iterations. (Which is better on the coupled problems is measured, not assumed: see
  // the coupling table of docs/fuelled-scenes.md.)
  const int unscaled = grouped_iterations(RelaxationKind::aitken, false);
  const int scaled = grouped_iterations(RelaxationKind::aitken, true);
  EXPECT_GE(unscaled, 4);
  EXPECT_LE(unscaled, 10);
  EXPECT_GE(scaled, 8);
  EXPECT_LE(scaled, 20);
  // IQN-ILS learns the three rates from its residual differences: a linear map with three distinct
  // rates is solved once three columns are in, whatever the scaling.
  EXPECT_LE(grouped_iterations(RelaxationKind::iqn_ils, true), 5);
  EXPECT_LE(grouped_iterations(RelaxationKind::iqn_ils, false), 5);
}

// IQN-ILS after one step of four iterations on the map of rate -1.5, ready for the next step.
Relaxation quasi_newton_after_one_step(int reuse_steps) {
  CouplingSettings s;
  s.relaxation = RelaxationKind::iqn_ils;
  s.iqn_reuse_steps = reuse_steps;
  Relaxation r(s);
  r.restart();
  Motion y;
  for (int it = 0; it < 4; ++it) y = r.next(y, linear_map(y, -1.5));
  r.end_step();
  r.restart();
  return r;
}

TEST(Relaxation, QuasiNewtonSolvesALinearMapAndReusesItsColumns) {
  // y -> c + k (y - c) in every component: one column is the whole inverse Jacobian.
  EXPECT_LE(iterations_to_converge(RelaxationKind::iqn_ils, 0.5, 0.9), 3);
  EXPECT_LE(iterations_to_converge(RelaxationKind::iqn_ils, 0.5, -1.5), 3);  // diverges unrelaxed
  // Columns kept from the step before make the next step's first guess exact.
  Relaxation r = quasi_newton_after_one_step(1);
  EXPECT_NEAR(distance_to_fixed_point(r.next(Motion{}, linear_map(Motion{}, -1.5))), 0.0, 1e-9);
  // Without reuse the next step starts with a constant relaxation step.
  Relaxation fresh = quasi_newton_after_one_step(0);
  EXPECT_GT(distance_to_fixed_point(fresh.next(Motion{}, linear_map(Motion{}, -1.5))), 0.1);
}

TEST(Relaxation, AStepTakenAgainAfterARefusalForgetsTheEarlierStepsColumns) {
  // Discarding only the step keeps the earlier step's column (the next guess is still exact);
  // discarding the earlier steps too leaves a constant relaxation step, as without reuse.
  Relaxation kept = quasi_newton_after_one_step(1);
  kept.discard_step();
  EXPECT_NEAR(distance_to_fixed_point(kept.next(Motion{}, linear_map(Motion{}, -1.5))), 0.0, 1e-9);
  Relaxation forgot = quasi_newton_after_one_step(1);
  forgot.discard_earlier_steps();
  EXPECT_GT(distance_to_fixed_point(forgot.next(Motion{}, linear_map(Motion{}, -1.5))), 0.1);
  EXPECT_TRUE(forgot.saved_columns().empty());
  // Aitken's factor carried from the step before goes back to the case's.
  CouplingSettings s;
  s.relaxation = RelaxationKind::aitken;
  Relaxation aitken(s);
  aitken.restart();
  Motion y;
  for (int it = 0; it < 4; ++it) y = aitken.next(y, linear_map(y, 0.9));
  aitken.end_step();
  ASSERT_GT(aitken.carried(), 0.0);
  aitken.discard_earlier_steps();
  EXPECT_EQ(aitken.carried(), 0.0);
}

TEST(Relaxation, SavedColumnsCarryTheReuseIntoAFreshCoupling) {
  // What a restart file keeps: a fresh coupling that loads the saved columns makes the same next
  // guess as the one that learnt them; a malformed vector is refused.
  Relaxation learnt = quasi_newton_after_one_step(1);
  const std::vector<double> saved = learnt.saved_columns();
  ASSERT_FALSE(saved.empty());
  CouplingSettings s;
  s.relaxation = RelaxationKind::iqn_ils;
  s.iqn_reuse_steps = 1;
  Relaxation restarted(s);
  restarted.load_columns(saved);
  EXPECT_EQ(restarted.saved_columns(), saved);
  restarted.restart();
  EXPECT_EQ(learnt.next(Motion{}, linear_map(Motion{}, -1.5)).as_array(),
            restarted.next(Motion{}, linear_map(Motion{}, -1.5)).as_array());
  std::vector<double> cut = saved;
  cut.pop_back();
  EXPECT_THROW(restarted.load_columns(cut), sloshwing::InputError);
  for (double bad_count : {std::nan(""), -3.0, 1.5, 1e300}) {
    std::vector<double> counted = saved;
    counted[0] = bad_count;
    EXPECT_THROW(restarted.load_columns(counted), sloshwing::InputError) << bad_count;
  }
}

TEST(Relaxation, ConstantRelaxationConvergesAtItsContractionRate) {
  // omega = 0.5 on k = 0.9 contracts by |1 - omega (1 - k)| = 0.95 per iteration: ~540 iterations
  // for 1e-12, so not within 200; omega = 0.5 on k = -1 contracts by 0 (one step).
  EXPECT_EQ(iterations_to_converge(RelaxationKind::constant, 0.5, 0.9), 1000);
  EXPECT_EQ(iterations_to_converge(RelaxationKind::constant, 0.5, -1.0), 1);
  EXPECT_EQ(iterations_to_converge(RelaxationKind::none, 0.5, 0.0), 1);
  EXPECT_EQ(iterations_to_converge(RelaxationKind::none, 0.5, -1.5), 1000);  // diverges unrelaxed
}

TEST(Convergence, ResidualRelativeToFirstChange) {
  // From a first guess at the committed motion (the paper's start), the scale is the first change.
  for (const auto scale : {sloshwing::ToleranceScale::step, sloshwing::ToleranceScale::first_iteration}) {
    sloshwing::ConvergenceMeasure c(1e-3, 1e-12, scale);
    Motion a, b;
    c.restart(a);
    b.y = 1.0;
    c.record(a, b, {});
    EXPECT_FALSE(c.converged());
    EXPECT_NEAR(c.residual(), 1.0, 1e-15);
    Motion d = b;
    d.y += 1e-4;  // a change 1e-4 of the first
    c.record(b, d, {});
    EXPECT_NEAR(c.residual(), 1e-4, 1e-12);
    EXPECT_TRUE(c.converged());
  }
}

TEST(Convergence, APredictorDoesNotTightenTheStepScale) {
  // The step moves y by 1; the predictor guesses 0.99, so the first iteration changes y by 0.01.
  // A later change of 5e-5 is 5e-5 of the step's change (converged at 1e-3) but 5e-3 of the first
  // iteration's change (not converged by that scale).
  Motion committed, guess, first, second;
  guess.y = 0.99;
  first.y = 1.0;
  second.y = 1.0 + 5e-5;
  sloshwing::ConvergenceMeasure by_step(1e-3, 1e-12, sloshwing::ToleranceScale::step);
  sloshwing::ConvergenceMeasure by_first(1e-3, 1e-12, sloshwing::ToleranceScale::first_iteration);
  for (auto* c : {&by_step, &by_first}) {
    c->restart(committed);
    c->record(guess, first, {});
    c->record(first, second, {});
  }
  EXPECT_NEAR(by_step.residual(), 5e-5, 1e-9);
  EXPECT_TRUE(by_step.converged());
  EXPECT_NEAR(by_first.residual(), 5e-3, 1e-7);
  EXPECT_FALSE(by_first.converged());
}

TEST(Convergence, AnEstimatedModelIsScaledByItsFirstOwnAnswer) {
  // A load model estimated in the first iteration (its estimate moved 0.001 from the committed
  // value) and answering itself in the second (0.1 from it): the estimate's change stands in for
  // the scale until the model's own answer sets it, and a third iteration's change of 5e-5 is
  // then 5e-4 of the scale.
  sloshwing::ConvergenceMeasure c(1e-3, 1e-12);
  Motion m;
  c.restart(m);
  c.record(m, m, {{{0.001}, {0.001}, false}});
  c.record(m, m, {{{0.099}, {0.1}, true}});
  EXPECT_NEAR(c.residual(), 0.99, 1e-12);
  c.record(m, m, {{{5e-5}, {0.10005}, true}});
  EXPECT_NEAR(c.residual(), 5e-4, 1e-9);
  EXPECT_TRUE(c.converged());
  // By the first iteration's change the same record is 0.05 of its scale.
  sloshwing::ConvergenceMeasure f(1e-3, 1e-12, sloshwing::ToleranceScale::first_iteration);
  f.restart(m);
  f.record(m, m, {{{0.001}, {0.001}, false}});
  f.record(m, m, {{{0.099}, {0.1}, true}});
  f.record(m, m, {{{5e-5}, {0.10005}, true}});
  EXPECT_NEAR(f.residual(), 0.05, 1e-9);
  EXPECT_FALSE(f.converged());
}

TEST(Convergence, AbsoluteFloorForQuantitiesThatDoNotMove) {
  // A step in which nothing moves converges at once instead of dividing 0 by 0.
  sloshwing::ConvergenceMeasure c(1e-3, 1e-12);
  Motion a;
  c.restart(a);
  c.record(a, a, {{{0.0}, {0.0}, true}});
  EXPECT_TRUE(c.converged());
  EXPECT_TRUE(std::isfinite(c.residual()));
}

TEST(Convergence, ModelQuantitiesCount) {
  sloshwing::ConvergenceMeasure c(1e-3, 1e-12);
  Motion a;
  c.restart(a);
  c.record(a, a, {{{1.0}, {1.0}, true}});
  c.record(a, a, {{{0.5}, {1.5}, true}});
  EXPECT_FALSE(c.converged());
  EXPECT_FALSE(c.worst_group().empty());
  // A step's iterations measure the same groups throughout.
  EXPECT_THROW(c.record(a, a, {{{0.5}, {1.5}, true}, {{0.1}, {0.1}, true}}), std::logic_error);
}

}  // namespace

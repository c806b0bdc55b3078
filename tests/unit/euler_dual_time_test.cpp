// Real-time integration of aero_euler: the BDF coefficients, the point-implicit real-time term of
// the pseudo-time steps, trial steps that repeat exactly from
// the committed state, restarts that reproduce a run bit for bit, results that do not depend on the
// number of threads, and divergence reported as sloshwing::Unstable.
#include "aero_euler/dual_time.hpp"
#include "aero_euler/grid_metrics.hpp"
#include "aero_euler/jst_scheme.hpp"
#include "aero_euler/o_grid.hpp"
#include "aero_euler/pseudo_time_solver.hpp"
#include "aero_euler/section_flow.hpp"

#include "euler_test_grid.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using namespace sloshwing::aero_euler;

TEST(EulerBdf, CoefficientsAreConsistentAndSecondOrderForUnequalSteps) {
  const BdfCoefficients first = bdf_coefficients(0.1, 0.0, false);
  EXPECT_EQ(first.a0, 1);
  EXPECT_EQ(first.a1, -1);
  EXPECT_EQ(first.a2, 0);
  const BdfCoefficients equal = bdf_coefficients(0.1, 0.1, true);
  EXPECT_DOUBLE_EQ(equal.a0, 1.5);
  EXPECT_DOUBLE_EQ(equal.a1, -2.0);
  EXPECT_DOUBLE_EQ(equal.a2, 0.5);
  // Exact for quadratics: d/dt t^2 = 2 t at t_{n+1}, steps 0.3 then 0.2.
  const double h1 = 0.3, h2 = 0.2, t0 = 1.0, t1 = t0 + h1, t2 = t1 + h2;
  const BdfCoefficients b = bdf_coefficients(h2, h1, true);
  EXPECT_NEAR((b.a0 * t2 * t2 + b.a1 * t1 * t1 + b.a2 * t0 * t0) / h2, 2 * t2, 1e-12);
  EXPECT_NEAR(b.a0 + b.a1 + b.a2, 0.0, 1e-15);
}

using test::small_grid;

ReferenceFlow reference() {
  ReferenceFlow f;
  f.mach = 0.7;
  f.semichord = 0.5;
  f.sound_speed = 340;
  f.elastic_axis = -0.5;
  return f;
}

FlowSettings settings() {
  FlowSettings s;
  s.inner.max_iterations = 25;
  s.inner.drop_orders = 2;
  return s;
}

sloshwing::Motion pitch(double t) {
  const double w = 400, a = 0.02;  // a fast pitch, so that a few steps move the flow
  sloshwing::Motion m;
  m.theta = a * std::sin(w * t);
  m.omega = a * w * std::cos(w * t);
  m.alpha = -a * w * w * std::sin(w * t);
  return m;
}

constexpr double dt = 0.0005;

sloshwing::Step step(int n) { return {n * dt, dt, pitch(n * dt), pitch((n + 1) * dt), 1}; }

std::vector<double> saved(const SectionFlow& flow) {
  sloshwing::StateStore s;
  flow.save(s);
  std::vector<double> all;
  for (const auto& [name, values] : s.reals()) all.insert(all.end(), values.begin(), values.end());
  return all;
}

// With retrial_start = "committed" every trial of a step starts from the committed flow, so a trial
// does not depend on the ones before it, to the last bit. (The default starts a retrial where the
// last trial ended: tests/unit/euler_multigrid_test.cpp, WarmRetrial.)
// Largest |U - V| over every cell and component.
double largest_difference(const std::vector<Conserved>& U, const Conserved& v) {
  double worst = 0;
  for (const Conserved& u : U)
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(u[k] - v[k]));
  return worst;
}

// The largest error |U - U*| after each of three pseudo-steps towards U* = the free stream (zero
// spatial residual on a grid without a body), from a start 1 % off it, with a real time step so
// short that a0 dtau is over a thousand in every cell. The first entry is the start's error.
std::vector<double> errors_of_a_stiff_real_time_term(const PseudoTimeSettings& settings) {
  const BodyMetrics m = body_metrics(test::small_grid(), 0.25);
  const double mach = 0.5;
  JstScheme scheme(m, DissipationSettings{}, mach, InnerBoundary::far_field);
  MovingGeometry placed;
  place_grid(m, SectionPose{}, placed);
  scheme.set_geometry(placed);
  PseudoTimeSolver solver(scheme, settings);
  const Conserved target = conserved(free_stream(mach));
  const double real_dt = 1e-7;  // solver time units (chord / sound speed)
  const double a0 = 1.5 / real_dt;
  std::vector<Conserved> history(m.cell_count()), U(m.cell_count());
  for (std::size_t c = 0; c < U.size(); ++c)
    for (int k = 0; k < 4; ++k) {
      history[c][k] = -a0 * target[k];
      U[c][k] = 1.01 * target[k];
    }
  const UnsteadyTerm term{a0, &history};
  ConvergenceControl control;
  control.max_iterations = 1;
  control.drop_orders = 14;
  control.floor = 0;
  std::vector<double> errors{largest_difference(U, target)};
  for (int step = 1; step <= 3; ++step) {
    solver.solve(U, term, control);
    errors.push_back(largest_difference(U, target));
  }
  return errors;
}

TEST(EulerDualTime, PointImplicitRealTimeTermConvergesFarBeyondTheExplicitLimit) {
  // Treated explicitly, the BDF2 term a0 (U - U*) would multiply the error by about a0 dtau > 1000
  // at each stage (the five-stage scheme takes a0 dtau up to about 3 on the real axis). Treated
  // point-implicitly, each stage divides it by 1 + alpha a0 dtau: without residual smoothing a
  // pseudo-step leaves under 8 / (a0 dtau) of it (the five stages worked through for a pure source
  // term), so under 1 % here.
  PseudoTimeSettings unsmoothed;
  unsmoothed.cfl = 2.5;
  unsmoothed.smoothing.cfl_ratio = 1;  // off
  const std::vector<double> plain = errors_of_a_stiff_real_time_term(unsmoothed);
  for (int step = 1; step <= 3; ++step) EXPECT_LT(plain[step], 1e-2 * plain[step - 1]) << "pseudo-step " << step;
  // With the residual smoothing of the default settings the smoothed increment mixes cells of
  // different dtau, so the damping per step is weaker (measured: 2 to 3 times per step), but the
  // error still falls at every step.
  const std::vector<double> smoothed = errors_of_a_stiff_real_time_term(PseudoTimeSettings{});
  for (int step = 1; step <= 3; ++step) EXPECT_LT(smoothed[step], 0.7 * smoothed[step - 1]) << "pseudo-step " << step;
  EXPECT_LT(smoothed[3], 0.15 * smoothed[0]);
}

TEST(EulerDualTime, TrialsRepeatFromTheCommittedStateAndCommitShiftsTheLevels) {
  FlowSettings s = settings();
  s.warm_retrials = false;
  SectionFlow flow(small_grid(), reference(), s);
  flow.initialize(pitch(0));
  flow.trial(step(0));
  flow.commit();
  const std::vector<double> before = saved(flow);
  // A first guess far from the final motion, then the final one: the second trial must not see the
  // first.
  sloshwing::Step wrong = step(1);
  wrong.end.theta += 0.05;
  flow.trial(wrong);
  const ForceCoefficients a = flow.trial(step(1));
  EXPECT_EQ(saved(flow), before);  // trials leave the committed state alone
  SectionFlow fresh(small_grid(), reference(), s);
  fresh.initialize(pitch(0));
  fresh.trial(step(0));
  fresh.commit();
  const ForceCoefficients b = fresh.trial(step(1));
  EXPECT_EQ(a.cl, b.cl);
  EXPECT_EQ(a.cm, b.cm);
  flow.commit();
  EXPECT_NE(saved(flow), before);
  EXPECT_GT(std::abs(flow.coefficients().cl), 1e-4);  // the pitching section lifts
}

TEST(EulerDualTime, RestartReproducesTheRunBitForBit) {
  SectionFlow a(small_grid(), reference(), settings());
  a.initialize(pitch(0));
  sloshwing::StateStore half;
  for (int n = 0; n < 4; ++n) {
    a.trial(step(n));
    a.commit();
    if (n == 1) a.save(half);
  }
  SectionFlow b(small_grid(), reference(), settings());  // no initialize: a restart does not call it
  b.load(half);
  for (int n = 2; n < 4; ++n) {
    b.trial(step(n));
    b.commit();
  }
  EXPECT_EQ(saved(a), saved(b));
}

TEST(EulerDualTime, ResultsDoNotDependOnTheNumberOfThreads) {
  std::vector<double> results[2];
  const int threads[2] = {1, 2};
  const int previous = omp_get_max_threads();
  for (int k = 0; k < 2; ++k) {
    omp_set_num_threads(threads[k]);
    SectionFlow flow(small_grid(), reference(), settings());
    flow.initialize(pitch(0));
    for (int n = 0; n < 3; ++n) {
      flow.trial(step(n));
      flow.commit();
    }
    results[k] = saved(flow);
  }
  omp_set_num_threads(previous);
  EXPECT_EQ(results[0], results[1]);
}

TEST(EulerDualTime, DivergenceIsReportedAsUnstableWithTheCellAndTime) {
  FlowSettings s = settings();
  s.pseudo_time.cfl = 40;                   // far beyond the scheme's stability limit, even at the
                                            // retries' quarter of it
  s.pseudo_time.smoothing.cfl_ratio = 0.0;  // and no smoothing to rescue it
  s.inner.max_iterations = 200;
  s.inner.drop_orders = 12;
  SectionFlow flow(small_grid(), reference(), s);
  flow.initialize(pitch(0));
  try {
    flow.trial(step(0));
    FAIL() << "the flow did not diverge";
  } catch (const sloshwing::Unstable& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t = 0.0005 s"), std::string::npos) << m;
    EXPECT_NE(m.find("cell"), std::string::npos) << m;
    EXPECT_NE(m.find("density"), std::string::npos) << m;
  }
}

}  // namespace

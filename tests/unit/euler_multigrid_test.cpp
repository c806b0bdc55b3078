// The multigrid of aero_euler: the grid transfers (coarsening, restriction, prolongation) and the
// FAS cycles, which must reach the single grid's solution (the coarse grids only correct the path
// there) in fewer cycles, keep the free stream on a moving grid, and carry the dual-time term.
// Also the warm start of repeated coupling trials of one step.
#include "aero_euler/grid_metrics.hpp"
#include "aero_euler/grid_transfer.hpp"
#include "aero_euler/o_grid.hpp"
#include "aero_euler/section_flow.hpp"

#include "euler_test_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace sloshwing::aero_euler;

using test::small_grid;

ReferenceFlow reference(double mach) {
  ReferenceFlow f;
  f.density = 1.2;
  f.sound_speed = 330;
  f.semichord = 0.5;
  f.mach = mach;
  f.elastic_axis = -0.5;
  return f;
}

TEST(GridTransfer, CoarseFacesAreTheUnionsOfTheFineFaces) {
  const StructuredGrid fine = small_grid();
  const BodyMetrics f = body_metrics(fine, 0.25), c = body_metrics(coarsen(fine), 0.25);
  ASSERT_EQ(c.ni, f.ni / 2);
  ASSERT_EQ(c.nj, f.nj / 2);
  double worst = 0;
  for (int J = 0; J < c.nj; ++J)
    for (int I = 0; I < c.ni; ++I) {
      // i-face (I, J) spans fine i-faces (2I, 2J) and (2I, 2J + 1); j-face (I, J) fine (2I, 2J), (2I + 1, 2J).
      const FaceGeometry& ci = c.i_faces[I + c.ni * J];
      const FaceGeometry& a = f.i_faces[2 * I + f.ni * 2 * J];
      const FaceGeometry& b = f.i_faces[2 * I + f.ni * (2 * J + 1)];
      worst = std::max({worst, std::abs(ci.sx - a.sx - b.sx), std::abs(ci.sy - a.sy - b.sy)});
      const FaceGeometry& cj = c.j_faces[I + c.ni * J];
      const FaceGeometry& d = f.j_faces[2 * I + f.ni * 2 * J];
      const FaceGeometry& e = f.j_faces[2 * I + 1 + f.ni * 2 * J];
      worst = std::max({worst, std::abs(cj.sx - d.sx - e.sx), std::abs(cj.sy - d.sy - e.sy)});
    }
  EXPECT_LT(worst, 1e-13);  // straight faces: the fine vectors telescope to the coarse one
}

TEST(GridTransfer, RestrictionKeepsConstantsAndTotals) {
  const BodyMetrics f = body_metrics(small_grid(), 0.25);
  std::vector<Conserved> U(f.cell_count());
  for (std::size_t c = 0; c < U.size(); ++c) U[c] = {1.5, -0.25, 0.75, 2.0};
  std::vector<Conserved> coarse;
  restrict_average(f, U, coarse);
  ASSERT_EQ(coarse.size(), f.cell_count() / 4);
  for (const Conserved& u : coarse) {
    EXPECT_NEAR(u[0], 1.5, 1e-14);
    EXPECT_NEAR(u[3], 2.0, 1e-14);
  }
  // A varying extensive field: the sums keep the total.
  double total = 0, coarse_total = 0;
  for (std::size_t c = 0; c < U.size(); ++c) {
    U[c][2] = std::sin(0.37 * double(c));
    total += U[c][2];
  }
  restrict_sum(f, U, coarse);
  for (const Conserved& u : coarse) coarse_total += u[2];
  EXPECT_NEAR(coarse_total, total, 1e-12);
}

TEST(GridTransfer, ProlongationIsExactForFieldsLinearInTheCellIndex) {
  const StructuredGrid fine = small_grid();
  const BodyMetrics f = body_metrics(fine, 0.25), c = body_metrics(coarsen(fine), 0.25);
  // Cell centres in fine index units: fine (i, j) at (i, j), coarse (I, J) at (2I + 1/2, 2J + 1/2).
  auto field = [](double i, double j) { return 0.3 * i - 0.7 * j + 2; };
  std::vector<Conserved> correction(c.cell_count());
  for (int J = 0; J < c.nj; ++J)
    for (int I = 0; I < c.ni; ++I) correction[c.cell(I, J)] = {field(2 * I + 0.5, 2 * J + 0.5), 1, 0, 0};
  std::vector<Conserved> U(f.cell_count(), Conserved{0, 0, 0, 0});
  add_prolonged(c, correction, f, U);
  // Away from the wrap of the ring and from the first and last rows (where the interpolation takes
  // the nearest coarse row only), bilinear interpolation reproduces a linear field.
  for (int j = 1; j < f.nj - 1; ++j)
    for (int i = 1; i < f.ni - 1; ++i) {
      EXPECT_NEAR(U[f.cell(i, j)][0], field(i, j), 1e-12) << i << ", " << j;
      EXPECT_NEAR(U[f.cell(i, j)][1], 1, 1e-14);
    }
}

FlowSettings steady_settings(int grids) {
  FlowSettings s;
  s.steady_mode = true;
  s.steady.max_iterations = 5000;
  s.steady.drop_orders = 8;
  s.multigrid.levels = grids;
  return s;
}

// Steady flow on the small grid, converged eight orders on one grid and with three: the same flow
// (the difference is what eight orders leave, far below 1e-6 in the coefficients). At M = 0.5 the
// multigrid needs far fewer cycles than the single grid needs steps; at M = 0.8 on this coarse
// grid the shock sets the pace and it does not (1276 cycles against 986 steps when written).
class MultigridSteady : public ::testing::TestWithParam<double> {};

TEST_P(MultigridSteady, SameFlowAsTheSingleGrid) {
  const double mach = GetParam();
  const StructuredGrid g = small_grid();
  SectionFlow single(g, reference(mach), steady_settings(1)), multi(g, reference(mach), steady_settings(3));
  const ForceCoefficients a = single.initialize(sloshwing::Motion{}), b = multi.initialize(sloshwing::Motion{});
  ASSERT_TRUE(single.report().converged);
  ASSERT_TRUE(multi.report().converged);
  EXPECT_NEAR(b.cd, a.cd, 1e-6);
  EXPECT_NEAR(b.cm, a.cm, 1e-6);
  double worst = 0;
  for (std::size_t c = 0; c < single.state().size(); ++c)
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(single.state()[c][k] - multi.state()[c][k]));
  EXPECT_LT(worst, 1e-5);
  if (mach < 0.7) {
    EXPECT_LT(multi.report().iterations, single.report().iterations / 2)
        << multi.report().iterations << " cycles against " << single.report().iterations << " steps";
  }
}

INSTANTIATE_TEST_SUITE_P(Mach, MultigridSteady, ::testing::Values(0.5, 0.8),
                         [](const auto& test) { return test.param < 0.7 ? "Subsonic" : "Transonic"; });

TEST(Multigrid, GridCountsThatDoNotHalveAreRefused) {
  FlowSettings s = steady_settings(4);  // 64 x 24 halves to 32 x 12, 16 x 6, 8 x 3: fine
  EXPECT_NO_THROW(SectionFlow(small_grid(), reference(0.5), s));
  s.multigrid.levels = 5;  // 4 x 1.5: no
  EXPECT_THROW(SectionFlow(small_grid(), reference(0.5), s), std::invalid_argument);
}

// Pitch and plunge, as in the free-stream test of the single grid.
sloshwing::Motion motion_at(double t) {
  const double w = 60;
  sloshwing::Motion m;
  m.theta = 0.2 * std::sin(w * t);
  m.omega = 0.2 * w * std::cos(w * t);
  m.y = 0.1 * std::sin(w * t + 1);
  m.vy = 0.1 * w * std::cos(w * t + 1);
  return m;
}

TEST(Multigrid, UniformFlowStaysUniformOnAMovingGrid) {
  FlowSettings s;
  s.inner_boundary = InnerBoundary::far_field;
  s.inner.max_iterations = 5;
  s.inner.floor = 0;
  s.inner.drop_orders = 14;
  s.multigrid.levels = 3;
  s.inner_grids = 3;
  SectionFlow flow(small_grid(), reference(0.75), s);
  flow.initialize(motion_at(0));
  const Conserved inf = conserved(free_stream(0.75));
  const double dt = 0.003;
  for (int n = 0; n < 4; ++n) {
    flow.trial({n * dt, dt, motion_at(n * dt), motion_at((n + 1) * dt), 1});
    flow.commit();
    double deviation = 0;
    for (const Conserved& u : flow.state())
      for (int q = 0; q < 4; ++q) deviation = std::max(deviation, std::abs(u[q] - inf[q]));
    EXPECT_LT(deviation, 1e-12) << "step " << n;
  }
}

FlowSettings unsteady_settings(int inner_grids, bool warm) {
  FlowSettings s;
  s.steady_start = true;
  s.steady.drop_orders = 8;
  s.steady.max_iterations = 5000;
  s.multigrid.levels = 3;
  s.inner_grids = inner_grids;
  s.inner.drop_orders = 6;
  s.inner.max_iterations = 2000;
  s.warm_retrials = warm;
  return s;
}

// The cases' inner convergence: three orders per step.
FlowSettings coupled_settings(bool warm) {
  FlowSettings s = unsteady_settings(1, warm);
  s.inner.drop_orders = 3;
  return s;
}

// Pitching at M = 0.6 around the steady flow at 1 degree: a dual-time step with the inner
// iterations on three grids gives the single grid's loads to the inner tolerance (6 orders).
TEST(Multigrid, DualTimeStepGivesTheSingleGridsLoads) {
  const StructuredGrid g = small_grid();
  SectionFlow single(g, reference(0.6), unsteady_settings(1, true)),
      multi(g, reference(0.6), unsteady_settings(3, true));
  sloshwing::Motion m0;
  m0.theta = 0.0175;
  sloshwing::Motion m1 = m0;
  m1.theta = 0.03;
  m1.omega = 2.0;
  single.initialize(m0);
  multi.initialize(m0);
  const sloshwing::Step step{0.0, 0.005, m0, m1, 1};
  const ForceCoefficients a = single.trial(step), b = multi.trial(step);
  ASSERT_TRUE(single.trial_report().converged);
  ASSERT_TRUE(multi.trial_report().converged);
  EXPECT_GT(std::abs(a.cl), 0.05);  // a real lift to compare
  EXPECT_NEAR(b.cl, a.cl, 1e-5 * std::abs(a.cl) + 1e-7);
  EXPECT_NEAR(b.cm, a.cm, 1e-5 * std::abs(a.cl) + 1e-7);
}

// The next coupling iteration of a step, at a slightly corrected pose: started from where the
// last trial ended it needs far fewer pseudo-steps than from U^n, and its loads are as close to the
// converged ones (inner iterations to eight orders) as those of a start from U^n: within what the
// cases' three orders leave, 1 % of cl here. A new step starts from the committed levels again.
TEST(WarmRetrial, RepeatedTrialOfAStepStartsWhereTheLastEnded) {
  const StructuredGrid g = small_grid();
  FlowSettings tight_settings = coupled_settings(false);
  tight_settings.inner.drop_orders = 8;
  SectionFlow warm(g, reference(0.6), coupled_settings(true)), cold(g, reference(0.6), coupled_settings(false)),
      tight(g, reference(0.6), tight_settings);
  sloshwing::Motion m0;
  sloshwing::Motion first = m0, corrected = m0;
  first.theta = 0.02;
  first.omega = 4.0;
  corrected.theta = 0.0202;  // the coupling's correction: one per cent of the step's change
  corrected.omega = 4.04;
  for (SectionFlow* f : {&warm, &cold, &tight}) f->initialize(m0);
  const double dt = 0.005;
  warm.trial({0.0, dt, m0, first, 1});
  cold.trial({0.0, dt, m0, first, 1});
  const ForceCoefficients a = warm.trial({0.0, dt, m0, corrected, 1});
  const int warm_iterations = warm.trial_report().iterations;
  const ForceCoefficients b = cold.trial({0.0, dt, m0, corrected, 1});
  const int cold_iterations = cold.trial_report().iterations;
  const ForceCoefficients exact = tight.trial({0.0, dt, m0, corrected, 1});
  ASSERT_TRUE(warm.trial_report().converged);
  ASSERT_TRUE(cold.trial_report().converged);
  ASSERT_TRUE(tight.trial_report().converged);
  EXPECT_LT(warm_iterations, cold_iterations / 2) << warm_iterations << " against " << cold_iterations;
  std::printf("retrial: %d pseudo-steps from the last trial, %d from U^n; cl %.6f and %.6f, converged %.6f\n",
              warm_iterations, cold_iterations, a.cl, b.cl, exact.cl);
  const double tolerance = 0.01 * std::abs(exact.cl);
  EXPECT_NEAR(a.cl, exact.cl, tolerance);
  EXPECT_NEAR(b.cl, exact.cl, tolerance);
  EXPECT_NEAR(a.cm, exact.cm, tolerance);
  // After a commit the next step starts from the committed levels: both flows take it alike.
  warm.commit();
  cold.commit();
  const ForceCoefficients c = warm.trial({dt, dt, corrected, corrected, 1});
  const ForceCoefficients d = cold.trial({dt, dt, corrected, corrected, 1});
  EXPECT_NEAR(c.cl, d.cl, tolerance);
}

// A step taken again after a refused trial (LoadModel::discard_trials): the next trial starts
// from the committed flow, as a flow that never warm-starts takes it, bit for bit, and not from
// the refused trial's flow at its far pose.
TEST(WarmRetrial, ADiscardedTrialLeavesTheNextToStartFromTheCommittedFlow) {
  const StructuredGrid g = small_grid();
  SectionFlow warm(g, reference(0.6), coupled_settings(true)), cold(g, reference(0.6), coupled_settings(false));
  sloshwing::Motion m0, far = m0, near = m0;
  far.theta = 0.2;  // a wild guess of the iterations
  far.omega = 40.0;
  near.theta = 0.02;
  near.omega = 4.0;
  for (SectionFlow* f : {&warm, &cold}) f->initialize(m0);
  const double dt = 0.005;
  warm.trial({0.0, dt, m0, far, 1});
  warm.discard_trial();
  const ForceCoefficients a = warm.trial({0.0, dt, m0, near, 1});
  const ForceCoefficients b = cold.trial({0.0, dt, m0, near, 1});
  EXPECT_EQ(a.cl, b.cl);  // exactly: the same start, the same iterations
  EXPECT_EQ(a.cm, b.cm);
  EXPECT_EQ(warm.trial_report().iterations, cold.trial_report().iterations);
  // Without the discard the trial after the far one starts from its flow, and differs.
  SectionFlow kept(g, reference(0.6), coupled_settings(true));
  kept.initialize(m0);
  kept.trial({0.0, dt, m0, far, 1});
  EXPECT_NE(kept.trial({0.0, dt, m0, near, 1}).cl, b.cl);
}

}  // namespace

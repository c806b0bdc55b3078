// The fuel_sph solver over whole steps, for both integrators and both wall models: a hydrostatic
// tank stays at rest and carries the fuel's weight, a free slosh never gains energy (exactly so
// with dynamic walls, within a bound with extrapolated ones), trial steps repeat exactly, a
// restored state continues bit for bit, and the result does not depend on the number of OpenMP
// threads.
#include "fuel_sph/sph_solver.hpp"

#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace sloshwing;
using namespace sloshwing::fuel_sph;

constexpr double g = 9.80665, rho0 = 800;

struct Variant {
  Scheme scheme;
  WallModel walls;
};

// A tank `width` x `height` centred at (cx, 0) in body coordinates, filled to depth `depth`
// (optionally tilted in the first mode), resolved with spacing dx and h = 2 dx.
std::unique_ptr<SphSolver> make_solver(Variant v, double width, double height, double depth, double dx,
                                       double viscosity, double wave = 0, double cx = 0, bool level_at_pose = true,
                                       LoadSampling sampling = LoadSampling::last_substep) {
  SolverSettings s = make_settings(dx, 2.0, rho0, 10 * std::sqrt(2 * g * height), viscosity, g);
  s.scheme = v.scheme;
  s.load_sampling = sampling;
  s.physics.walls = v.walls;
  FillSpec fill;
  fill.level = -0.5 * height + depth;
  fill.wave_amplitude = wave;
  fill.level_at_initial_pose = level_at_pose;
  return std::make_unique<SphSolver>(s, TankGeometry::rectangle(width, height, {cx, 0.0}), fill);
}

Step at_rest(double t, double dt, int substeps = 1) {
  Step s;
  s.t = t;
  s.dt = dt;
  s.substeps = substeps;
  return s;
}

double max_speed(const Particles& p) {
  double v = 0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) v = std::max(v, std::hypot(p.vx[i], p.vy[i]));
  return v;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; });
}

void expect_identical(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.fluid_count, b.fluid_count);
  EXPECT_TRUE(same_bits(a.x, b.x));
  EXPECT_TRUE(same_bits(a.y, b.y));
  EXPECT_TRUE(same_bits(a.vx, b.vx));
  EXPECT_TRUE(same_bits(a.vy, b.vy));
  EXPECT_TRUE(same_bits(a.rho, b.rho));
  EXPECT_TRUE(same_bits(a.rates.ax, b.rates.ax));
  EXPECT_TRUE(same_bits(a.rates.drho, b.rates.drho));
  EXPECT_EQ(a.id, b.id);
}

class SphStep : public ::testing::TestWithParam<Variant> {};

TEST_P(SphStep, HydrostaticTankStaysAtRestAndCarriesTheWeight) {
  // 30 x 15 fluid particles, 0.15 m deep, in a tank centred 0.2 m from the reference point.
  auto solver = make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.0, 0.2);
  solver->initialize(Motion{});
  ASSERT_EQ(solver->fluid_count(), 450u);
  const double weight = solver->fluid_count() * solver->settings().physics.particle_mass * g;
  const double dt = 0.9 * solver->stable_dt();
  Loads l;
  for (int k = 0; k < 400; ++k) {
    l = solver->advance(at_rest(k * dt, dt));
    solver->commit();
  }
  // After 400 substeps (0.08 s, in which free fall would reach 0.8 m/s) only the start-up
  // transient remains: below 2 % of the free-fall speed over the depth with dynamic walls
  // (measured: 1 %), 4 % with extrapolated ones (measured: 3.2 %, the two surface particles at the
  // walls, which the dynamic walls' stiffness holds in place; they settle to 1 % by 0.5 s).
  const double bound = GetParam().walls == WallModel::dynamic ? 0.02 : 0.04;
  EXPECT_LT(max_speed(solver->committed()), bound * std::sqrt(2 * g * 0.15));
  EXPECT_NEAR(l.fy / -weight, 1.0, 0.01);
  EXPECT_NEAR(l.fx / weight, 0.0, 1e-9);
  // The weight acts through the tank's centre line, 0.2 m behind (downstream of) the reference
  // point, so it pitches the body nose-up: mz = -0.2 fy > 0 (motion.hpp's convention).
  EXPECT_GT(l.mz, 0.0);
  EXPECT_NEAR(l.mz / (-0.2 * l.fy), 1.0, 0.01);
}

TEST_P(SphStep, EnergyOfAFreeSloshNeverIncreases) {
  // A tank 0.4 m wide, 0.15 m deep, released with a 1 cm first-mode tilt; a viscosity high enough
  // that its dissipation dominates the integrators' own energy error.
  auto solver = make_solver(GetParam(), 0.4, 0.3, 0.15, 0.01, 1e-3, 0.01);
  solver->initialize(Motion{});
  const double dt = 0.9 * solver->stable_dt();
  double previous = solver->committed_energies().total();
  const double start = previous;
  for (int k = 0; k < 400; ++k) {
    solver->advance(at_rest(k * dt, dt));
    solver->commit();
    const Energies e = solver->committed_energies();
    if (GetParam().walls == WallModel::dynamic) {
      // Dynamic walls store the work the fluid does on them: the energy can only fall.
      ASSERT_LE(e.total(), previous) << "energy rose at step " << k + 1;
    } else {
      // Extrapolated walls hold no energy, so the work of their pressure on the fluid sliding
      // past them (zero in the continuum) is a discretisation error of either sign: the total
      // may rise briefly, but never above its start by more than 0.1 % of the slosh's energy,
      // rho0 g a^2 L / 4 for the tilt a = 1 cm across L = 0.4 m (measured: 0.04 %).
      ASSERT_LE(e.total() - start, 1e-3 * rho0 * g * 0.01 * 0.01 * 0.4 / 4)
          << "energy rose above its start at step " << k + 1;
    }
    previous = e.total();
  }
  EXPECT_GT(solver->committed_energies().kinetic, 0.0);  // it does slosh
  EXPECT_LT(previous, start);
}

TEST_P(SphStep, PitchedAndSpinningTankStartsWithTheFluidMovingWithIt) {
  // A tank 0.2 m behind the reference point, pitched 30 degrees nose-up and spinning: the fluid
  // starts inside the pitched tank (a wrong frame would put it outside and stop the run) and with
  // the tank's rigid velocity, so nothing sloshes relative to it.
  auto solver = make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.0, 0.2);
  Motion m0;
  m0.theta = 0.52;
  m0.omega = 0.3;
  m0.vy = 0.1;
  EXPECT_NO_THROW(solver->initialize(m0));
  const Particles& p = solver->committed();
  EXPECT_EQ(sloshing_mass(p, solver->settings().physics.particle_mass, m0, 1e-9), 0.0);
  // Nose-up pitch moves a point behind the reference point down.
  double mean_y = 0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) mean_y += p.y[i] / static_cast<double>(p.fluid_count);
  EXPECT_LT(mean_y, -0.05);
}

TEST_P(SphStep, TiltedTankAtRestStartsWithALevelSurfaceAndStaysAtRest) {
  // A tank held 20 degrees nose-up: the fill is laid out level under gravity (the fuel has
  // settled), with the particle count of the untilted fill. The surface is level to within the
  // lattice's staircase: the highest fluid particle is at most one spacing above the lowest
  // fluid-free node height, i.e. every fluid particle lies below every dry lattice node, up to
  // dx. Held there, the fluid stays nearly at rest: only the particles of the stepped surface
  // (the lattice is the tank's, the surface is not along it) settle, so its largest speed after
  // 0.1 s stays below 8 % of the free-fall speed over the fill's depth (measured 3.2-4.8 %) and
  // below a quarter of the surge a fill drawn parallel to the tilted floor sets off (measured
  // 0.10-0.15 of it).
  const double dx = 0.01, depth = 0.1;
  auto untilted = make_solver(GetParam(), 0.4, 0.3, depth, dx, 1e-6);
  untilted->initialize(Motion{});
  auto solver = make_solver(GetParam(), 0.4, 0.3, depth, dx, 1e-6);
  Motion m0;
  m0.theta = 20 * std::numbers::pi / 180;
  solver->initialize(m0);
  const Particles& p = solver->committed();
  ASSERT_EQ(p.fluid_count, untilted->committed().fluid_count);
  double top = -INFINITY;
  for (std::size_t i = 0; i < p.fluid_count; ++i) top = std::max(top, p.y[i]);
  double lowest_dry = INFINITY;
  for (const Point& q : solver->layout().dry) lowest_dry = std::min(lowest_dry, body_point(m0, q.x, q.y).y);
  EXPECT_LE(top, lowest_dry + 1e-12);
  EXPECT_GT(top, lowest_dry - 1.5 * dx);
  auto parallel = make_solver(GetParam(), 0.4, 0.3, depth, dx, 1e-6, 0.0, 0.0, false);
  parallel->initialize(m0);
  auto hold = [&](SphSolver& sph) {
    const double dt = 0.9 * sph.stable_dt();
    Step held = at_rest(0, dt);
    held.begin = held.end = m0;
    for (double t = 0; t < 0.1; t += dt) {
      held.t = t;
      sph.advance(held);
      sph.commit();
    }
    return max_speed(sph.committed());
  };
  const double level_speed = hold(*solver), parallel_speed = hold(*parallel);
  std::printf(
      "largest speed after 0.1 s held at 20 degrees: %.3g m/s (level start), %.3g m/s (parallel to the floor)\n",
      level_speed, parallel_speed);
  EXPECT_LT(level_speed, 0.08 * std::sqrt(2 * g * depth));
  EXPECT_LT(level_speed, 0.25 * parallel_speed);
}

TEST_P(SphStep, TrialStepsRepeatFromTheCommittedState) {
  auto solver = make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.01);
  solver->initialize(Motion{});
  const double dt = 2 * solver->stable_dt();
  Step moving = at_rest(0, dt, 3);
  moving.end.theta = 0.01;
  moving.end.omega = 0.01 / dt;
  moving.end.vy = 0.05;
  moving.end.y = 0.05 * dt;
  const Loads first = solver->advance(moving);
  const Particles trial = solver->trial();
  solver->advance(at_rest(0, dt, 3));  // a different guess in between
  const Loads again = solver->advance(moving);
  EXPECT_EQ(first.fx, again.fx);
  EXPECT_EQ(first.fy, again.fy);
  EXPECT_EQ(first.mz, again.mz);
  expect_identical(trial, solver->trial());
}

TEST_P(SphStep, RestoredStateContinuesBitForBit) {
  auto a = make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.01);
  a->initialize(Motion{});
  const double dt = 0.9 * a->stable_dt();
  for (int k = 0; k < 5; ++k) {
    a->advance(at_rest(k * dt, dt));
    a->commit();
  }
  auto b = make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.01);
  b->restore(a->committed(), a->committed_motion(), a->committed_loads(), a->initial_energies());
  const Loads la = a->advance(at_rest(5 * dt, dt, 2)), lb = b->advance(at_rest(5 * dt, dt, 2));
  EXPECT_EQ(la.fy, lb.fy);
  expect_identical(a->trial(), b->trial());
}

TEST_P(SphStep, CentredLoadsContinueBitForBitWithTheLastStepsMean) {
  // loads = "step_centred" carries each step's mean substep load on by the change from the
  // previous step's: a restart must hand that mean back, or the next step's load differs.
  auto make = [&] {
    return make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.01, 0, true, LoadSampling::step_centred);
  };
  auto a = make();
  a->initialize(Motion{});
  EXPECT_FALSE(a->committed_step_mean().has_value());
  const double dt = 0.9 * a->stable_dt();
  for (int k = 0; k < 5; ++k) {
    a->advance(at_rest(k * 3 * dt, 3 * dt, 3));
    a->commit();
  }
  ASSERT_TRUE(a->committed_step_mean().has_value());
  auto b = make(), c = make();
  b->restore(a->committed(), a->committed_motion(), a->committed_loads(), a->initial_energies(),
             a->committed_step_mean());
  c->restore(a->committed(), a->committed_motion(), a->committed_loads(), a->initial_energies());
  const Step next = at_rest(15 * dt, 3 * dt, 3);
  const Loads la = a->advance(next), lb = b->advance(next), lc = c->advance(next);
  EXPECT_EQ(la.fx, lb.fx);
  EXPECT_EQ(la.fy, lb.fy);
  EXPECT_EQ(la.mz, lb.mz);
  EXPECT_NE(la.fy, lc.fy);  // without the mean, the line starts from the step's first load
  // initialize() starts afresh: no mean from the steps before.
  a->initialize(Motion{});
  EXPECT_FALSE(a->committed_step_mean().has_value());
}

TEST_P(SphStep, OneAndTwoThreadsGiveIdenticalSteps) {
#ifndef _OPENMP
  FAIL() << "the unit tests must be built with OpenMP (tests/CMakeLists.txt links it)";
#else
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto s = make_solver(GetParam(), 0.3, 0.3, 0.15, 0.01, 1e-6, 0.01);
    s->initialize(Motion{});
    Step step = at_rest(0, 3 * s->stable_dt(), 4);
    step.end.theta = 0.02;
    step.end.omega = 0.5;
    s->advance(step);
    return s;
  };
  const int before = omp_get_max_threads();
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(before);
  expect_identical(one->trial(), two->trial());
  EXPECT_EQ(one->trial().rates.ay, two->trial().rates.ay);
#endif
}

INSTANTIATE_TEST_SUITE_P(Integrators, SphStep,
                         ::testing::Values(Variant{Scheme::newmark, WallModel::extrapolated},
                                           Variant{Scheme::symplectic, WallModel::extrapolated},
                                           Variant{Scheme::newmark, WallModel::dynamic},
                                           Variant{Scheme::symplectic, WallModel::dynamic}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.scheme == Scheme::newmark ? "Newmark" : "Symplectic") +
                                  (param_info.param.walls == WallModel::dynamic ? "DynamicWalls" : "ExtrapolatedWalls");
                         });

}  // namespace

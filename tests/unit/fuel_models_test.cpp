// The formulas behind the fuel plugins, without loading them: the equivalent mechanical model of
// a rectangular tank against linear sloshing theory and against an independent finite-difference
// solution, the frozen fuel's rigid-body properties and loads against the SDK's kinematics, and
// the sloshing tank's loads when the liquid follows the tank quasi-statically.
#include <sloshwing/toolkit/rigid_fuel_loads.hpp>
#include "fuel_pendulum/rectangular_tank_modes.hpp"
#include "fuel_pendulum/sloshing_tank.hpp"

#include <sloshwing/toolkit/fuel_tank.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

namespace {

namespace fp = sloshwing::fuel_pendulum;
constexpr double g = 9.80665, pi = std::numbers::pi;

// ---- equivalent mechanical model --------------------------------------------------------------

TEST(RectangularTankModes, FrequenciesAreThoseOfLinearSloshingTheory) {
  for (const auto& [L, h] : {std::pair{0.5, 0.15}, {1.0, 0.02}, {1.0, 3.0}}) {
    const auto model = fp::equivalent_model(L, h, 800.0, g, 5);
    ASSERT_EQ(model.modes.size(), 5u);
    for (int n = 1; n <= 5; ++n) {
      const double k = (2 * n - 1) * pi / L;  // antisymmetric modes: odd numbers of half waves
      const auto& mode = model.modes[n - 1];
      EXPECT_EQ(mode.n, n);
      EXPECT_DOUBLE_EQ(mode.wavenumber, k);
      EXPECT_DOUBLE_EQ(mode.omega * mode.omega, g * k * std::tanh(k * h)) << "L " << L << " h " << h << " n " << n;
    }
  }
}

TEST(RectangularTankModes, ModalMassesAreTheTextbookFractionsOfTheLiquid) {
  for (const double h_over_L : {1e-3, 0.1, 0.5, 1.0, 3.0}) {
    const auto model = fp::equivalent_model(1.0, h_over_L, 1000.0, g, 50);
    EXPECT_DOUBLE_EQ(model.liquid_mass, 1000.0 * h_over_L);
    double sum = 0;
    for (const auto& m : model.modes) sum += m.mass;
    EXPECT_LT(sum, model.liquid_mass) << h_over_L;  // some liquid always moves with the tank
    EXPECT_GT(model.fixed_mass, 0.0) << h_over_L;
    EXPECT_NEAR(model.fixed_mass + sum, model.liquid_mass, 1e-12 * model.liquid_mass);
    for (int n = 1; n <= 3; ++n) {
      // Ibrahim (2005) ch. 6: m_n / m_f = 8 tanh((2n-1) pi h/L) / ((2n-1)^3 pi^3 h/L)
      const double odd = 2 * n - 1;
      const double expected = 8 * std::tanh(odd * pi * h_over_L) / (odd * odd * odd * pi * pi * pi * h_over_L);
      EXPECT_NEAR(model.modes[n - 1].mass / model.liquid_mass, expected, 1e-14) << h_over_L << " " << n;
    }
  }
}

TEST(RectangularTankModes, DeepAndShallowLimitsOfTheFirstModalMass) {
  // Deep: tanh(3 pi) = 1 - 1.3e-8, so m_1 / m_f = 8 / (pi^3 h/L) to that accuracy.
  EXPECT_NEAR(fp::slosh_mass_fraction(1, 1.0, 3.0), 8 / (pi * pi * pi * 3.0), 2e-8 * 8 / (pi * pi * pi * 3.0));
  // Shallow: tanh(x)/x = 1 - x^2/3 with x = pi h/L = pi 1e-4, so m_1 / m_f = 8 / pi^2 to 3.3e-8,
  // and the modes together carry almost all the liquid: the shallow limits 8 / ((2n-1)^2 pi^2)
  // of the modal fractions sum to 1 over all n.
  EXPECT_NEAR(fp::slosh_mass_fraction(1, 1.0, 1e-4), 8 / (pi * pi), 1e-7);
  double fractions = 0, shallow_limits = 0;
  for (int n = 1; n <= 50; ++n) {
    fractions += fp::slosh_mass_fraction(n, 1.0, 1e-4);
    shallow_limits += 8 / ((2 * n - 1) * (2 * n - 1) * pi * pi);
  }
  // x_n = (2n-1) pi 1e-4 <= 0.031: each tanh(x)/x is 1 - x^2/3 > 1 - 3.3e-4; together they lose 1.3e-6.
  EXPECT_NEAR(fractions, shallow_limits, 1e-5);
  EXPECT_GT(shallow_limits, 0.995);  // the 50 modes hold all but 0.4 % (tail ~ 2 / (pi^2 n))
}

TEST(RectangularTankModes, ModeMassesSitAtTheFloorWhenShallowAndNearTheSurfaceWhenDeep) {
  // H_n = -(2/k_n) tanh(k_n h/2): -h (1 - (k h)^2 / 12) when shallow, -2/k_n when deep.
  const double shallow = 1e-3;
  EXPECT_NEAR(fp::slosh_mass_height(1, 1.0, shallow) / shallow, -1.0, 1e-5);
  EXPECT_NEAR(fp::slosh_mass_height(1, 1.0, 5.0), -2 / pi, 1e-6);  // 1 - tanh(5 pi / 2) = 3e-7
  EXPECT_NEAR(fp::slosh_mass_height(2, 1.0, 5.0), -2 / (3 * pi), 1e-12);
}

TEST(RectangularTankModes, SlowTiltOrAccelerationKeepsTheSurfaceLevelWhateverTheModeCount) {
  // Followed quasi-statically, mode n acts at z_n = H_n + g / omega_n^2; the fixed mass carries the
  // omitted modes, so the model's first moment is the level-surface liquid's, m_f (L^2/(12h) - h/2)
  // (its centre of mass h/2 below the surface, shifted sideways by L^2/(12h) per unit of slope).
  const double L = 0.5, h = 0.15, rho = 800;
  const double level_surface = rho * L * h * (L * L / (12 * h) - h / 2);
  for (const int N : {1, 3, 10}) {
    const auto model = fp::equivalent_model(L, h, rho, g, N);
    double first_moment = model.fixed_mass * model.fixed_height;
    for (const auto& m : model.modes) first_moment += m.mass * (m.height + g / (m.omega * m.omega));
    EXPECT_NEAR(first_moment, level_surface, 1e-12 * std::abs(level_surface)) << N;
  }
}

TEST(RectangularTankModes, ImpulsiveInertiaAgreesWithAFiniteDifferenceSolution) {
  // rho J, the inertia about the free-surface centre of the liquid whose surface is held at zero
  // potential, from an independent computation: a 5-point finite-difference solution of the
  // pitching tank's impulsive potential psi (normal derivative = wall velocity on the walls and
  // floor, psi = 0 on the surface), J = integral of |grad psi|^2, on 80, 160 and 320 cells per
  // shorter side. Richardson extrapolation of the pairs (80, 160) and (160, 320) agrees to 2.4e-8
  // and 2e-9 relative: the extrapolated values below carry errors of that order, well inside
  // the tolerance of 1e-7 relative.
  // The model holds rho J as I_0 + m_0 H_0^2 - sum_{n > N} m_n z_n^2.
  for (const auto& [L, h, J] : {std::tuple{1.0, 0.5, 0.01304482583}, {0.5, 1.0, 0.1419817135}}) {
    const int N = 3;
    const auto model = fp::equivalent_model(L, h, 1.0, g, N);
    double omitted = 0;
    for (int n = 200000; n > N; --n) {
      const double z = fp::quasi_static_height(n, L, h);
      omitted += model.liquid_mass * fp::slosh_mass_fraction(n, L, h) * z * z;
    }
    const double impulsive = model.fixed_inertia + model.fixed_mass * model.fixed_height * model.fixed_height - omitted;
    EXPECT_NEAR(impulsive, J, 1e-7 * J) << "L " << L << " h " << h;
  }
}

TEST(RectangularTankModes, TheRigidPartHasAPositiveInertia) {
  // The fixed mass stands for the impulsive liquid and the omitted modes, whose kinetic energy is
  // positive: I_0 > 0 for any depth and number of modes.
  for (const double h : {1e-3, 0.05, 0.3, 1.0, 5.0})
    for (const int N : {1, 3, 10})
      EXPECT_GT(fp::equivalent_model(1.0, h, 1.0, g, N).fixed_inertia, 0.0) << h << " " << N;
}

// ---- frozen fuel ------------------------------------------------------------------------------

// A 0.5 m x 0.3 m tank centred at (0.2, -0.1), 0.4 full of fuel of density 800 kg/m^3, as the
// shared tank reader describes it; the frozen fuel is its liquid at rest.
sloshwing::MassProperties frozen_fuel_of_the_tank() {
  sloshwing::FuelTank t;
  t.kind = sloshwing::TankShape::rectangle;
  t.geometry = sloshwing::TankGeometry::rectangle(0.5, 0.3, {0.2, -0.1});
  t.density = 800.0;
  t.level = -0.1 - 0.15 + 0.12;
  return t.liquid_mass();
}

TEST(FrozenFuel, TheLiquidIsARectangleOnTheTankFloor) {
  const auto f = frozen_fuel_of_the_tank();
  EXPECT_DOUBLE_EQ(f.mass, 800.0 * 0.5 * 0.12);
  EXPECT_DOUBLE_EQ(f.x, 0.2);
  EXPECT_NEAR(f.y, -0.1 - 0.15 + 0.06, 1e-15);
  // The polar moment about the centroid, integrated over the rectangle with 2-point Gauss-Legendre
  // rules on 10 x 10 cells, exact for the quadratic integrand up to rounding.
  const int cells = 10;
  const double gauss = 0.5 / std::sqrt(3.0), w = 0.5, d = 0.12;
  double inertia = 0;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (const double gx : {-gauss, gauss})
        for (const double gy : {-gauss, gauss}) {
          const double x = w * ((i + 0.5 + gx) / cells - 0.5), y = d * ((j + 0.5 + gy) / cells - 0.5);
          inertia += 800.0 * (x * x + y * y) * 0.25 * (w / cells) * (d / cells);
        }
  EXPECT_NEAR(f.inertia_about_centre(), inertia, 1e-12 * inertia);
}

TEST(FrozenFuel, AtRestTheLoadIsTheWeightAtTheCentreOfMass) {
  const auto f = frozen_fuel_of_the_tank();
  const auto l = sloshwing::rigid_fuel_loads(f, sloshwing::Motion{}, g);
  EXPECT_EQ(l.fx, 0.0);
  EXPECT_DOUBLE_EQ(l.fy, -f.mass * g);
  EXPECT_DOUBLE_EQ(l.mz, f.mass * g * f.x);  // nose-up positive: weight behind the reference point (x > 0)
}

// A smooth motion of the body with its exact derivatives.
sloshwing::Motion trajectory(double t) {
  sloshwing::Motion m;
  m.theta = 0.3 * std::sin(2 * t);
  m.omega = 0.6 * std::cos(2 * t);
  m.alpha = -1.2 * std::sin(2 * t);
  m.x = 0.1 * t * t;
  m.vx = 0.2 * t;
  m.ax = 0.2;
  m.y = 0.05 * std::cos(3 * t);
  m.vy = -0.15 * std::sin(3 * t);
  m.ay = -0.45 * std::cos(3 * t);
  return m;
}

TEST(FrozenFuel, LoadsAreMinusTheRateOfChangeOfMomentumPlusTheWeight) {
  // Momentum and angular momentum (about the inertial origin) of the fuel from the SDK's
  // body_point, differentiated by central differences (error O(dt^2) ~ 1e-8 of the values).
  const auto f = frozen_fuel_of_the_tank();
  auto momentum = [&](double t) {
    const auto p = sloshwing::body_point(trajectory(t), f.x, f.y);
    // Angular momentum nose-up (clockwise) positive, like omega: the orbital part is r x v with
    // the sign turned, y vx - x vy.
    return std::array<double, 3>{f.mass * p.vx, f.mass * p.vy,
                                 f.inertia_about_centre() * trajectory(t).omega + f.mass * (p.y * p.vx - p.x * p.vy)};
  };
  const double t = 0.7, dt = 1e-4;
  const auto before = momentum(t - dt), after = momentum(t + dt);
  const double dPx = (after[0] - before[0]) / (2 * dt), dPy = (after[1] - before[1]) / (2 * dt);
  const double dH = (after[2] - before[2]) / (2 * dt);
  const sloshwing::Motion m = trajectory(t);
  const auto cg = sloshwing::body_point(m, f.x, f.y);
  // The structure feels F = weight - dP/dt and, about the reference point at (m.x, m.y),
  // M = (torque of the weight about the origin - dH/dt) - (moment of F about the origin at r_ref).
  const double Fx = -dPx, Fy = -f.mass * g - dPy;
  const double Mz =
      sloshwing::moment_about(cg.x, cg.y, 0.0, -f.mass * g) - dH - sloshwing::moment_about(m.x, m.y, Fx, Fy);
  const auto l = sloshwing::rigid_fuel_loads(f, m, g);
  EXPECT_NEAR(l.fx, Fx, 1e-6 * std::abs(Fx));
  EXPECT_NEAR(l.fy, Fy, 1e-6 * std::abs(Fy));
  EXPECT_NEAR(l.mz, Mz, 1e-6 * std::abs(Mz));
}

// ---- sloshing tank ----------------------------------------------------------------------------

fp::SloshingTank tank_with_surface_at_the_reference_point(int modes) {
  sloshwing::RectangularTank t;
  t.width = 0.5;
  t.height = 0.3;
  t.depth = 0.15;
  t.center_y = 0.5 * t.height - t.depth;  // free surface at body y = 0
  return fp::SloshingTank(t, fp::equivalent_model(t.width, t.depth, 800.0, g, modes), 0.01, g);
}

TEST(SloshingTank, UnderSteadyAccelerationTheLoadIsThatOfTheLevelSurfaceLiquid) {
  // The tank accelerates at a sideways: in its frame gravity tilts by a/g, the surface stays
  // level across it, and the liquid's centre of mass moves by -(a/g) L^2/(12 h). The structure
  // feels F = (-m_f a, -m_f g) at that point, h/2 below the surface, so about the surface centre
  // the nose-up moment is M = -m_f a (L^2/(12 h) - h/2). With every mode in equilibrium, the model
  // must give exactly this.
  const double a = 1.5, L = 0.5, h = 0.15, mf = 800.0 * L * h;
  for (const int N : {1, 3}) {
    const auto tank = tank_with_surface_at_the_reference_point(N);
    sloshwing::Motion m;
    m.ax = a;
    const auto state = tank.at_rest(m, 0.0);
    const auto l = tank.loads(state, m);
    EXPECT_NEAR(l.fx, -mf * a, 1e-12 * mf * a) << N;
    EXPECT_NEAR(l.fy, -mf * g, 1e-12 * mf * g) << N;
    EXPECT_NEAR(l.mz, -mf * a * (L * L / (12 * h) - h / 2), 1e-12 * mf * a * L) << N;

    // ... and it stays there: a step under the same motion changes nothing.
    sloshwing::Step step;
    step.dt = 0.01;
    step.begin = step.end = m;
    step.substeps = 3;
    const auto next = tank.advance(state, step);
    for (std::size_t i = 0; i < state.size(); ++i) EXPECT_NEAR(next[i].q(0), state[i].q(0), 1e-15) << i;
  }
}

TEST(SloshingTank, TheDrawnSurfaceMovesTheLiquidAsTheModeMassesDo) {
  // The free surface of the drawings carries the first moment of the mode masses:
  // rho * integral of x eta(x) dx = sum_n m_n u_n (Simpson's rule, 2000 intervals).
  const auto tank = tank_with_surface_at_the_reference_point(3);
  fp::SloshingTank::State s(3);
  s[0].q(0) = 0.01;
  s[1].q(0) = -0.004;
  s[2].q(0) = 0.002;
  const double L = 0.5;
  const int intervals = 2000;
  double moment = 0;
  for (int j = 0; j <= intervals; ++j) {
    const double x = L * (double(j) / intervals - 0.5);
    const double weight = (j == 0 || j == intervals) ? 1 : (j % 2 ? 4 : 2);
    moment += weight * x * tank.surface_elevation(s, x);
  }
  moment *= 800.0 * (L / intervals) / 3;
  double expected = 0;
  for (std::size_t i = 0; i < 3; ++i) expected += tank.model().modes[i].mass * s[i].q(0);
  EXPECT_NEAR(moment, expected, 1e-9 * std::abs(expected));
}

}  // namespace

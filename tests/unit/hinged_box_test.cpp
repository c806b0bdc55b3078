// The hinged box's equation and its Newmark-beta step (structure_hinged_box/hinged_box_model.hpp)
// against the pendulum's classic results: the small-oscillation and finite-amplitude periods, energy
// conservation, viscous decay and the linear decay of Coulomb friction, and the signs of the
// convention (nose-up = clockwise).
#include "structure_hinged_box/hinged_box_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace {

using namespace sloshwing::hinged_box;
constexpr double pi = std::numbers::pi, degree = pi / 180, g = 9.80665;

// The box of cases/slosh_box.toml, with its CG moved off the vertical through the hinge so that
// the equilibrium is not at theta = 0.
BoxParameters offset_box() {
  BoxParameters p;
  p.dry_mass = 30;
  p.cg_x = 0.08;
  p.cg_y = -0.2;
  p.inertia_about_hinge = 1.0 + 30 * (0.08 * 0.08 + 0.2 * 0.2);
  p.gravity = g;
  return p;
}

std::vector<BoxState> simulate(const HingedBox& box, BoxState s, double dt, int steps, double mz = 0) {
  std::vector<BoxState> out{s};
  for (int i = 0; i < steps; ++i) out.push_back(s = box.step(s, dt, mz));
  return out;
}

// Times at which theta - centre crosses zero upwards, interpolated linearly between steps.
std::vector<double> upward_crossings(const std::vector<BoxState>& h, double dt, double centre) {
  std::vector<double> t;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    const double a = h[i].theta - centre, b = h[i + 1].theta - centre;
    if (a < 0 && b >= 0) t.push_back(dt * (double(i) - a / (b - a)));
  }
  return t;
}

double mean_period(const std::vector<double>& crossings) {
  return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

// Successive maxima of theta - centre, each refined by the vertex of the parabola through three
// steps.
std::vector<double> maxima(const std::vector<BoxState>& h, double centre) {
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < h.size(); ++i) {
    const double a = h[i - 1].theta, b = h[i].theta, c = h[i + 1].theta;
    if (b > a && b >= c && b > centre) {
      const double curvature = a - 2 * b + c;
      peaks.push_back(b - (c - a) * (c - a) / (8 * curvature) - centre);
    }
  }
  return peaks;
}

// Period of a pendulum of amplitude theta0 over its small-oscillation period: (2/pi) K(sin(theta0/2)),
// K by the arithmetic-geometric mean.
double finite_amplitude_factor(double theta0) {
  double a = 1, b = std::cos(theta0 / 2);
  for (int i = 0; i < 30; ++i) {
    const double next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = next;
  }
  return 1 / a;  // (2/pi) * pi / (2 AGM)
}

TEST(HingedBoxModel, TheWeightOfACgBehindTheHingePitchesNoseUp) {
  const HingedBox box(offset_box());
  // CG 0.08 m downstream of the hinge: its weight turns the box clockwise, nose-up.
  EXPECT_NEAR(box.gravity_moment(0), 30 * g * 0.08, 1e-12);
  // Nose-up (clockwise) rotation swings a CG below the hinge upstream (-x): the box hangs where
  // the rotated CG is straight below the hinge, at a positive angle here.
  const double eq = box.equilibrium_angle();
  EXPECT_GT(eq, 0);
  const auto r = sloshwing::rotate_nose_up(eq, 0.08, -0.2);
  EXPECT_NEAR(r.x, 0, 1e-15);
  EXPECT_NEAR(r.y, -box.cg_distance(), 1e-15);
  EXPECT_NEAR(box.gravity_moment(eq), 0, 1e-12);
  // A nose-up moment at the hanging box gives a nose-up acceleration.
  EXPECT_GT(box.with_consistent_acceleration(eq, 0, 5.0).alpha, 0);
  EXPECT_NEAR(box.energy(BoxState{eq, 0, 0, 0}), 0, 1e-12);
}

TEST(HingedBoxModel, SmallOscillationPeriodIsThePendulums) {
  const BoxParameters p = offset_box();
  const HingedBox box(p);
  const double d = std::hypot(p.cg_x, p.cg_y);
  const double expected = 2 * pi * std::sqrt(p.inertia_about_hinge / (p.dry_mass * g * d));
  EXPECT_NEAR(box.small_oscillation_period(), expected, 1e-12 * expected);

  // Released 0.5 degree from the equilibrium, 200 steps per period, 20 periods.
  const double eq = box.equilibrium_angle(), dt = expected / 200;
  const auto h = simulate(box, box.with_consistent_acceleration(eq + 0.5 * degree, 0, 0), dt, 4000);
  const auto crossings = upward_crossings(h, dt, eq);
  ASSERT_GE(crossings.size(), 19u);
  const double measured = mean_period(crossings);
  std::printf("small-oscillation period %.6f s, 2 pi sqrt(I_h / (m g d)) = %.6f s\n", measured, expected);
  // Newmark-beta lengthens the period by (w dt)^2 / 12 = 8.2e-5 here; the finite amplitude adds
  // theta0^2 / 16 = 4.8e-6. Allow 2e-4.
  EXPECT_NEAR(measured / expected, 1.0, 2e-4);
}

TEST(HingedBoxModel, TwentyDegreeSwingHasTheExactPendulumPeriod) {
  // The weight's moment is m g d sin(theta), not linearised: at 20 degrees the period is 0.77 %
  // longer than the small-oscillation one, far outside the tolerance below.
  const HingedBox box(offset_box());
  const double eq = box.equilibrium_angle(), t0 = box.small_oscillation_period(), dt = t0 / 400;
  const auto h = simulate(box, box.with_consistent_acceleration(eq + 20 * degree, 0, 0), dt, 8000);
  const double measured = mean_period(upward_crossings(h, dt, eq)) / t0;
  const double exact = finite_amplitude_factor(20 * degree);
  std::printf("20-degree period / small-oscillation period: %.6f, elliptic integral %.6f\n", measured, exact);
  // Newmark's period error, (w dt)^2 / 12 = 2.1e-5 at 400 steps per period; allow 1e-4.
  EXPECT_NEAR(measured, exact, 1e-4);
}

TEST(HingedBoxModel, UndampedEnergyStaysConstant) {
  const HingedBox box(offset_box());
  const double t0 = box.small_oscillation_period(), dt = t0 / 100;
  const auto h =
      simulate(box, box.with_consistent_acceleration(box.equilibrium_angle() + 20 * degree, 0, 0), dt, 10000);
  const double e0 = box.energy(h.front());
  double worst = 0, first_mean = 0, last_mean = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    worst = std::max(worst, std::abs(box.energy(h[i]) - e0));
    if (i < 1000) first_mean += box.energy(h[i]) / 1000;
    if (i >= h.size() - 1000) last_mean += box.energy(h[i]) / 1000;
  }
  std::printf("100 periods at 100 steps each: energy error at most %.3g of %.4f J/m, drift %.3g\n", worst / e0, e0,
              (last_mean - first_mean) / e0);
  // The average-acceleration rule conserves a linear oscillator's energy exactly; the weight's
  // nonlinearity leaves an oscillating error of order (w dt)^2 theta0^2 / 8 = 6e-5 at 20 degrees
  // and no drift (the rule is symmetric in time). Allow 2e-4, and a drift of 1e-5 over 100
  // periods (a dissipative or energy-gaining step would drift by its error every step).
  EXPECT_LT(worst / e0, 2e-4);
  EXPECT_LT(std::abs(last_mean - first_mean) / e0, 1e-5);
}

TEST(HingedBoxModel, ViscousBearingDecaysAtItsDampingRatio) {
  BoxParameters p = offset_box();
  const double d = std::hypot(p.cg_x, p.cg_y), k = p.dry_mass * g * d, zeta = 0.02;
  p.viscous_damping = 2 * zeta * std::sqrt(k * p.inertia_about_hinge);
  const HingedBox box(p);
  const double eq = box.equilibrium_angle(), dt = box.small_oscillation_period() / 200;
  const auto h = simulate(box, box.with_consistent_acceleration(eq + 1 * degree, 0, 0), dt, 2000);
  const auto peaks = maxima(h, eq);
  ASSERT_GE(peaks.size(), 8u);
  const double delta = std::log(peaks.front() / peaks.back()) / double(peaks.size() - 1);
  const double measured = delta / std::sqrt(4 * pi * pi + delta * delta);
  std::printf("damping ratio from the decay %.6f, c / (2 sqrt(k I_h)) = %.6f\n", measured, zeta);
  // Newmark-beta's damping error is of order (w dt)^2 = 1e-3; the peak refinement errs at
  // O((w dt)^2) in each amplitude, which cancels in the ratio. Allow 3e-3.
  EXPECT_NEAR(measured / zeta, 1.0, 3e-3);

  // What the bearing takes is the energy the box loses.
  double dissipated = 0;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) dissipated += box.dissipation(h[i], h[i + 1]).viscous;
  EXPECT_NEAR(box.energy(h.front()) - box.energy(h.back()), dissipated, 1e-3 * dissipated);
}

TEST(HingedBoxModel, CoulombFrictionTakesFourMcOverKPerCycle) {
  BoxParameters p = offset_box();
  const double d = std::hypot(p.cg_x, p.cg_y), k = p.dry_mass * g * d;
  p.friction_moment = k * 0.05 * degree;  // 4 M_c / k = 0.2 degree per cycle
  const HingedBox box(p);
  const double eq = box.equilibrium_angle(), dt = box.small_oscillation_period() / 200;
  const auto h = simulate(box, box.with_consistent_acceleration(eq + 3 * degree, 0, 0), dt, 200 * 20);
  const auto peaks = maxima(h, eq);
  ASSERT_GE(peaks.size(), 8u);
  const double per_cycle = 4 * p.friction_moment / k;
  for (std::size_t i = 0; i + 1 < peaks.size(); ++i) {
    // Linear decay: the same drop every cycle (a viscous decay would shrink it with the amplitude).
    // The exact pendulum drops by 4 M_c / k / (1 - (theta1^2 + theta2^2) / 12), 1.4e-3 more at 3
    // degrees; the friction changes sign within one step at each turn, an error of order
    // (w dt)^2 in the swing's energy. Allow 1 %.
    EXPECT_NEAR((peaks[i] - peaks[i + 1]) / per_cycle, 1.0, 1e-2) << "cycle " << i;
  }
  std::printf("Coulomb decay per cycle %.5f deg (first) %.5f deg (last), 4 M_c / k = %.5f deg\n",
              (peaks[0] - peaks[1]) / degree, (peaks[peaks.size() - 2] - peaks.back()) / degree, per_cycle / degree);

  // After 15 cycles the box sticks inside the dead band |theta - eq| <= M_c / k, at rest and
  // without the flip-flopping acceleration a Newmark stop would otherwise leave.
  const BoxState& last = h.back();
  EXPECT_EQ(last.omega, 0.0);
  EXPECT_EQ(last.alpha, 0.0);
  EXPECT_LE(std::abs(last.theta - eq), p.friction_moment / k * (1 + 1e-9));
  EXPECT_EQ(h[h.size() - 2].theta, last.theta);
}

TEST(HingedBoxModel, FrictionHoldsABoxReleasedInsideItsDeadBand) {
  BoxParameters p = offset_box();
  p.friction_moment = 2.0;  // N m/m; the weight's moment at 1 degree off is m g d 0.017 = 1.1
  const HingedBox box(p);
  const double start = box.equilibrium_angle() + 1 * degree;
  BoxState s = box.with_consistent_acceleration(start, 0, 0);
  EXPECT_EQ(s.alpha, 0.0);
  EXPECT_NEAR(s.friction, -box.gravity_moment(start), 1e-12);
  for (int i = 0; i < 100; ++i) s = box.step(s, 0.01, 0);
  EXPECT_EQ(s.theta, start);
  EXPECT_EQ(s.omega, 0.0);
  // A moment that, with the weight's, exceeds what friction can hold sets it moving, nose-up.
  s = box.step(s, 0.01, p.friction_moment - box.gravity_moment(start) + 1.0);
  EXPECT_GT(s.omega, 0);
}

TEST(HingedBoxModel, EnergyBalanceWithBearingAndLoadMoment) {
  BoxParameters p = offset_box();
  p.viscous_damping = 0.3;
  p.friction_moment = 0.4;
  const HingedBox box(p);
  const double dt = box.small_oscillation_period() / 400, mz = 3.0;
  const auto h =
      simulate(box, box.with_consistent_acceleration(box.equilibrium_angle() + 15 * degree, 0, mz), dt, 4000, mz);
  double bearing = 0;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    const StepWork w = box.dissipation(h[i], h[i + 1]);
    EXPECT_GE(w.viscous, 0);
    bearing += w.friction + w.viscous;
  }
  const double load_work = mz * (h.back().theta - h.front().theta);
  const double imbalance = box.energy(h.back()) - box.energy(h.front()) + bearing - load_work;
  std::printf("energy balance: bearing %.5f J/m, load %.5f J/m, imbalance %.3g J/m\n", bearing, load_work, imbalance);
  // Newmark's balance is exact but for the weight's nonlinear moment, (w dt)^2 theta0^2 / 8 = 2e-6
  // of the swing's energy at 400 steps per period, and the step in which the box sticks, whose
  // leftover acceleration is dropped: 1e-5 in all here. Allow 1e-4, still well below the bearing's
  // share (two thirds of the energy), so a term lost from the accounting fails it.
  EXPECT_LT(std::abs(imbalance), 1e-4 * box.energy(h.front()));
}

TEST(HingedBoxModel, RefusesStepsTheNewtonSolveCannotTrust) {
  const HingedBox box(offset_box());
  EXPECT_NEAR(box.largest_step(), box.small_oscillation_period() / pi, 1e-12);
  EXPECT_THROW(box.step(BoxState{}, box.largest_step() * 1.01, 0), std::domain_error);
  BoxParameters p = offset_box();
  p.inertia_about_hinge = 0.5 * p.dry_mass * (p.cg_x * p.cg_x + p.cg_y * p.cg_y);
  EXPECT_THROW(HingedBox{p}, std::invalid_argument);
}

}  // namespace

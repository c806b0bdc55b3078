// Free first-mode sloshing in fuel_sph (cases/standing_wave.toml: a fixed tank 1 m wide, fuel
// 0.5 m deep, released with its surface tilted 2 cm as the first mode), run through the sloshwing
// command.
//
// Reference: linear sloshing theory, w^2 = g k tanh(k h) with k = pi / L, L = 1 m, h = 0.5 m:
// a period of 1.1820 s. The period is that of the sinusoid (with an offset) that fits the record
// best in least squares, over three periods: the fluid's sway (its centre of mass), which the
// first mode dominates, and the difference of the wave gauges on the two walls. Tolerance 2 %:
// k a = 0.063, so the amplitude shortens the period by 0.04 % (Tadjbakhsh & Keller 1960's
// second-order correction), the fluid's compressibility lengthens it by about g h / c0^2 = 0.25 %,
// and the fit over three periods places it to about 0.3 % (three and five periods differ by that
// much); the rest is the discretisation, which the Slow test shows shrinking as dx halves.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/standing_wave.toml";
constexpr double g = 9.80665, width = 1.0, depth = 0.5, amplitude = 0.02, rho0 = 800;

double linear_period() {
  const double k = std::numbers::pi / width;
  return 2 * std::numbers::pi / std::sqrt(g * k * std::tanh(k * depth));
}

struct SloshRun {
  std::vector<double> t, centre_x, gauge_difference, total_energy, kinetic_energy;
};

// The case, with `sets` (more --set overrides), into the scratch directory `tag`.
SloshRun run_case(const std::string& sets, const std::string& tag) {
  const auto h5 = sloshwing::test::run_case(case_file, tag, sets);
  SloshRun run;
  run.t = read_h5_doubles(h5, "/history/t");
  run.centre_x = read_h5_doubles(h5, "/history/scalars/fuel/centre_of_mass_x");
  const auto left = read_h5_doubles(h5, "/history/scalars/fuel/level_probe_1");
  const auto right = read_h5_doubles(h5, "/history/scalars/fuel/level_probe_2");
  for (std::size_t i = 0; i < left.size(); ++i) run.gauge_difference.push_back(left[i] - right[i]);
  run.total_energy = read_h5_doubles(h5, "/history/scalars/fuel/total_energy");
  run.kinetic_energy = read_h5_doubles(h5, "/history/scalars/fuel/kinetic_energy");
  return run;
}

// Relative period errors of the fluid's sway and of the gauges.
double period_error(const std::vector<double>& t, const std::vector<double>& y) {
  return fitted_period(t, y, 2 * std::numbers::pi / linear_period()) / linear_period() - 1;
}

TEST(SphStandingWave, FirstModePeriodMatchesLinearTheory) {
  const SloshRun run = run_case("", "default");
  ASSERT_GT(run.t.size(), 700u);
  // The gauges start on the tilted surface: +a on the left wall, -a on the right.
  EXPECT_NEAR(run.gauge_difference.front(), 2 * amplitude, 0.05 * amplitude);
  const double sway = period_error(run.t, run.centre_x);
  const double gauges = period_error(run.t, run.gauge_difference);
  std::cout << "first-mode period: linear theory " << linear_period() << " s; centre of mass " << 100 * sway
            << "%, wall gauges " << 100 * gauges << "%\n";
  EXPECT_NEAR(sway, 0.0, 0.02);
  EXPECT_NEAR(gauges, 0.0, 0.02);
}

TEST(SphStandingWave, FreeSloshNeverGainsEnergy) {
  // Dynamic walls, whose compression energy makes the total a conserved quantity of the
  // semi-discrete equations (extrapolated walls store none; see wall_pressure.hpp). With
  // viscosity 1e-6 m^2/s it can only fall, up to the integrator's error: the kick-drift-kick
  // scheme conserves a nearby energy and lets the true one oscillate by O(dt^2); measured, the
  // largest rise in a 5 ms step is 2.4e-7 J/m at dx = 0.04. Round-off in the 35 J/m sums is near
  // 1e-13. Allowed: 1e-5 of the slosh's energy rho0 g a^2 L / 4 = 0.78 J/m per step and overall,
  // thirty times that error, while the extrapolated walls gain up to 2e-2 J/m in a step.
  const SloshRun run = run_case("--set fuel.fuel_sph.walls='\"dynamic\"'", "dynamic");
  const double slosh_energy = rho0 * g * amplitude * amplitude * width / 4;
  const double allowed = 1e-5 * slosh_energy;
  double largest_rise = -INFINITY, highest = -INFINITY;
  for (std::size_t i = 1; i < run.total_energy.size(); ++i) {
    largest_rise = std::max(largest_rise, run.total_energy[i] - run.total_energy[i - 1]);
    highest = std::max(highest, run.total_energy[i]);
  }
  const double peak_kinetic = *std::max_element(run.kinetic_energy.begin(), run.kinetic_energy.end());
  std::cout << "dynamic walls: peak kinetic energy " << peak_kinetic << " J/m, largest rise in a step " << largest_rise
            << " J/m, highest total " << highest << " J/m (from 0), final " << run.total_energy.back() << " J/m\n";
  EXPECT_GT(peak_kinetic, 0.5 * slosh_energy);  // it does slosh
  EXPECT_LE(largest_rise, allowed);
  EXPECT_LE(highest, allowed);
  EXPECT_LT(run.total_energy.back(), 0.0);
}

TEST(SphStandingWave, PeriodErrorShrinksWithResolutionSlow) {
  // Extrapolated walls (the case's) at 12, 25 and 50 particles over the depth: the period error
  // of the sway about halves with each halving of dx (measured: -1.56 %, -0.87 %, -0.49 %), so
  // each must be smaller than the last; the energy the walls' pressure adds or takes shrinks
  // faster (measured: at most 92 %, 15 % and 2.5 % of the slosh's energy).
  std::vector<double> errors, wander;
  for (double dx : {0.04, 0.02, 0.01}) {
    const SloshRun run = run_case("--set fuel.fuel_sph.dx=" + std::to_string(dx), "dx_" + std::to_string(dx));
    double worst = 0;
    for (double e : run.total_energy) worst = std::max(worst, std::abs(e));
    errors.push_back(period_error(run.t, run.centre_x));
    wander.push_back(worst / (rho0 * g * amplitude * amplitude * width / 4));
    std::cout << "dx = " << dx << " m: period " << 100 * errors.back() << "%, energy wanders by " << 100 * wander.back()
              << "% of the slosh's\n";
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    EXPECT_LT(std::abs(errors[k]), std::abs(errors[k - 1])) << "period error did not shrink at step " << k;
    EXPECT_LT(wander[k], wander[k - 1]) << "energy error did not shrink at step " << k;
  }
}

}  // namespace

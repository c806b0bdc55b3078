// Fuel at rest in a fixed tank in fuel_sph (cases/hydrostatic.toml: 1 m wide, 0.3 m deep, the
// paper's Newmark integrator, dynamic walls), run through the sloshwing command.
//
// Reference: hydrostatics, p = rho0 g (H - y) at depth H - y below the free surface, and a load
// on the tank equal to the fuel's weight. The case's pressure gauges sit 0.10, 0.20 and 0.29 m
// deep (on the centre line, half a spacing from a wall and in a bottom corner): all at least
// 2h = 8 cm below the surface, where the kernel is not cut short by it. Tolerances:
//  - the pressure averaged over the run within 2 % of rho0 g (H - y) (measured: 0.35-0.61 %, the
//    residual acoustic motion swinging the instantaneous values by up to 4 %);
//  - no drift over six first-mode periods (w^2 = g k tanh(k H), k = pi / L: 1.319 s): the means
//    over the first and the last period within 0.5 % of rho0 g (H - y) (measured: 0.01 %), the
//    load on the tank within 0.5 % of the weight over the last period (measured: 2e-6), and the
//    residual motion not growing (kinetic energy: measured 7e-4 J/m at most, falling; a fluid
//    gaining energy from its walls grows it tenfold in 20 s, see wall_pressure.hpp).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/hydrostatic.toml";
constexpr double g = 9.80665, rho0 = 800, width = 1.0, depth = 0.3;
constexpr std::array<double, 5> probe_depths{0.10, 0.20, 0.29, 0.20, 0.29};  // the case's pressure_probes

double first_mode_period() {
  const double k = std::numbers::pi / width;
  return 2 * std::numbers::pi / std::sqrt(g * k * std::tanh(k * depth));
}

struct RestRun {
  std::vector<double> t, fy, kinetic;
  std::vector<std::vector<double>> pressure;  // per probe
};

RestRun run_case(const std::string& sets, const std::string& tag) {
  const auto h5 = sloshwing::test::run_case(case_file, tag, sets);
  RestRun run;
  run.t = read_h5_doubles(h5, "/history/t");
  const auto loads = read_h5_doubles(h5, "/history/loads/fuel");
  for (std::size_t i = 1; i < loads.size(); i += 3) run.fy.push_back(loads[i]);
  run.kinetic = read_h5_doubles(h5, "/history/scalars/fuel/kinetic_energy");
  for (std::size_t k = 0; k < probe_depths.size(); ++k)
    run.pressure.push_back(read_h5_doubles(h5, "/history/scalars/fuel/pressure_probe_" + std::to_string(k + 1)));
  return run;
}

// Mean of v over the rows with t in [from, to].
double mean_over(const std::vector<double>& t, const std::vector<double>& v, double from, double to) {
  double sum = 0, n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] <= to) sum += v[i], n += 1;
  return sum / n;
}

double largest_over(const std::vector<double>& t, const std::vector<double>& v, double from, double to) {
  double m = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] <= to) m = std::max(m, v[i]);
  return m;
}

// Relative error of each gauge's pressure, averaged over the run, from rho0 g depth.
std::vector<double> pressure_errors(const RestRun& run) {
  std::vector<double> e;
  for (std::size_t k = 0; k < probe_depths.size(); ++k)
    e.push_back(mean_over(run.t, run.pressure[k], 0, run.t.back()) / (rho0 * g * probe_depths[k]) - 1);
  return e;
}

TEST(SphHydrostatic, PressureIsHydrostaticAndDoesNotDrift) {
  const double period = first_mode_period(), end = 8.0;
  const RestRun run = run_case("--set simulation.end_time=" + std::to_string(end), "default");
  ASSERT_NEAR(run.t.back(), end, 1e-9);
  const std::vector<double> errors = pressure_errors(run);
  for (std::size_t k = 0; k < probe_depths.size(); ++k) {
    const double head = rho0 * g * probe_depths[k];
    const double drift =
        (mean_over(run.t, run.pressure[k], end - period, end) - mean_over(run.t, run.pressure[k], 0, period)) / head;
    std::cout << "gauge " << k + 1 << ", " << probe_depths[k] << " m deep: " << 100 * errors[k]
              << "% from rho0 g depth, drift " << 100 * drift << "% over " << (end - period) / period << " periods\n";
    EXPECT_NEAR(errors[k], 0.0, 0.02) << "gauge " << k + 1;
    EXPECT_NEAR(drift, 0.0, 0.005) << "gauge " << k + 1;
  }
  const double weight = rho0 * g * width * depth;
  EXPECT_NEAR(mean_over(run.t, run.fy, end - period, end) / -weight, 1.0, 0.005);
  const double first = largest_over(run.t, run.kinetic, 0, period),
               last = largest_over(run.t, run.kinetic, end - period, end);
  std::cout << "kinetic energy: " << first << " J/m at most in the first period, " << last << " in the last\n";
  // Below the energy of the fuel moving at 1 cm/s, and not growing.
  EXPECT_LT(first, 0.5 * weight / g * 0.01 * 0.01);
  EXPECT_LE(last, first);
}

TEST(SphHydrostatic, PressureErrorShrinksWithResolutionSlow) {
  // 5, 10 and 20 particles over the depth (spacings that divide it, so that the fill is exact),
  // over 2 s: the rms of the gauges' errors must fall with each halving of dx (measured: 6.0 %,
  // 0.58 %, 0.48 %; the case's 15 particles give 0.51 %).
  std::vector<double> rms;
  for (double dx : {0.06, 0.03, 0.015}) {
    const RestRun run = run_case("--set simulation.end_time=2 --set fuel.fuel_sph.dx=" + std::to_string(dx),
                                 "dx_" + std::to_string(dx));
    double sum = 0;
    for (double e : pressure_errors(run)) sum += e * e;
    rms.push_back(std::sqrt(sum / double(probe_depths.size())));
    std::cout << "dx = " << dx << " m: rms pressure error " << 100 * rms.back() << "%\n";
  }
  for (std::size_t k = 1; k < rms.size(); ++k)
    EXPECT_LT(rms[k], rms[k - 1]) << "pressure error did not shrink at step " << k;
}

}  // namespace

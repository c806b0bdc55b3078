// Forced pitching of the NACA 64A010 in the Euler plugin (cases/naca64a010_pitching.toml: AGARD
// CT6, M = 0.796, mean 0 deg, amplitude 1.01 deg, k = 0.202 about 0.248 chord, from the
// steady flow), through the sloshwing command: the lift and moment loops become periodic after a
// few cycles, and they are converged in the time step and the grid. The loops are plotted with
// viz/plot_loops.py.
//
// Each loop is measured by the first harmonic of cl and cm over one pitch period (amplitude and
// phase relative to the pitch), computed from the history by the trapezoidal rule.
// Tolerances (the differences are the solver's own errors, there is no exact value):
//  - periodic: the harmonics of the third period against the second within 2 % of the amplitude
//    and 1 degree of phase (the start from the steady flow is an impulsive change of the pitch
//    rate, whose transient is decaying; measured 0.80 % and 0.32 deg for cl, 0.31 % and 0.05 deg
//    for cm);
//  - time step: 40 and 80 steps per period within 3 % and 3 degrees (BDF2: the difference of the
//    two is about 3/4 of the coarser step's error, O(dt^2); measured 0.26 % and 0.06 deg for cl,
//    0.10 % and 0.22 deg for cm);
//  - grid: 128 x 40 and 160 x 48 cells within 5 % and 3 degrees (the amplitude of cl is set by
//    the shock's excursion, which moves by about a cell; measured 0.03 % and 0.01 deg for cl,
//    0.15 % and 0.15 deg for cm).
// The first harmonic of cl is 5.93 per radian (0.1035 per degree), lagging the pitch by 21 deg.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/naca64a010_pitching.toml";
constexpr int periods = 3;

struct Loop {
  std::complex<double> cl, cm;  // first harmonics relative to the pitch's (phase 0 = in phase)
};

struct PitchingRun {
  std::vector<double> t, theta, cl, cm;
  std::filesystem::path history;
};

PitchingRun run(const std::string& name, const std::string& sets) {
  PitchingRun run;
  run.history = run_case(case_file, name, "--set simulation.periods=" + std::to_string(periods) + sets);
  run.t = read_h5_doubles(run.history, "/history/t");
  const auto motion = read_h5_doubles(run.history, "/history/motion");  // 9 columns per row
  for (std::size_t i = 0; i < run.t.size(); ++i) run.theta.push_back(motion[9 * i + 2]);
  run.cl = read_h5_doubles(run.history, "/history/scalars/aerodynamics/cl");
  run.cm = read_h5_doubles(run.history, "/history/scalars/aerodynamics/cm");
  return run;
}

// First Fourier coefficient of y over period number `p` (0-based) of the record.
std::complex<double> harmonic(const PitchingRun& r, const std::vector<double>& y, int p) {
  const double period = r.t.back() / periods, omega = 2 * std::numbers::pi / period;
  std::complex<double> sum = 0;
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    if (r.t[i - 1] < p * period - 1e-12 || r.t[i] > (p + 1) * period + 1e-12) continue;
    const double dt = r.t[i] - r.t[i - 1];
    sum += 0.5 * dt *
           (y[i - 1] * std::exp(std::complex<double>(0, -omega * r.t[i - 1])) +
            y[i] * std::exp(std::complex<double>(0, -omega * r.t[i])));
  }
  return sum * (2 / period);
}

Loop loop(const PitchingRun& r, int p) {
  const std::complex<double> pitch = harmonic(r, r.theta, p);
  return {harmonic(r, r.cl, p) / pitch, harmonic(r, r.cm, p) / pitch};
}

// Relative amplitude difference and phase difference [deg] of two harmonics.
std::pair<double, double> difference(std::complex<double> a, std::complex<double> b) {
  return {std::abs(std::abs(a) / std::abs(b) - 1), std::abs(std::arg(a / b)) * 180 / std::numbers::pi};
}

void expect_close(const char* what, std::complex<double> a, std::complex<double> b, double amplitude, double phase) {
  const auto [da, dp] = difference(a, b);
  std::cout << what << ": " << std::abs(a) << " at " << std::arg(a) * 180 / std::numbers::pi << " deg vs "
            << std::abs(b) << " at " << std::arg(b) * 180 / std::numbers::pi << " deg: " << 100 * da << " %, " << dp
            << " deg\n";
  EXPECT_LE(da, amplitude) << what;
  EXPECT_LE(dp, phase) << what;
}

TEST(EulerPitching, LoadLoopsArePeriodicAndConvergedInTimeStepAndGrid) {
  const std::string coarse = " --set aerodynamics.cells_around=128 --set aerodynamics.cells_normal=40";
  const PitchingRun base = run("coarse_40", coarse);
  const PitchingRun half_step = run("coarse_80", coarse + " --set simulation.steps_per_period=80");
  const PitchingRun fine = run("fine_40", "");

  const Loop second = loop(base, 1), third = loop(base, 2);
  expect_close("cl per radian, period 3 vs 2", third.cl, second.cl, 0.02, 1.0);
  expect_close("cm per radian, period 3 vs 2", third.cm, second.cm, 0.02, 1.0);

  const Loop dt2 = loop(half_step, 2), grid2 = loop(fine, 2);
  expect_close("cl per radian, 80 vs 40 steps per period", dt2.cl, third.cl, 0.03, 3.0);
  expect_close("cm per radian, 80 vs 40 steps per period", dt2.cm, third.cm, 0.03, 3.0);
  expect_close("cl per radian, 160 x 48 vs 128 x 40", grid2.cl, third.cl, 0.05, 3.0);
  expect_close("cm per radian, 160 x 48 vs 128 x 40", grid2.cm, third.cm, 0.05, 3.0);

  // The loops, plotted.
  const auto png = scratch_dir() / "loops.png";
  const auto r = run_shell("python3 " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/viz/plot_loops.py") + " " +
                           quote(base.history.string()) + " " + quote(half_step.history.string()) + " " +
                           quote(fine.history.string()) +
                           " --label '128 x 40, 40 steps' --label '128 x 40, 80 steps'"
                           " --label '160 x 48, 40 steps' --periods " +
                           std::to_string(periods) + " -o " + quote(png.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string bytes = read_text(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

}  // namespace

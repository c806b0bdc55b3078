// Free vibration of Isogai's case A section (V_f = 0), run through the sloshwing command with the
// default case cases/isogai_free_vibration.toml.
//
// Reference: for mu = 60, x_alpha = 1.8, r_alpha^2 = 3.48, omega_h/omega_alpha = 1 the coupled
// natural frequencies are 0.713 and 5.34 omega_alpha (the roots of
// (1 - w^2)(r^2 - r^2 w^2) = x^2 w^4, quoted to three figures in the paper's section 5.2).
// Tolerance 0.5%: the published values are rounded to 3 significant figures (0.07% and 0.1% of
// rounding) and Newmark-beta's period elongation (w dt)^2 / 12 is 0.06% for the upper mode at
// 400 steps per pitch period.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_free_vibration.toml";
constexpr double omega_alpha = 62.83;  // the case's pitch frequency [rad/s]

// The mode shape h/b : alpha of a mode at frequency ratio w (first row of (K - w^2 M) phi = 0).
double mode_shape_h_over_alpha(double w) {
  const double x_alpha = 1.8, w_h = 1.0;
  return w * w * x_alpha / (w_h * w_h - w * w);
}

// Mean frequency [rad/s] from the upward zero crossings of alpha, interpolated linearly.
double frequency_from_zero_crossings(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < 0 && y[i] >= 0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
  if (crossings.size() < 3) return NAN;
  return 2 * std::numbers::pi * double(crossings.size() - 1) / (crossings.back() - crossings.front());
}

double measured_frequency_ratio(double published, const std::string& tag) {
  const double alpha0 = 1.0 * std::numbers::pi / 180;  // 1 degree
  const double h0 = mode_shape_h_over_alpha(published) * alpha0;
  const auto out = scratch_dir() / tag;
  std::ostringstream sets;
  sets.precision(17);
  sets << " --set structure.initial_alpha_rate=0 --set structure.initial_alpha_deg=1.0"
       << " --set structure.initial_h=" << h0 << " --set simulation.steps_per_period=400"
       << " --set simulation.periods=" << (published > 1 ? 10 : 40) << " --set simulation.vtk_every=0";
  const auto r =
      run_sloshwing("run " + quote(case_file) + " -q --no-progress --out " + quote(out.string()) + sets.str());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto h5 = out / "history.h5";
  const auto t = read_h5_doubles(h5, "/history/t");
  const auto alpha = read_h5_doubles(h5, "/history/scalars/structure/alpha");
  return frequency_from_zero_crossings(t, alpha) / omega_alpha;
}

TEST(IsogaiFreeVibration, CoupledNaturalFrequencies) {
  for (double published : {0.713, 5.34}) {
    const double measured = measured_frequency_ratio(published, "mode_" + std::to_string(published));
    std::cout << "mode at " << published << " omega_alpha (published): measured " << measured << " omega_alpha, "
              << 100 * (measured / published - 1) << "%\n";
    EXPECT_NEAR(measured / published, 1.0, 0.005);
  }
}

TEST(IsogaiFreeVibration, EnergyConservedOver1000Periods) {
  // Undamped Newmark-beta (gamma = 1/2, beta = 1/4) conserves the discrete energy exactly; what
  // remains is round-off, which grows like sqrt(steps): 2e5 steps at 1e-16 each stay below 1e-12.
  const auto out = scratch_dir();
  const auto r = run_sloshwing("run " + quote(case_file) + " -q --no-progress --out " + quote(out.string()) +
                               " --set simulation.periods=1000 --set simulation.vtk_every=0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto energy = read_h5_doubles(out / "history.h5", "/history/scalars/structure/energy");
  ASSERT_EQ(energy.size(), 200000u + 1);  // 200 steps per period, and the initial state
  double worst = 0;
  for (double e : energy) worst = std::max(worst, std::abs(e - energy.front()));
  std::cout << "energy " << energy.front() << ", largest relative change " << worst / energy.front() << "\n";
  EXPECT_GT(energy.front(), 0);
  EXPECT_LT(worst / energy.front(), 1e-12);
}

}  // namespace

// fuel_pendulum against fuel_sph under forced sway of the same tank (cases/sway_comparison.toml):
// the horizontal force on the tank at the forcing frequency, the in-phase and quadrature
// components fitted by least squares over the run (which separates it from the free sloshing
// transient at the first-mode frequency).
//
// Small amplitude (2 mm, w = 0.56 w1): the linear regime in which the equivalent mechanical model
// is exact for a converged fluid. Tolerance 10%: the SPH resolution here (30 particles across)
// gives a first-mode frequency a few percent low (see the standing-wave validation), and the
// modal part of the force, amplified by 1/(1 - (w/w1)^2) = 1.46, carries about 60% of it; with
// the walls' boundary layer of particles the SPH tank is also slightly narrower in effect.
// Large amplitude (40 mm near resonance, w = 0.9 w1): the surface breaks and the linear model no
// longer holds. The disagreement there is printed and must exceed the small-amplitude one: the
// test shows where the cheap model stops being a stand-in, instead of hiding it.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/tests/validation/cases/sway_comparison.toml";

// Amplitude of the fx component at angular frequency w, over the second half of the record.
double forced_force_amplitude(const std::filesystem::path& history, double w) {
  const auto t = read_h5_doubles(history, "/history/t");
  const auto loads = read_h5_doubles(history, "/history/loads/fuel");
  double ss = 0, cc = 0, sc = 0, fs = 0, fc = 0;
  for (std::size_t i = t.size() / 2; i < t.size(); ++i) {
    const double s = std::sin(w * t[i]), c = std::cos(w * t[i]), f = loads[3 * i];
    ss += s * s, cc += c * c, sc += s * c, fs += f * s, fc += f * c;
  }
  const double det = ss * cc - sc * sc, a = (fs * cc - fc * sc) / det, b = (fc * ss - fs * sc) / det;
  return std::hypot(a, b);
}

double run_force(const std::string& plugin_sets, const std::string& forcing, double w, const std::string& tag) {
  const auto out = scratch_dir() / tag;
  const auto r = run_sloshwing("run " + quote(case_file) + " -q --no-progress --out " + quote(out.string()) + " " +
                               plugin_sets + " " + forcing);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return forced_force_amplitude(out / "history.h5", w);
}

TEST(PendulumVersusSph, ForcedSwayForceAgreesInTheLinearRegimeSlow) {
  const std::string sph = "--set fuel.plugin='\"fuel_sph\"' --set fuel.fuel_sph.particles_across=30";
  const std::string pendulum = "--set fuel.fuel_pendulum.modes=5";
  const double w_small = 2 * M_PI * 0.6;
  const double pendulum_small = run_force(pendulum, "", w_small, "pendulum_small");
  const double sph_small = run_force(sph, "", w_small, "sph_small");
  const double small_difference = std::abs(sph_small / pendulum_small - 1);
  std::cout << "2 mm at 0.56 w1: force amplitude pendulum " << pendulum_small << " N/m, SPH " << sph_small
            << " N/m, difference " << 100 * small_difference << "%\n";
  EXPECT_LT(small_difference, 0.10);

  const double f_large = 0.9 * 6.74 / (2 * M_PI);
  const std::string large = "--set structure.sway_amplitude=0.04 --set structure.frequency=" + std::to_string(f_large);
  const double pendulum_large = run_force(pendulum, large, 2 * M_PI * f_large, "pendulum_large");
  const double sph_large = run_force(sph, large, 2 * M_PI * f_large, "sph_large");
  const double large_difference = std::abs(sph_large / pendulum_large - 1);
  std::cout << "40 mm at 0.9 w1: force amplitude pendulum " << pendulum_large << " N/m, SPH " << sph_large
            << " N/m, difference " << 100 * large_difference << "%\n";
  EXPECT_GT(large_difference, small_difference);
}

}  // namespace

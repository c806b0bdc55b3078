// The prescribed structure moves as its formulas say, whatever the loads
// (cases/prescribed_pitch.toml): the pivot follows the sway alone, the pitch angle is harmonic,
// and velocities are the time derivatives of positions.
#include "test_support.hpp"

#include <sloshwing/motion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace sloshwing::test;

TEST(Prescribed, HarmonicPitchAboutAPivotWithSway) {
  const auto out = scratch_dir();
  const auto r = run_sloshwing(
      "run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/prescribed_pitch.toml") +
      " -q --no-progress --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t = read_h5_doubles(out / "history.h5", "/history/t");
  const auto m = read_h5_doubles(out / "history.h5", "/history/motion");
  const auto x = read_h5_column(out / "history.h5", "/history/motion", "x");
  const auto vx = read_h5_column(out / "history.h5", "/history/motion", "vx");
  const auto theta = read_h5_column(out / "history.h5", "/history/motion", "theta");
  const auto omega = read_h5_column(out / "history.h5", "/history/motion", "omega");
  const auto iterations = read_h5_doubles(out / "history.h5", "/history/iterations");
  ASSERT_EQ(t.size(), 3u * 64 + 1);
  const double w = 2 * std::numbers::pi * 2.0, deg = std::numbers::pi / 180;
  for (std::size_t i = 0; i < t.size(); ++i) {
    sloshwing::Motion mo;
    std::array<double, 9> row;
    for (int k = 0; k < 9; ++k) row[k] = m[i * 9 + k];
    mo = sloshwing::Motion::from_array(row);
    EXPECT_NEAR(mo.theta, deg * (1.0 + 5.0 * std::sin(w * t[i])), 1e-12);
    const auto pivot = sloshwing::body_point(mo, 0.25, 0.0);
    EXPECT_NEAR(pivot.x, 0.25 + 0.1 * std::cos(w * t[i]), 1e-12) << i;  // sin(wt + 90 deg)
    EXPECT_NEAR(pivot.y, 0.0, 1e-12) << i;
    EXPECT_NEAR(pivot.vx, -0.1 * w * std::sin(w * t[i]), 1e-10) << i;
    EXPECT_NEAR(pivot.vy, 0.0, 1e-10) << i;
    if (i > 0) {
      EXPECT_EQ(iterations[i], 1.0);  // a prescribed motion needs no coupling iterations
    }
  }
  // Velocity is the derivative of position: central differences agree to O(dt^2).
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i - 1];
    EXPECT_NEAR((x[i + 1] - x[i - 1]) / dt, vx[i], 0.02 * 0.1 * w) << i;
    EXPECT_NEAR((theta[i + 1] - theta[i - 1]) / dt, omega[i], 0.02 * 5 * deg * w) << i;
  }
}

TEST(Prescribed, FixedKindNeedsAnExplicitTimeStep) {
  const auto dir = scratch_dir();
  const auto file = write_file(
      dir / "fixed.toml",
      "[simulation]\nsteps_per_period = 10\nperiods = 1\n[structure]\nplugin = \"prescribed\"\nkind = \"fixed\"\n");
  const auto r = run_sloshwing("check " + quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no period"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fixed.toml:2: [simulation] steps_per_period"), std::string::npos) << r.output;
}

}  // namespace

// The NACA 64A010 section of aero_euler: the tabulated ordinates, the thickness of a 64A010 (10 %
// at about 40 % chord), the closed trailing edge and the round nose.
#include <sloshwing/toolkit/aerofoil.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using sloshwing::SymmetricAerofoil;

TEST(EulerAerofoil, MaximumThicknessIsTenPercentNearFortyPercentChord) {
  const auto a = SymmetricAerofoil::naca64a010();
  double t_max = 0, x_max = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double x = k / 20000.0, t = 2 * a.half_thickness(x);
    if (t > t_max) {
      t_max = t;
      x_max = x;
    }
  }
  EXPECT_NEAR(t_max, 0.10, 1e-3);
  EXPECT_GT(x_max, 0.35);
  EXPECT_LT(x_max, 0.45);
}

TEST(EulerAerofoil, PassesThroughTheTableAndClosesAtTheTrailingEdge) {
  const auto a = SymmetricAerofoil::naca64a010();
  EXPECT_NEAR(a.half_thickness(0.40), 0.049946, 1e-12);
  EXPECT_NEAR(a.half_thickness(0.05), 0.023307, 1e-12);
  EXPECT_NEAR(a.half_thickness(0.90), 0.010620, 1e-12);
  EXPECT_EQ(a.half_thickness(0.0), 0.0);
  EXPECT_EQ(a.half_thickness(1.0), 0.0);
  EXPECT_LT(a.half_thickness(0.999), 2e-4);  // closes linearly, no bump before the edge
  EXPECT_GT(a.half_thickness(0.999), 0.0);
}

TEST(EulerAerofoil, NoseFollowsTheLeadingEdgeRadius) {
  // y = sqrt(2 r x) to leading order: the spline is clamped to that slope in sqrt(x).
  const auto a = SymmetricAerofoil::naca64a010();
  const double r = a.leading_edge_radius(), x = 1e-5;
  EXPECT_NEAR(a.half_thickness(x) / std::sqrt(2 * r * x), 1.0, 0.01);
}

TEST(EulerAerofoil, IsConvexAheadAndNearlyStraightAft) {
  // The 64A modification makes the aft fifth of the section nearly straight: there the spline may
  // only bend as much as the table's four-decimal rounding (|y''| ~ 0.01, a radius of 100 chords);
  // ahead of it the section is convex everywhere, so the interpolation has no wiggles.
  const auto a = SymmetricAerofoil::naca64a010();
  const double h = 1e-3;
  for (double x = 0.01; x < 0.99; x += 0.005) {
    const double d2 = (a.half_thickness(x + h) - 2 * a.half_thickness(x) + a.half_thickness(x - h)) / (h * h);
    if (x < 0.75) { EXPECT_LT(d2, -0.05) << "x = " << x; }
    if (x > 0.80) { EXPECT_LT(std::abs(d2), 0.15) << "x = " << x; }
  }
}

}  // namespace

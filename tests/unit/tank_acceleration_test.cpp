// The tank's acceleration in units of g on prescribed motions with known accelerations: a plunge
// oscillation y = A sin(w t), whose downward acceleration A w^2 sin(w t) passes g once per period
// when A w^2 > g, and a small pitch oscillation theta0 sin(w t), whose point at arm bx aft of the
// reference point accelerates by about theta0 w^2 bx (to O(theta0^2), the centripetal part).
#include "analysis/tank_acceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace sloshwing;

// A sinusoid amplitude sin(w t) of one coordinate (plunge y or pitch theta), with its rate and
// acceleration, sampled every millisecond over `periods` periods.
struct Record {
  std::vector<double> t;
  std::vector<Motion> motion;
};
Record sinusoid(bool pitch, double amplitude, double w, double periods) {
  Record r;
  for (double s = 0; s < periods * 2 * M_PI / w - 1e-9; s += 0.001) {
    Motion q;
    const double x = amplitude * std::sin(w * s), v = amplitude * w * std::cos(w * s), a = -w * w * x;
    if (pitch) {
      q.theta = x, q.omega = v, q.alpha = a;
    } else {
      q.y = x, q.vy = v, q.ay = a;
    }
    r.t.push_back(s);
    r.motion.push_back(q);
  }
  return r;
}

TEST(TankAcceleration, PlungePassingGravityLiftsTheFuelOncePerPeriod) {
  const double g = 9.81, w = 6.0;
  const Record r = sinusoid(false, 1.5 * g / (w * w), w, 3);
  const auto a = analysis::tank_acceleration(r.t, r.motion, 1.0, -0.2, g);
  EXPECT_NEAR(a.peak_g, 1.5, 1e-6);
  EXPECT_NEAR(a.peak_floor_ratio, 1.5, 1e-6);
  EXPECT_EQ(a.lift_offs, 3);
  // First passes 1 where sin(w t) = 1 / 1.5.
  EXPECT_NEAR(a.first_lift_off, std::asin(1 / 1.5) / w, 2e-3);
}

TEST(TankAcceleration, PitchAccelerationGrowsWithTheArm) {
  const double g = 9.81, w = 6.0, theta0 = 0.01, bx = 3.0;
  const Record r = sinusoid(true, theta0, w, 2);
  const auto a = analysis::tank_acceleration(r.t, r.motion, bx, 0.0, g);
  const double expected = theta0 * w * w * bx / g;  // 0.11
  EXPECT_NEAR(a.peak_floor_ratio, expected, 0.01 * expected);
  EXPECT_EQ(a.lift_offs, 0);
  EXPECT_TRUE(std::isnan(a.first_lift_off));
}

}  // namespace

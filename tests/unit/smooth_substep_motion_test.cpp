// The smooth path over a coupled step's substeps (toolkit/smooth_substep_motion.hpp): it meets
// both ends in pose and rate, its rate is its pose's derivative, it is exact on motion cubic in
// time, and its acceleration is the step's, interpolated linearly. The linear path it replaces
// turns at the step's ends: its rate within a step is not its pose's.
#include <sloshwing/toolkit/smooth_substep_motion.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace sloshwing;

// Motion cubic in time in each pose component, and its exact derivatives.
struct Cubic {
  double c0, c1, c2, c3;
  double at(double t) const { return c0 + t * (c1 + t * (c2 + t * c3)); }
  double rate(double t) const { return c1 + t * (2 * c2 + 3 * t * c3); }
  double acceleration(double t) const { return 2 * c2 + 6 * t * c3; }
};
const Cubic X{0.1, -0.3, 2.0, -5.0}, Y{-0.2, 0.7, -1.5, 4.0}, Theta{0.01, 0.05, -0.8, 3.0};

Motion exact(double t) {
  Motion m;
  m.x = X.at(t), m.y = Y.at(t), m.theta = Theta.at(t);
  m.vx = X.rate(t), m.vy = Y.rate(t), m.omega = Theta.rate(t);
  m.ax = X.acceleration(t), m.ay = Y.acceleration(t), m.alpha = Theta.acceleration(t);
  return m;
}

Step step_from(double t, double dt, int substeps) {
  Step s;
  s.t = t, s.dt = dt, s.substeps = substeps;
  s.begin = exact(t), s.end = exact(t + dt);
  return s;
}

TEST(SmoothSubstepMotion, IsExactOnMotionCubicInTime) {
  const Step step = step_from(0.3, 0.05, 8);
  for (int k = 0; k <= step.substeps; ++k) {
    const double t = step.t + k * step.substep_dt();
    const Motion m = k == 0 ? smooth_motion_within_step(step, 0.0) : smooth_motion_after_substep(step, k);
    const Motion e = exact(t);
    EXPECT_NEAR(m.x, e.x, 1e-14) << "substep " << k;
    EXPECT_NEAR(m.y, e.y, 1e-14) << "substep " << k;
    EXPECT_NEAR(m.theta, e.theta, 1e-14) << "substep " << k;
    EXPECT_NEAR(m.vx, e.vx, 1e-12) << "substep " << k;
    EXPECT_NEAR(m.vy, e.vy, 1e-12) << "substep " << k;
    EXPECT_NEAR(m.omega, e.omega, 1e-12) << "substep " << k;
    // A cubic's acceleration is linear in time: the linear interpolation of the ends' is exact too.
    EXPECT_NEAR(m.alpha, e.alpha, 1e-12) << "substep " << k;
  }
}

TEST(SmoothSubstepMotion, MeetsBothEndsAndItsRateIsItsPosesDerivative) {
  // Ends that no cubic in the pose joins with these accelerations: the pose still meets both
  // ends, and the rate is the derivative of the pose, by central differences.
  Step step;
  step.dt = 0.02, step.substeps = 4;
  step.begin.theta = 0.01, step.begin.omega = 0.2, step.begin.alpha = -3.0;
  step.end.theta = 0.013, step.end.omega = 0.1, step.end.alpha = 7.0;
  const Motion a = smooth_motion_within_step(step, 0.0), b = smooth_motion_within_step(step, 1.0);
  EXPECT_DOUBLE_EQ(a.theta, step.begin.theta);
  EXPECT_DOUBLE_EQ(a.omega, step.begin.omega);
  EXPECT_DOUBLE_EQ(b.theta, step.end.theta);
  EXPECT_DOUBLE_EQ(b.omega, step.end.omega);
  const double ds = 1e-5;
  for (double s : {0.1, 0.37, 0.5, 0.9}) {
    const double derivative =
        (smooth_motion_within_step(step, s + ds).theta - smooth_motion_within_step(step, s - ds).theta) /
        (2 * ds * step.dt);
    EXPECT_NEAR(smooth_motion_within_step(step, s).omega, derivative, 1e-8) << "s = " << s;
    EXPECT_DOUBLE_EQ(smooth_motion_within_step(step, s).alpha, -3.0 + s * 10.0) << "s = " << s;
  }
}

TEST(SmoothSubstepMotion, TheLinearPathsRateIsNotItsPoses) {
  // What the smooth path is for: on Step's linear path the pose moves at the chord's constant rate
  // while the rate it reports changes over the step, so the path turns at each step's end.
  const Step step = step_from(0.0, 0.05, 10);
  const double chord = (step.end.theta - step.begin.theta) / step.dt;
  const Motion first = step.motion_after_substep(1), last = step.motion_after_substep(step.substeps);
  const double pose_rate_first = (first.theta - step.begin.theta) / step.substep_dt();
  EXPECT_NEAR(pose_rate_first, chord, 1e-12);
  EXPECT_GT(std::abs(first.omega - pose_rate_first), 1e-3);
  EXPECT_GT(std::abs(last.omega - chord), 1e-3);
}

}  // namespace

// Newmark-beta and the rigid-body kinematics helpers of the SDK.
#include <sloshwing/motion.hpp>
#include <sloshwing/toolkit/newmark.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using Oscillator = sloshwing::NewmarkLinear<1>;

Oscillator::State integrate(double dt, double t_end, double omega) {
  Oscillator osc(Oscillator::Matrix::Identity(), Oscillator::Matrix::Zero(),
                 Oscillator::Matrix::Constant(omega * omega));
  Oscillator::State s;
  s.q(0) = 1.0;
  s.a = osc.acceleration(s.q, s.v, Oscillator::Vector::Zero());
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i) s = osc.step(s, dt, Oscillator::Vector::Zero());
  return s;
}

TEST(Newmark, SecondOrderOnAHarmonicOscillator) {
  // Error against cos(t) at t = 1, halving dt: the ratio tends to 4 for a 2nd-order scheme. (At a
  // whole period the error would be 4th order: the amplitude is exact and cos is flat there.)
  const double e1 = std::abs(integrate(0.02, 1.0, 1.0).q(0) - std::cos(1.0));
  const double e2 = std::abs(integrate(0.01, 1.0, 1.0).q(0) - std::cos(1.0));
  const double e3 = std::abs(integrate(0.005, 1.0, 1.0).q(0) - std::cos(1.0));
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.05);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.05);
}

TEST(Newmark, ConservesEnergyOfAnUndampedSystem) {
  Oscillator osc(Oscillator::Matrix::Identity(), Oscillator::Matrix::Zero(), Oscillator::Matrix::Constant(4.0));
  Oscillator::State s;
  s.q(0) = 1.0;
  s.a = osc.acceleration(s.q, s.v, Oscillator::Vector::Zero());
  const double e0 = osc.energy(s);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    s = osc.step(s, 0.3, Oscillator::Vector::Zero());  // dt far beyond any explicit limit
    worst = std::max(worst, std::abs(osc.energy(s) - e0));
  }
  EXPECT_LT(worst / e0, 1e-11);  // round-off accumulated over 1e5 steps
}

TEST(Newmark, AStateSavedForARestartLoadsBackExactly) {
  // Two integrators' states in one plugin's record, apart by their prefixes, bit for bit.
  using N2 = sloshwing::NewmarkLinear<2>;
  N2::State s;
  s.q << 0.1, -1.0 / 3.0;
  s.v << 2.5e-7, 4.0;
  s.a << -9.81, 1e300;
  N2::State t = s;
  t.q(0) = 7.0;
  sloshwing::StateStore store;
  N2::save(store, s);
  N2::save(store, t, "second_");
  const N2::State back = N2::load(store), second = N2::load(store, "second_");
  EXPECT_EQ(back.q, s.q);
  EXPECT_EQ(back.v, s.v);
  EXPECT_EQ(back.a, s.a);
  EXPECT_EQ(second.q, t.q);
  EXPECT_EQ(second.a, t.a);
  // A record of another size (a one-DOF plugin's) is refused by name, not read past its end.
  sloshwing::StateStore one;
  sloshwing::NewmarkLinear<1>::save(one, sloshwing::NewmarkLinear<1>::State{});
  try {
    N2::load(one);
    ADD_FAILURE() << "a 1-DOF record loaded as a 2-DOF state";
  } catch (const sloshwing::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'q' has 1 values, expected 2"), std::string::npos) << e.what();
  }
}

TEST(Motion, InterpolationIsLinearInEveryComponent) {
  sloshwing::Motion a, b;
  a.theta = 0.1;
  b.theta = 0.3;
  b.vy = 2.0;
  b.alpha = -4.0;
  const auto m = sloshwing::interpolate(a, b, 0.25);
  EXPECT_DOUBLE_EQ(m.theta, 0.15);
  EXPECT_DOUBLE_EQ(m.vy, 0.5);
  EXPECT_DOUBLE_EQ(m.alpha, -1.0);
  const auto e = sloshwing::interpolate(a, b, 1.0);
  EXPECT_EQ(e.as_array(), b.as_array());
}

TEST(Motion, NoseUpIsClockwiseWithTheStreamToPlusX) {
  // A nose at body (-1, 0) rises when the section pitches nose-up by a quarter turn, and a tail
  // at (+1, 0) falls; the rate and acceleration of a body point follow from theta.
  sloshwing::Motion m;
  m.x = 1.0;
  m.theta = std::numbers::pi / 2;
  m.omega = 2.0;
  m.alpha = 3.0;
  const auto nose = sloshwing::body_point(m, -1.0, 0.0), tail = sloshwing::body_point(m, 1.0, 0.0);
  EXPECT_NEAR(nose.x, 1.0, 1e-15);
  EXPECT_NEAR(nose.y, 1.0, 1e-15);
  EXPECT_NEAR(tail.y, -1.0, 1e-15);
  // Arm of the nose (0, 1): a clockwise rate moves it towards +x; the centripetal part points
  // back to the reference point.
  EXPECT_NEAR(nose.vx, 2.0, 1e-15);
  EXPECT_NEAR(nose.vy, 0.0, 1e-15);
  EXPECT_NEAR(nose.ax, 3.0, 1e-15);
  EXPECT_NEAR(nose.ay, -4.0, 1e-15);
}

TEST(Motion, BodyPointDerivativesAreConsistent) {
  // Velocity and acceleration equal central differences of position and velocity along a motion.
  auto at = [](double t) {
    sloshwing::Motion m;
    m.theta = 0.3 * std::sin(2 * t);
    m.omega = 0.6 * std::cos(2 * t);
    m.alpha = -1.2 * std::sin(2 * t);
    m.y = 0.1 * t * t;
    m.vy = 0.2 * t;
    m.ay = 0.2;
    return m;
  };
  const double t = 0.7, h = 1e-5;
  const auto p = sloshwing::body_point(at(t), 0.4, -0.2);
  const auto a = sloshwing::body_point(at(t - h), 0.4, -0.2), b = sloshwing::body_point(at(t + h), 0.4, -0.2);
  EXPECT_NEAR((b.x - a.x) / (2 * h), p.vx, 1e-8);
  EXPECT_NEAR((b.y - a.y) / (2 * h), p.vy, 1e-8);
  EXPECT_NEAR((b.vx - a.vx) / (2 * h), p.ax, 1e-7);
  EXPECT_NEAR((b.vy - a.vy) / (2 * h), p.ay, 1e-7);
}

TEST(Motion, MomentOfALiftAheadOfTheReferencePointIsNoseUp) {
  EXPECT_GT(sloshwing::moment_about(-0.5, 0.0, 0.0, 10.0), 0.0);
  EXPECT_GT(sloshwing::moment_about(0.0, 0.2, 10.0, 0.0), 0.0);  // drag above the pivot: nose-up
  EXPECT_DOUBLE_EQ(sloshwing::moment_about(-0.5, 0.2, 3.0, 10.0), 0.2 * 3.0 + 0.5 * 10.0);
}

}  // namespace

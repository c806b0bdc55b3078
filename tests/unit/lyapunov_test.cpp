// The Rosenstein estimator of the largest Lyapunov exponent, on the Lorenz system (sigma 10,
// rho 28, beta 8/3), whose exponent is 0.906 (Sprott, Chaos and Time-Series Analysis, 2003),
// checked here against a Benettin tangent-space computation on the same trajectory. Required:
// 0.9 +/- 0.1 from the x signal alone (Rosenstein et al. report errors within about 10 % for the
// Lorenz system's x on records of a few thousand points, their Table 3), on 200 time units and on
// 60. And the verdict "no log-linear region" (the paper's NC) for what is not chaotic: a periodic
// signal, a decaying oscillation, two incommensurate tones (quasi-periodic) and white noise.
#include "analysis/lyapunov.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace {

using State = std::array<double, 3>;

State lorenz(const State& s) { return {10 * (s[1] - s[0]), s[0] * (28 - s[2]) - s[1], s[0] * s[1] - 8.0 / 3 * s[2]}; }

// The tangent map of the Lorenz flow applied to a perturbation v at state s.
State lorenz_tangent(const State& s, const State& v) {
  return {10 * (v[1] - v[0]), (28 - s[2]) * v[0] - v[1] - s[0] * v[2], s[1] * v[0] + s[0] * v[1] - 8.0 / 3 * v[2]};
}

// One RK4 step of the state and of a tangent vector together.
void rk4(State& s, State& v, double h) {
  auto add = [](const State& a, const State& b, double k) {
    return State{a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]};
  };
  const State k1 = lorenz(s), l1 = lorenz_tangent(s, v);
  const State s2 = add(s, k1, h / 2), v2 = add(v, l1, h / 2);
  const State k2 = lorenz(s2), l2 = lorenz_tangent(s2, v2);
  const State s3 = add(s, k2, h / 2), v3 = add(v, l2, h / 2);
  const State k3 = lorenz(s3), l3 = lorenz_tangent(s3, v3);
  const State s4 = add(s, k3, h), v4 = add(v, l3, h);
  const State k4 = lorenz(s4), l4 = lorenz_tangent(s4, v4);
  for (int i = 0; i < 3; ++i) {
    s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    v[i] += h / 6 * (l1[i] + 2 * l2[i] + 2 * l3[i] + l4[i]);
  }
}

std::vector<double> lorenz_x(int samples, double dt) {
  State s{1, 1, 1}, v{1, 0, 0};
  for (int i = 0; i < 5000; ++i) rk4(s, v, 0.01);  // onto the attractor
  std::vector<double> x;
  for (int i = 0; i < samples; ++i) {
    rk4(s, v, dt);
    x.push_back(s[0]);
  }
  return x;
}

TEST(Lyapunov, LorenzAgreesWithBenettinAndTheKnownValue) {
  const double dt = 0.01;
  State s{1, 1, 1}, v{1, 0, 0};
  for (int i = 0; i < 5000; ++i) rk4(s, v, dt);  // onto the attractor
  v = {1, 0, 0};
  std::vector<double> x;
  double log_growth = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    rk4(s, v, dt);
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    log_growth += std::log(norm);  // Benettin: renormalise every step, accumulate the stretch
    for (double& c : v) c /= norm;
    x.push_back(s[0]);
  }
  const double benettin = log_growth / (n * dt);
  sloshwing::analysis::LyapunovOptions options;
  options.embedding_dimension = 5;
  const auto rosenstein = sloshwing::analysis::largest_lyapunov_exponent(x, dt, options);
  std::cout << "Lorenz: Benettin " << benettin << ", Rosenstein " << rosenstein.exponent << " (delay "
            << rosenstein.delay << ", separation " << rosenstein.min_separation << ")\n";
  EXPECT_NEAR(benettin, 0.906, 0.1);  // 200 time units of a tangent vector: within 0.1 of Sprott's
  EXPECT_NEAR(rosenstein.exponent, 0.9, 0.1);
  EXPECT_NEAR(rosenstein.exponent, benettin, 0.1);
  EXPECT_TRUE(rosenstein.log_linear) << rosenstein.verdict;
}

TEST(Lyapunov, LorenzOnAShortRecord) {
  // 60 time units, sampled at 100 and 50 per unit, embedding 3 (the command's default).
  for (const double dt : {0.01, 0.02}) {
    const auto x = lorenz_x(int(60 / dt), dt);
    const auto e = sloshwing::analysis::largest_lyapunov_exponent(x, dt);
    EXPECT_TRUE(e.log_linear) << "dt " << dt << ": " << e.verdict;
    EXPECT_NEAR(e.exponent, 0.906, 0.1) << "dt " << dt;
  }
}

TEST(Lyapunov, PeriodicSignalHasNoPositiveExponent) {
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) x.push_back(std::sin(0.05 * i));
  const auto e = sloshwing::analysis::largest_lyapunov_exponent(x, 0.01);
  // Neighbours on a closed orbit keep their distance: the curve is flat.
  EXPECT_FALSE(e.log_linear) << e.exponent;
  EXPECT_NE(e.verdict.find("no log-linear region"), std::string::npos) << e.verdict;
  EXPECT_LT(std::abs(e.exponent), 0.05);
}

TEST(Lyapunov, QuasiPeriodicAndNoiseAreNotChaotic) {
  std::vector<double> beating, noise;
  std::uint32_t state = 12345;
  for (int i = 0; i < 20000; ++i) {
    beating.push_back(std::sin(0.1 * i) + 0.8 * std::sin(0.11 * i));  // 10 and 11 rad/s at dt 0.01
    state = state * 1664525u + 1013904223u;  // a linear congruential generator: reproducible noise
    noise.push_back(double(state) / 4294967296.0);
  }
  const auto b = sloshwing::analysis::largest_lyapunov_exponent(beating, 0.01);
  EXPECT_FALSE(b.log_linear) << b.verdict;
  const auto n = sloshwing::analysis::largest_lyapunov_exponent(noise, 0.01);
  EXPECT_FALSE(n.log_linear) << n.verdict;
}

TEST(Lyapunov, DecayingOscillationHasNoPositiveExponent) {
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) x.push_back(std::exp(-2e-4 * i) * std::sin(0.05 * i));
  const auto e = sloshwing::analysis::largest_lyapunov_exponent(x, 0.01);
  EXPECT_FALSE(e.log_linear) << e.verdict;
  EXPECT_LT(e.exponent, 0.05);
}

TEST(Lyapunov, TooShortARecordIsRefused) {
  EXPECT_THROW(sloshwing::analysis::largest_lyapunov_exponent({1, 2, 3, 4, 5}, 0.1), std::invalid_argument);
}

}  // namespace

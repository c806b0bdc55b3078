// Dominant frequencies and beating on constructed records with known components. Tolerances: a
// component's frequency to 0.2 % and its amplitude to 2 % (the parabola through an 8-times padded
// Hann spectrum is that close for records of 30 periods or more; the leakage of a neighbour 1.3
// main-lobe widths away adds about 1 %).
#include "analysis/spectral_peaks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace sloshwing::analysis;

std::pair<std::vector<double>, std::vector<double>> record(double duration, double dt, double (*f)(double)) {
  std::vector<double> t, y;
  for (double s = 0; s < duration; s += dt) {
    t.push_back(s);
    y.push_back(f(s));
  }
  return {t, y};
}

TEST(SpectralPeaks, OneToneAtAnyPhaseOfTheGrid) {
  const auto [t, y] = record(60, 0.01, [](double s) { return 0.3 + 2.0 * std::cos(6.1237 * s + 1.0); });
  const auto peaks = dominant_frequencies(t, y);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].frequency, 6.1237, 0.002 * 6.1237);
  EXPECT_NEAR(peaks[0].amplitude, 2.0, 0.02 * 2.0);
}

TEST(SpectralPeaks, TwoCloseTonesResolveAndBeat) {
  // 10 and 11 rad/s over 30 s: 4.8 bins apart, 2.4 Hann main-lobe half-widths.
  const auto [t, y] = record(30, 0.01, [](double s) { return std::sin(10 * s) + 0.5 * std::sin(11 * s); });
  const auto peaks = dominant_frequencies(t, y);
  ASSERT_GE(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency, 10, 0.02);
  EXPECT_NEAR(peaks[1].frequency, 11, 0.02);
  EXPECT_NEAR(peaks[1].amplitude / peaks[0].amplitude, 0.5, 0.02);
  const Beating b = detect_beating(peaks);
  ASSERT_TRUE(b.beating);
  EXPECT_NEAR(b.envelope_period, 2 * M_PI, 0.1);
}

TEST(SpectralPeaks, DistantOrSmallComponentsDoNotBeat) {
  const auto [t, y] = record(30, 0.01, [](double s) { return std::sin(10 * s) + 0.5 * std::sin(25 * s); });
  EXPECT_FALSE(detect_beating(dominant_frequencies(t, y)).beating);  // 25 is not close to 10
  const auto [t2, y2] = record(30, 0.01, [](double s) { return std::sin(10 * s) + 0.12 * std::sin(11 * s); });
  EXPECT_FALSE(detect_beating(dominant_frequencies(t2, y2)).beating);  // 0.12 < 0.2: a ripple
}

TEST(SpectralPeaks, ConstantRecordHasNoPeaks) {
  const auto [t, y] = record(10, 0.01, [](double) { return 1.0; });
  EXPECT_TRUE(dominant_frequencies(t, y).empty());
}

}  // namespace

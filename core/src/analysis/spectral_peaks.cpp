#include "analysis/spectral_peaks.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace sloshwing::analysis {

std::vector<SpectralPeak> dominant_frequencies(const std::vector<double>& t, const std::vector<double>& y,
                                               SpectrumOptions o) {
  if (t.size() != y.size()) throw std::invalid_argument("dominant_frequencies: t and y differ in length");
  const std::size_t n = y.size();
  if (n < 8) return {};
  const double dt = (t.back() - t.front()) / double(n - 1);
  if (!(dt > 0)) throw std::invalid_argument("dominant_frequencies: t must increase");
  double mean = 0;
  for (double v : y) mean += v;
  mean /= double(n);
  // Zero padding to points_per_bin x the record's length puts grid points that far apart.
  std::size_t length = 1;
  while (length < n * std::size_t(std::max(1, o.points_per_bin))) length *= 2;
  std::vector<double> padded(length, 0.0);
  double window_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * double(i) / double(n - 1));
    padded[i] = w * (y[i] - mean);
    window_sum += w;
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  const double bin = 2 * std::numbers::pi / (double(length) * dt);  // [rad/time] per padded bin
  std::size_t last = length / 2;
  if (o.highest_frequency > 0) last = std::min(last, std::size_t(o.highest_frequency / bin) + 1);
  std::vector<double> magnitude(last + 1);
  for (std::size_t k = 0; k <= last; ++k) magnitude[k] = std::abs(spectrum[k]);

  std::vector<SpectralPeak> peaks;
  for (std::size_t k = 1; k < last; ++k) {
    if (!(magnitude[k] > magnitude[k - 1] && magnitude[k] >= magnitude[k + 1])) continue;
    // Vertex of the parabola through the three grid points.
    const double a = magnitude[k - 1], b = magnitude[k], c = magnitude[k + 1];
    const double denominator = a - 2 * b + c;
    const double shift = denominator < 0 ? std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5) : 0.0;
    const double height = b - 0.25 * (a - c) * shift;
    peaks.push_back({(double(k) + shift) * bin, 2 * height / window_sum});
  }
  std::sort(peaks.begin(), peaks.end(), [](const auto& p, const auto& q) { return p.amplitude > q.amplitude; });
  if (peaks.empty()) return peaks;
  const double floor = o.relative_threshold * peaks.front().amplitude;
  std::erase_if(peaks, [&](const SpectralPeak& p) { return p.amplitude < floor; });
  if (int(peaks.size()) > o.max_peaks) peaks.resize(std::size_t(o.max_peaks));
  return peaks;
}

Beating detect_beating(const std::vector<SpectralPeak>& peaks, BeatingOptions o) {
  Beating b;
  if (peaks.size() < 2) return b;
  b.first = peaks.front();
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    const SpectralPeak& p = peaks[i];
    const double separation = std::abs(p.frequency - b.first.frequency);
    const double mean = 0.5 * (p.frequency + b.first.frequency);
    if (separation > o.max_relative_separation * mean || p.amplitude < o.min_amplitude_ratio * b.first.amplitude)
      continue;
    b.beating = true;
    b.second = p;
    b.envelope_period = 2 * std::numbers::pi / separation;
    break;
  }
  return b;
}

}  // namespace sloshwing::analysis

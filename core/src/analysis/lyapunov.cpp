#include "analysis/lyapunov.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sloshwing::analysis {
namespace {

// First lag at which the autocorrelation falls below 1 - 1/e: a standard choice of delay that
// makes the embedding coordinates roughly independent (Rosenstein et al. section 3).
int autocorrelation_delay(const std::vector<double>& x) {
  const std::size_t n = x.size();
  double mean = 0;
  for (double v : x) mean += v;
  mean /= double(n);
  double c0 = 0;
  for (double v : x) c0 += (v - mean) * (v - mean);
  if (!(c0 > 0)) return 1;
  for (std::size_t lag = 1; lag < n / 2; ++lag) {
    double c = 0;
    for (std::size_t i = 0; i + lag < n; ++i) c += (x[i] - mean) * (x[i + lag] - mean);
    if (c / c0 < 1 - 1 / std::numbers::e) return int(lag);
  }
  return int(n / 10);
}

// Mean period in samples from the mean frequency of the power spectrum, estimated without an FFT
// by the zero-crossing rate about the mean (adequate for the Theiler window it sets).
int mean_period_samples(const std::vector<double>& x) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= double(x.size());
  int crossings = 0;
  for (std::size_t i = 1; i < x.size(); ++i)
    if ((x[i - 1] - mean) * (x[i] - mean) < 0) ++crossings;
  return crossings < 2 ? int(x.size() / 10) : int(2.0 * double(x.size()) / crossings);
}

// The fitted region and the verdict on it (see LyapunovOptions).
void select_log_linear_region(LyapunovEstimate& e, double dt, const LyapunovOptions& o) {
  const std::vector<double>& y = e.divergence;
  const int K = int(y.size());
  const double y0 = y.front(), plateau = *std::max_element(y.begin(), y.end());
  const double lo = y0 + o.fit_from * (plateau - y0), hi = y0 + o.fit_to * (plateau - y0);
  int first = 0;
  while (first + 1 < K && y[std::size_t(first)] < lo) ++first;
  int last = first;
  while (last + 1 < K && y[std::size_t(last + 1)] <= hi) ++last;
  const int samples = last - first + 1;
  double st = 0, sy = 0, stt = 0, sty = 0, syy = 0;
  for (int k = first; k <= last; ++k) {
    const double tk = k * dt, yk = y[std::size_t(k)];
    st += tk, sy += yk, stt += tk * tk, sty += tk * yk, syy += yk * yk;
  }
  const double n = samples, vt = stt - st * st / n, cty = sty - st * sy / n, vy = syy - sy * sy / n;
  const double slope = vt > 0 ? cty / vt : 0;
  const double residual = vt > 0 ? std::sqrt(std::max(0.0, (vy - slope * cty) / n)) : 0;
  const double rise = slope * (last - first) * dt;
  e.fit_first = first;
  e.fit_last = last;
  e.exponent = slope;
  char text[640];
  if (samples < o.min_samples || rise < o.min_rise || residual > o.linearity * rise) {
    e.log_linear = false;
    std::snprintf(text, sizeof text,
                  "no log-linear region: between %.0f%% and %.0f%% of its way to its plateau (which it reaches "
                  "%.3g above its start) the divergence curve spans %d samples and a line through them rises by "
                  "%.3g with an rms residual of %.2g; a log-linear region needs %d samples, a rise of %.3g and a "
                  "residual within %.2g of the rise",
                  100 * o.fit_from, 100 * o.fit_to, plateau - y0, samples, rise, residual, o.min_samples, o.min_rise,
                  o.linearity);
  } else {
    e.log_linear = true;
    std::snprintf(text, sizeof text,
                  "log-linear over samples %d-%d of the divergence curve (%.4g to %.4g after the pairs' start): "
                  "rise %.3g, rms residual %.2g",
                  first, last, first * dt, last * dt, rise, residual);
  }
  e.verdict = text;
}

}  // namespace

LyapunovEstimate largest_lyapunov_exponent(const std::vector<double>& x, double dt, LyapunovOptions o) {
  if (!(dt > 0)) throw std::invalid_argument("largest_lyapunov_exponent: dt must be positive");
  if (o.embedding_dimension < 1) throw std::invalid_argument("largest_lyapunov_exponent: embedding dimension < 1");
  LyapunovEstimate e;
  e.delay = o.delay > 0 ? o.delay : autocorrelation_delay(x);
  e.min_separation = o.min_separation > 0 ? o.min_separation : mean_period_samples(x);
  const int m = o.embedding_dimension, J = e.delay;
  const long points = long(x.size()) - long(m - 1) * J;
  const int K = o.max_steps > 0 ? o.max_steps : int(std::max(2L, points / 10));
  if (points < 2L * K + e.min_separation + 2)
    throw std::invalid_argument("largest_lyapunov_exponent: the record is too short for this embedding");

  auto distance2 = [&](long i, long j) {
    double d = 0;
    for (int c = 0; c < m; ++c) {
      const double v = x[std::size_t(i + long(c) * J)] - x[std::size_t(j + long(c) * J)];
      d += v * v;
    }
    return d;
  };
  // Nearest neighbour of each reference point among those that can be followed for K steps.
  const long usable = points - K;
  std::vector<long> neighbour(std::size_t(usable), -1);
#pragma omp parallel for schedule(dynamic, 64)
  for (long i = 0; i < usable; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (long j = 0; j < usable; ++j) {
      if (std::abs(i - j) <= e.min_separation) continue;
      const double d = distance2(i, j);
      if (d > 0 && d < best) {
        best = d;
        neighbour[std::size_t(i)] = j;
      }
    }
  }
  e.divergence.assign(std::size_t(K), 0.0);
  for (int k = 0; k < K; ++k) {
    double sum = 0;
    long count = 0;
    for (long i = 0; i < usable; ++i) {
      const long j = neighbour[std::size_t(i)];
      if (j < 0) continue;
      const double d = distance2(i + k, j + k);
      if (d > 0) {
        sum += 0.5 * std::log(d);
        ++count;
      }
    }
    e.divergence[std::size_t(k)] = count ? sum / double(count) : NAN;
  }
  select_log_linear_region(e, dt, o);
  return e;
}

}  // namespace sloshwing::analysis

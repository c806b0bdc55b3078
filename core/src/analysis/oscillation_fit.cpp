#include "analysis/oscillation_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sloshwing::analysis {
namespace {

struct Extremum {
  double t, value;
};

// Vertex of the parabola through three equally or unequally spaced samples.
Extremum parabola_vertex(double t0, double y0, double t1, double y1, double t2, double y2) {
  const double d0 = (y1 - y0) / (t1 - t0), d1 = (y2 - y1) / (t2 - t1);
  const double curvature = (d1 - d0) / (t2 - t0);  // half the second derivative
  if (curvature == 0) return {t1, y1};
  const double slope_mid = d0 + curvature * (t1 - t0);  // derivative at t1 of the parabola
  const double dt = std::clamp(-slope_mid / (2 * curvature), t0 - t1, t2 - t1);
  return {t1 + dt, y1 + slope_mid * dt + curvature * dt * dt};
}

std::vector<Extremum> extrema_about(const std::vector<double>& t, const std::vector<double>& y, std::size_t begin,
                                    std::size_t end, double mean) {
  std::vector<Extremum> out;
  for (std::size_t i = begin + 1; i + 1 < end; ++i) {
    const double a = y[i - 1] - mean, b = y[i] - mean, c = y[i + 1] - mean;
    const bool maximum = b > a && b >= c && b > 0, minimum = b < a && b <= c && b < 0;
    if (!maximum && !minimum) continue;
    const Extremum e = parabola_vertex(t[i - 1], a, t[i], b, t[i + 1], c);
    // Keep extrema alternating in sign: of two of the same sign in a row (noise), the larger.
    if (!out.empty() && std::signbit(out.back().value) == std::signbit(e.value)) {
      if (std::abs(e.value) > std::abs(out.back().value)) out.back() = e;
      continue;
    }
    out.push_back(e);
  }
  return out;
}

struct Line {
  double slope = 0, intercept = 0;
};

Line least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  Line l;
  l.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  l.intercept = (sy - l.slope * sx) / n;
  return l;
}

// Indices [begin, end) of the samples inside the window.
std::pair<std::size_t, std::size_t> window_range(const std::vector<double>& t, const FitWindow& w) {
  const double t0 = t.front(), duration = t.back() - t.front();
  const double from = t0 + w.skip_fraction * duration, to = t0 + w.end_fraction * duration;
  return {std::size_t(std::lower_bound(t.begin(), t.end(), from) - t.begin()),
          std::size_t(std::upper_bound(t.begin(), t.end(), to) - t.begin())};
}

double mean_of(const std::vector<double>& y, std::size_t begin, std::size_t end) {
  double m = 0;
  for (std::size_t i = begin; i < end; ++i) m += y[i];
  return m / double(end - begin);
}

}  // namespace

RmsTrend rms_trend(const std::vector<double>& t, const std::vector<double>& y, FitWindow window, int pieces) {
  if (t.size() != y.size()) throw std::invalid_argument("rms_growth_rate: t and y differ in length");
  if (pieces < 2) throw std::invalid_argument("rms_growth_rate: needs at least 2 pieces");
  const RmsTrend none{NAN, NAN};
  if (t.size() < std::size_t(4 * pieces)) return none;
  const auto [begin, end] = window_range(t, window);
  if (end < begin + std::size_t(4 * pieces)) return none;
  const double mean = mean_of(y, begin, end);
  std::vector<double> centres, log_rms;
  const std::size_t span = (end - begin) / std::size_t(pieces);
  for (int k = 0; k < pieces; ++k) {
    const std::size_t a = begin + std::size_t(k) * span, b = a + span;
    double sum = 0;
    for (std::size_t i = a; i < b; ++i) sum += (y[i] - mean) * (y[i] - mean);
    const double rms = std::sqrt(sum / double(span));
    if (!(rms > 0)) continue;
    centres.push_back(0.5 * (t[a] + t[b - 1]));
    log_rms.push_back(std::log(rms));
  }
  if (centres.size() < 2) return none;
  const Line line = least_squares(centres, log_rms);
  RmsTrend trend{line.slope, 0};
  if (centres.size() > 2) {
    double rss = 0, sxx = 0, cm = 0;
    for (double c : centres) cm += c;
    cm /= double(centres.size());
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const double r = log_rms[i] - (line.intercept + line.slope * centres[i]);
      rss += r * r;
      sxx += (centres[i] - cm) * (centres[i] - cm);
    }
    trend.standard_error = std::sqrt(rss / double(centres.size() - 2) / sxx);
  }
  return trend;
}

double rms_growth_rate(const std::vector<double>& t, const std::vector<double>& y, FitWindow window, int pieces) {
  return rms_trend(t, y, window, pieces).slope;
}

OscillationFit fit_oscillation(const std::vector<double>& t, const std::vector<double>& y, FitWindow window) {
  if (t.size() != y.size()) throw std::invalid_argument("fit_oscillation: t and y differ in length");
  OscillationFit fit;
  if (t.size() < 8) {
    fit.problem = "fewer than 8 samples";
    return fit;
  }
  const auto [begin, end] = window_range(t, window);
  if (end < begin + 8) {
    fit.problem = "the window holds fewer than 8 samples";
    return fit;
  }
  const double mean = mean_of(y, begin, end);

  std::vector<Extremum> ex = extrema_about(t, y, begin, end, mean);
  // Extrema of zero amplitude (a signal that decayed to round-off) carry no information.
  double largest = 0;
  for (const auto& e : ex) largest = std::max(largest, std::abs(e.value));
  std::erase_if(
      ex, [&](const Extremum& e) { return !(std::abs(e.value) > 1e-300) || std::abs(e.value) < 1e-14 * largest; });
  fit.extrema = int(ex.size());
  if (ex.size() < 4) {
    fit.problem = "fewer than 4 extrema in the window: not an oscillation, or too short a record";
    return fit;
  }

  // Least squares ln|e| = c + sigma t.
  std::vector<double> times, logs;
  for (const auto& e : ex) {
    times.push_back(e.t);
    logs.push_back(std::log(std::abs(e.value)));
  }
  const Line line = least_squares(times, logs);
  fit.growth_rate = line.slope;
  const double c = line.intercept, n = double(ex.size());
  double rss = 0;
  for (const auto& e : ex) {
    const double r = std::log(std::abs(e.value)) - (c + fit.growth_rate * e.t);
    rss += r * r;
  }
  fit.fit_rms = std::sqrt(rss / n);
  // Successive extrema are half a period apart.
  fit.frequency = std::numbers::pi * (n - 1) / (ex.back().t - ex.front().t);
  fit.damping_ratio = -fit.growth_rate / std::hypot(fit.growth_rate, fit.frequency);
  fit.amplitude_start = std::exp(c + fit.growth_rate * ex.front().t);
  fit.amplitude_end = std::exp(c + fit.growth_rate * ex.back().t);
  fit.valid = true;
  return fit;
}

}  // namespace sloshwing::analysis

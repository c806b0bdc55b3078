#pragma once
// The largest Lyapunov exponent of a measured signal, by the method of Rosenstein, Collins and
// De Luca (Physica D 65, 1993): embed the signal with a delay, pair every point with its nearest
// neighbour that is not its neighbour in time, follow each pair's separation d_j(k) forward, and
// take the slope of <ln d_j(k)> against time over the region where it grows linearly. A chaotic
// response has such a region and a positive slope (nearby states part exponentially); a periodic
// or decaying one has none, and is reported so rather than given the slope of a flat curve.
#include <string>
#include <vector>

namespace sloshwing::analysis {

struct LyapunovOptions {
  int embedding_dimension = 3;
  int delay = 0;           // samples; 0: where the autocorrelation first drops below 1 - 1/e
  int min_separation = 0;  // samples between neighbours; 0: one mean period (from the mean frequency)
  int max_steps = 0;       // length of the divergence curve in samples; 0: a tenth of the record
  // The fitted region, as fractions of the rise of the divergence curve from its start to its
  // plateau: past the initial alignment of the pairs with the most unstable direction, before
  // saturation (Rosenstein et al. Fig. 2).
  double fit_from = 0.2;
  double fit_to = 0.7;
  // The verdict "no log-linear region" (non-chaotic, the paper's NC): the fitted region is
  // log-linear when a straight line through it rises by at least `min_rise` (the pairs part by a
  // factor e^min_rise along it), fits it with an rms residual of at most `linearity` times that
  // rise, and it spans at least `min_samples` samples. A periodic or quasi-periodic signal gives a
  // flat curve (its neighbours keep their distance), a decaying one a falling curve, white noise a
  // jump within a sample or two: none rises by more than a few hundredths. The Lorenz system's x
  // rises by 1.3-2 over the region with a residual of 3-5 % of that, at 10-100 samples per time
  // unit and records of 30-200 time units (tests/unit/lyapunov_test.cpp).
  double min_rise = 1.0;
  double linearity = 0.1;
  int min_samples = 10;
};

struct LyapunovEstimate {
  bool log_linear = false;            // false: no log-linear region (non-chaotic, "NC"); see `verdict`
  std::string verdict;                // why not, or the region found
  double exponent = 0;                // slope over the fitted region [1/time]; meaningful only if log_linear
  std::vector<double> divergence;     // <ln d(k)>, k = 0 .. max_steps - 1
  int fit_first = 0, fit_last = 0;    // the samples of the curve the slope was fitted over
  int delay = 0, min_separation = 0;  // as used
};

// x sampled at a constant interval dt.
LyapunovEstimate largest_lyapunov_exponent(const std::vector<double>& x, double dt, LyapunovOptions options = {});

}  // namespace sloshwing::analysis

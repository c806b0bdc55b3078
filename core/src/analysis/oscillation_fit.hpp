#pragma once
// Growth rate, frequency and damping ratio of an oscillating response y(t), from its peaks.
//
// The response of a linear(ised) aeroelastic system after the initial transient is dominated by
// its least damped mode, y ~ A exp(sigma t) cos(omega t + phi). Its extrema lie on the envelope
// A exp(sigma t) (exactly for sigma << omega, to O((sigma/omega)^2) otherwise), so a least-squares
// line through ln|extremum| against time gives sigma, and the spacing of the extrema gives omega.
// Using every extremum (maxima and minima, about the window's mean) rather than two successive
// peaks averages out noise; skipping the start of the record removes the transient of the faster
// decaying modes.
#include <string>
#include <vector>

namespace sloshwing::analysis {

struct OscillationFit {
  bool valid = false;
  std::string problem;                            // why not valid: too few extrema, not oscillating, ...
  double growth_rate = 0;                         // sigma [1/time]: > 0 grows, < 0 decays
  double frequency = 0;                           // omega [rad/time], damped
  double damping_ratio = 0;                       // zeta = -sigma / sqrt(sigma^2 + omega^2)
  double amplitude_start = 0, amplitude_end = 0;  // of the envelope at the window's ends
  int extrema = 0;                                // how many were fitted
  double fit_rms = 0;                             // rms of the residual of ln|extremum|: large means not one mode
};

struct FitWindow {
  double skip_fraction = 0.25;  // of the record's duration, skipped as transient
  double end_fraction = 1.0;    // the window ends here (a fraction of the duration)
};

// t strictly increasing, y the same length. Extrema are located with a parabola through each
// sampled extremum and its neighbours, so the estimate does not depend on the sampling phase.
OscillationFit fit_oscillation(const std::vector<double>& t, const std::vector<double>& y, FitWindow window = {});

// Growth rate of the least damped component of a response with several modes: the window is cut
// into `pieces` equal spans and a line is fitted through ln(rms) of each span against its centre.
// Where one mode dominates the result equals fit_oscillation's; where two modes of similar size
// beat (near a flutter boundary), the rms still follows the slower decaying one once the other has
// died away, where counting extrema would not. Spans must hold several periods for the rms of an
// oscillation to be smooth. Returns NaN when the signal is zero throughout.
double rms_growth_rate(const std::vector<double>& t, const std::vector<double>& y, FitWindow window = {},
                       int pieces = 8);

// The same line with the standard error of its slope (from the scatter of ln(rms) about it): how
// far an irregular amplitude lets the trend be trusted. Both NaN where rms_growth_rate is.
struct RmsTrend {
  double slope = 0, standard_error = 0;  // [1/time]
};
RmsTrend rms_trend(const std::vector<double>& t, const std::vector<double>& y, FitWindow window = {}, int pieces = 8);

}  // namespace sloshwing::analysis

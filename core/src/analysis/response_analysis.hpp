#pragma once
// What a run's response did: for each chosen history quantity, its growth rate, damping ratio,
// dominant frequencies and amplitude after the initial transient, and whether it decays, holds a
// limit cycle or grows. `sloshwing analyze` prints this; sweeps and boundary searches tabulate it.
//
// The rule (analyze_series), on the window after the skipped transient:
//   1. The spectrum's peaks (spectral_peaks.hpp); two close ones of similar size beat.
//   2. The amplitude's trend: a least-squares line through ln(rms) of equal spans of the window
//      (oscillation_fit.hpp), each span a whole number of envelope periods when the record beats,
//      so that the swing of the envelope is not taken for growth. Its change over the window,
//      L = slope x duration, decides against a threshold, the larger of bounded_log_change and
//      twice L's standard error (the scatter of an irregular amplitude): L above it grows, below
//      minus it decays, otherwise the response is bounded. A beating window shorter than three
//      envelope periods cannot be judged unless its trend exceeds the envelope's swing: undetermined.
//      Two frequencies closer than about 4 pi / window do not resolve into two peaks at all; their
//      envelope then reads as a trend, so a record must be long against the beating it may hold.
//   3. A bounded response is a limit cycle if its amplitude exceeds the amplitude it started with
//      (the largest excursion in the record's first period) by more than a factor
//      `limit_cycle_ratio`: it grew and then stopped growing, which a linear system cannot do.
//      Otherwise it is neutral. A response that settles onto a steady amplitude from a larger
//      start is neutral too: on the record alone it cannot be told from a linear system at its
//      stability boundary whose other modes have died away.
//   4. A limit cycle is beating (step 1), irregular when its cycles' amplitudes scatter (the
//      extrema's magnitudes have a coefficient of variation above `irregular_spread`), or steady.
#include "analysis/oscillation_fit.hpp"
#include "analysis/spectral_peaks.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sloshwing::analysis {

// neutral: neither decaying nor growing over the window, at the amplitude it started with (a
// linear system at its stability boundary); limit_cycle: the same, but at an amplitude it reached
// by growing from a smaller start (a nonlinearity saturates the growth).
enum class ResponseKind { decaying, neutral, limit_cycle, growing, undetermined };
const char* response_kind_name(ResponseKind k);
// What a limit cycle looks like; none for the other kinds.
enum class CycleShape { none, steady, beating, irregular };
const char* cycle_shape_name(CycleShape s);

struct QuantityResponse {
  std::string name;        // e.g. "structure/alpha"
  OscillationFit fit;      // extrema-based: frequency, damping ratio
  double rms_growth = 0;   // least damped component [1/s]
  double log_change = 0;   // rms_growth x the window's duration
  // sqrt(2) x rms about the mean over the record's last tenth, or its last envelope period when
  // that is longer: the amplitude of a limit cycle, averaged over its irregularity.
  double amplitude = 0;
  double peak = 0;             // largest |y - mean| in the window
  double start_amplitude = 0;  // largest |y - mean| in the record's first period
  double amplitude_spread = 0; // coefficient of variation of the window's extrema magnitudes
  std::vector<SpectralPeak> peaks;  // of the window, largest first
  Beating beating;
  ResponseKind kind = ResponseKind::undetermined;
  CycleShape shape = CycleShape::none;
  std::string problem;  // why undetermined
};

struct ResponseOptions {
  std::vector<std::string> quantities;  // empty: structure/alpha and structure/h, else theta and y
  FitWindow window;
  // |log change| over the window below this: the amplitude changed by less than ~10 %, so the
  // response is neither decaying nor growing at the resolution of the record (see the rule above).
  double bounded_log_change = 0.1;
  double limit_cycle_ratio = 1.5;
  double irregular_spread = 0.15;
  BeatingOptions beating;
};

struct ResponseSummary {
  std::filesystem::path file;
  double t_end = 0;
  long steps = 0;
  std::vector<QuantityResponse> quantities;
};

struct HistorySeries {
  std::vector<double> t, y;
};
// One quantity of a history.h5 against time; InputError listing the quantities if it is not there.
HistorySeries read_history_series(const std::filesystem::path& file, const std::string& quantity);

// Reads a history.h5 written by `sloshwing run`. A missing quantity is an InputError listing the
// quantities the file has.
ResponseSummary analyze_history(const std::filesystem::path& file, const ResponseOptions& options);

// Classification of one series (t, y) on its own, for tests and other callers.
QuantityResponse analyze_series(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                                const ResponseOptions& options);

}  // namespace sloshwing::analysis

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
//   3. The trend of each half of the window (ln(rms) over four spans each): a record whose amplitude
//      changed over the first half and holds still over the second (its change there within
//      bounded_log_change, and at most a `settle_ratio`-th of the first half's) has settled. One
//      that settled late is found on shorter stretches at the window's end, down to a third of it
//      (`min_settled_fraction`), each against the part of the window before it and each allowed
//      only its share of bounded_log_change (the halves' resolution of rate) and at least
//      `min_settled_periods` long. A
//      growing record that settled is a limit cycle reached from below; a decaying one that settled
//      onto an amplitude above `zero_fraction` of its largest excursion is a limit cycle reached from
//      above: it decays onto a non-zero amplitude, not to zero. (Beating records are judged on the
//      whole window only: their halves would split envelope periods.)
//   4. A bounded response is a limit cycle if its amplitude exceeds the amplitude it started with
//      (the largest excursion in the record's first period) by more than a factor
//      `limit_cycle_ratio`: it grew and then stopped growing, which a linear system cannot do; or if
//      its start exceeds its amplitude by that factor while the amplitude stays above zero_fraction
//      of the record's largest excursion: it settled from above. Otherwise it is neutral.
//   5. A limit cycle is beating (step 1), irregular when its cycles' amplitudes scatter (the
//      extrema's magnitudes have a coefficient of variation above `irregular_spread`), or steady.
//   6. A run that stopped before its end (the history's stop record: a plugin's limit, a flow
//      that diverged) is `stopped`, whatever its trend; the trend up to the stop is kept in
//      `before_stop`, and `last_amplitude` is its largest excursion over the last reference period.
// Two records of one scene from a small and a large start decide together what one record cannot:
// attractor.hpp.
#include "analysis/oscillation_fit.hpp"
#include "analysis/spectral_peaks.hpp"
#include "io/history_file.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing::analysis {

// neutral: neither decaying nor growing over the window, at the amplitude it started with (a
// linear system at its stability boundary); limit_cycle: bounded at an amplitude it reached by
// growing from a smaller start or by settling from a larger one (a nonlinearity holds it there);
// stopped: the run ended before its last step (see rule 6).
enum class ResponseKind { decaying, neutral, limit_cycle, growing, undetermined, stopped };
const char* response_kind_name(ResponseKind k);
// How a limit cycle was reached; none for the other kinds.
enum class Approach { none, from_below, from_above };
const char* approach_name(Approach a);
// What a limit cycle looks like; none for the other kinds.
enum class CycleShape { none, steady, beating, irregular };
const char* cycle_shape_name(CycleShape s);

struct QuantityResponse {
  std::string name;       // e.g. "structure/alpha"
  OscillationFit fit;     // extrema-based: frequency, damping ratio
  double rms_growth = 0;  // least damped component [1/s]
  double log_change = 0;  // rms_growth x the window's duration
  // sqrt(2) x rms about the mean over the record's last tenth, or its last envelope period when
  // that is longer: the amplitude of a limit cycle, averaged over its irregularity.
  double amplitude = 0;
  double peak = 0;                  // largest |y - mean| in the window
  double start_amplitude = 0;       // largest |y - mean| in the record's first period
  double amplitude_spread = 0;      // coefficient of variation of the window's extrema magnitudes
  std::vector<SpectralPeak> peaks;  // of the window, largest first
  Beating beating;
  // Rule 3: the changes before and over the stretch that held still (the window's halves when none
  // did), and where that stretch began (NaN: the record did not settle).
  double early_log_change = NAN, late_log_change = NAN;
  double settled_from = NAN;
  ResponseKind kind = ResponseKind::undetermined;
  Approach approach = Approach::none;
  CycleShape shape = CycleShape::none;
  std::string problem;  // why undetermined
  // A stopped run (rule 6): the kind its record had up to the stop, and its largest excursion over
  // the last reference period (or the last tenth of the record when there is no period).
  ResponseKind before_stop = ResponseKind::undetermined;
  double last_amplitude = 0;
};

struct ResponseOptions {
  std::vector<std::string> quantities;  // empty: structure/alpha and structure/h, else theta and y
  FitWindow window;
  // |log change| over the window below this: the amplitude changed by less than ~10 %, so the
  // response is neither decaying nor growing at the resolution of the record (see the rule above).
  double bounded_log_change = 0.1;
  double limit_cycle_ratio = 1.5;
  // Rule 3: the second half's change at most this fraction of the first half's; an amplitude below
  // zero_fraction of the largest excursion is zero.
  double settle_ratio = 3;
  // Rule 3: the shortest stretch at the window's end that can show a record settled, as a fraction of
  // the window. A constant rate never passes with a stretch of a third or more: the part before it
  // would change at most twice as much, not settle_ratio times.
  double min_settled_fraction = 1.0 / 3;
  // ... and at least this many periods of the dominant frequency: a short record (a 10-period
  // flutter run whose decay slows as a faster mode dies out) is judged on its halves alone.
  double min_settled_periods = 8;
  double zero_fraction = 0.02;
  double irregular_spread = 0.15;
  BeatingOptions beating;
  // analyze_history only: judge the record's first `until_periods` reference periods alone, as if
  // the run had ended there, so that a record which grows from rest and later settles or swings
  // can be asked how it grew. The skip and the window are fractions of that part. Infinite: the
  // whole record.
  double until_periods = INFINITY;
};

struct ResponseSummary {
  std::filesystem::path file;
  double t_end = 0;
  long steps = 0;
  double reference_period = NAN;       // [s], NaN when the history has none
  bool cut = false;                    // only the first until_periods were judged: t_end and steps are theirs
  std::optional<io::StopRecord> stop;  // the run stopped before its end (never in a cut record)
  std::vector<QuantityResponse> quantities;
};

// Rule 6 on one analysed quantity of a stopped run; `period` the reference period (NaN: none).
void mark_stopped(QuantityResponse& q, const std::vector<double>& t, const std::vector<double>& y, double period);

// "stopped at 12.3 deg after 36.2 periods (structure: the section left ...)": a stopped run's one
// line, angles in degrees when the quantity is one (alpha, theta), periods when the history has one.
std::string describe_stop(const QuantityResponse& q, const ResponseSummary& s);

struct HistorySeries {
  std::vector<double> t, y;
};
// One quantity of a history.h5 against time; InputError listing the quantities if it is not there.
HistorySeries read_history_series(const std::filesystem::path& file, const std::string& quantity);

// Reads a history.h5 written by `sloshwing run`. A missing quantity is an InputError listing the
// quantities the file has; options.until_periods on a history without a reference period, or one
// that leaves fewer than three rows, is an InputError too.
ResponseSummary analyze_history(const std::filesystem::path& file, const ResponseOptions& options);

// Classification of one series (t, y) on its own, for tests and other callers.
QuantityResponse analyze_series(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                                const ResponseOptions& options);

}  // namespace sloshwing::analysis

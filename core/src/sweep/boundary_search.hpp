#pragma once
// The flutter boundaries by time marching, the paper's method, at each Mach number:
//   - the onset, where the response stops decaying: the growth rate of the least damped
//     component of the pitch response (analysis::rms_growth_rate) is a smooth function of the
//     speed index that crosses zero there; or, with fuel, where the response turns into a limit
//     cycle;
//   - the end of the limit-cycle band, where a bounded response turns into unbounded growth.
// Without fuel the two coincide (a hard crossing); with fuel there can be a band of limit cycles
// between them (a soft crossing). Each run is classified by analysis::analyze_series (its rule is
// in response_analysis.hpp). A coarse scan brackets both; the onset's bracket is narrowed by regula
// falsi on the growth rate (Illinois variant, so it never stalls on one side) while both its ends
// are runs on the smooth growth curve, and by bisection once one end is a limit cycle (whose
// growth rate is zero by definition and carries no distance); the band's end by bisection on
// "growing or not". A run stopped before its end counts as beyond the band, and a boundary whose
// final bracket ends on one says so (rests_on_stopped). Both stop when the bracket is narrower
// than the tolerance. A band narrower than the onset's final bracket is not seen: the crossing is
// then reported as hard.
#include "analysis/response_analysis.hpp"
#include "sweep/sweep_runner.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace sloshwing::sweep {

struct BoundaryOptions {
  std::string speed_key = "structure.speed_index";
  std::string mach_key = "reference.mach";
  std::vector<double> machs;             // empty: the case's own Mach number only
  double speed_low = 0, speed_high = 0;  // the search interval
  int scan_points = 5;                   // coarse scan to bracket the crossings
  double tolerance = 1e-3;               // relative width of the final brackets
  int max_evaluations = 30;              // per Mach number, both boundaries together
  std::string quantity = "structure/alpha";
  // "table.key=value", e.g. structure.initial_alpha_rate=0.06: every run that is bounded or grows
  // slowly (its log change over the window below slow_growth_log_change) is run again from this
  // start, and the two are classified together (analysis/attractor.hpp). Empty: one start.
  std::string high_start;
  double slow_growth_log_change = 0.3;
};

// What one run at one speed did.
struct RunVerdict {
  double speed = 0;
  analysis::ResponseKind kind = analysis::ResponseKind::undetermined;
  analysis::CycleShape shape = analysis::CycleShape::none;
  double growth = 0;           // [1/s]
  double frequency = 0;        // [rad/s]
  double amplitude = 0;        // at the end of the record
  double peak = 0;             // largest excursion after the transient
  double envelope_period = 0;  // when beating, else 0
  std::string problem;         // why undetermined; for a stopped run, where and why it stopped
  double log_change = 0;       // the growth over the record's window (growth x its duration)
  // With a high start: the verdict of both starts ("limit-cycle", "bistable", ...; empty when the
  // run needed no second start) and the limit cycle's amplitude band (NaN when none).
  std::string both_starts;
  double band_low = NAN, band_high = NAN;
};

struct BoundaryPoint {
  double mach = 0;                // NaN when the case's own
  bool found = false;             // the onset was bracketed (and narrowed, unless `problem` says not)
  std::string problem;            // when not found: no crossing in the interval, ...; when found: a
                                  // bracket left wider than the tolerance, and why
  double speed = 0;               // onset [speed index]
  bool soft = false;              // limit cycles were seen above the onset
  double band_end = 0;            // where growth begins; = speed for a hard crossing; NaN if the
                                  // limit cycles reach the top of the interval
  double frequency = 0;           // of the response nearest the onset [rad/s]
  bool rests_on_stopped = false;  // an end of the onset's or the band's final bracket is a stopped run
  int evaluations = 0;
  std::vector<RunVerdict> runs;  // in evaluation order
};

using RunAt = std::function<RunVerdict(double speed)>;

// Both boundaries of run(speed) in [low, high] (pure: used by find_boundary and tested alone).
BoundaryPoint search_boundaries(const RunAt& run, const BoundaryOptions& options);

// The verdict of one finished run from its history.h5.
RunVerdict verdict_of_run(double speed, const std::filesystem::path& history, const std::string& quantity);
// The verdict of a run from two starts: the small start's, replaced where both starts decide more
// (limit_cycle or bistable: a limit cycle, with its band; decaying, growing, stopped as both say;
// not decided: the small start's kind, with what would decide it in `problem`).
RunVerdict verdict_of_two_starts(double speed, const std::filesystem::path& small_history,
                                 const std::filesystem::path& high_history, const std::string& quantity);
// A run's verdict in one line, for the search's progress: its kind, the amplitude of a limit
// cycle, the growth rate, both starts' verdict and any problem.
std::string describe_verdict(const RunVerdict& r);
// Whether a run's verdict needs the high start: bounded, or growing slowly.
bool needs_high_start(const RunVerdict& r, const BoundaryOptions& options);

// Runs the search with real runs: points go to out_dir/mach_<M>/speed_<V>/ and are reused when a
// search is repeated (resumable like a sweep).
std::vector<BoundaryPoint> find_boundary(const SweepOptions& run, const BoundaryOptions& options);

}  // namespace sloshwing::sweep

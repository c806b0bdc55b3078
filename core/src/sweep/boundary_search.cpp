#include "sweep/boundary_search.hpp"

#include "analysis/attractor.hpp"
#include "run/wall_clock.hpp"
#include "sweep/sweep_grid.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace sloshwing::sweep {
namespace fs = std::filesystem;
using analysis::ResponseKind;

namespace {
// "speed_1.25": built by appending, since GCC 12 warns falsely (-Wrestrict) on "literal" + string.
std::string labelled(const char* prefix, double value) { return std::string(prefix).append(format_value(value)); }

bool is_limit_cycle(const RunVerdict& r) { return r.kind == ResponseKind::limit_cycle; }
// A run stopped before its end (a plugin's limit, a flow that diverged) left the small amplitudes
// it started from: it is past the onset and beyond the band, and the boundary says when it rests
// on one. Its growth rate up to the stop still places it on the growth curve where it is one of a
// run past the onset (zero or above); without one (a record too short to have a trend), or with a
// negative one (a trend the stop cut short), it carries no distance to the crossing.
bool is_stopped(const RunVerdict& r) { return r.kind == ResponseKind::stopped; }
bool unbounded(const RunVerdict& r) { return r.kind == ResponseKind::growing || is_stopped(r); }
// Ends of a bracket that carry no distance to the crossing: bisect rather than interpolate.
bool off_the_growth_curve(const RunVerdict& r) { return is_limit_cycle(r) || (is_stopped(r) && !(r.growth >= 0)); }
bool usable(const RunVerdict& r) {
  return is_stopped(r) || (r.kind != ResponseKind::undetermined && std::isfinite(r.growth));
}
// Past the onset: a limit cycle, a stopped run, or a point of the smooth growth curve at or above zero.
bool past_onset(const RunVerdict& r) { return is_stopped(r) || off_the_growth_curve(r) || r.growth >= 0; }
// Why a run carries no verdict for the search, in its own words.
std::string not_judged(const RunVerdict& r) {
  return labelled("the run at speed ", r.speed) + " could not be judged: " + r.problem;
}
bool narrow(double lo, double hi, double tolerance) { return hi - lo <= tolerance * std::abs(hi); }

// Zero of the line through (lo, g_lo) and (hi, g_hi).
double false_position(double lo, double g_lo, double hi, double g_hi) {
  return (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
}

}  // namespace

BoundaryPoint search_boundaries(const RunAt& run, const BoundaryOptions& o) {
  BoundaryPoint b;
  b.mach = NAN;
  b.band_end = NAN;
  auto evaluate = [&](double v) {
    RunVerdict r = run(v);
    r.speed = v;
    ++b.evaluations;
    b.runs.push_back(r);
    return r;
  };
  auto budget_left = [&] { return b.evaluations < o.max_evaluations; };

  // Coarse scan: the onset's bracket (the last decaying run before the first past the onset),
  // then on until the first growing run, which bounds the band of limit cycles from above.
  const int n = std::max(2, o.scan_points);
  std::optional<RunVerdict> lo, hi;
  for (int i = 0; i < n && budget_left(); ++i) {
    const double v = o.speed_low + (o.speed_high - o.speed_low) * double(i) / double(n - 1);
    const RunVerdict r = evaluate(v);
    if (!usable(r)) continue;
    if (!hi) {
      if (!past_onset(r)) {
        lo = r;
        continue;
      }
      if (!lo) {
        b.problem = labelled("the response does not decay even at the lower end of the interval, speed ", v);
        return b;
      }
      hi = r;
    }
    if (unbounded(r)) break;
  }
  if (!lo || !hi) {
    b.problem = "no crossing from decaying between the interval's ends";
    for (const auto& r : b.runs)
      if (!usable(r)) {
        b.problem += "; " + not_judged(r);
        break;
      }
    return b;
  }

  // The onset: regula falsi while both ends lie on the growth curve, bisection once the upper end
  // is a limit cycle. Illinois: an end kept twice in a row has its value halved.
  double g_lo = lo->growth, g_hi = hi->growth;
  int side = 0;
  std::string unjudged;  // why a bracket's narrowing stopped at a run that could not be judged
  while (budget_left() && !narrow(lo->speed, hi->speed, o.tolerance)) {
    const bool falsi = !off_the_growth_curve(*hi);
    const double v = falsi ? false_position(lo->speed, g_lo, hi->speed, g_hi) : 0.5 * (lo->speed + hi->speed);
    const RunVerdict r = evaluate(v);
    if (!usable(r)) {
      unjudged = not_judged(r);
      break;
    }
    if (past_onset(r)) {
      hi = r;
      g_hi = r.growth;
      if (side == 1) g_lo /= 2;
      side = 1;
    } else {
      lo = r;
      g_lo = r.growth;
      if (side == -1) g_hi /= 2;
      side = -1;
    }
  }
  b.found = true;
  b.speed = off_the_growth_curve(*hi) ? 0.5 * (lo->speed + hi->speed)
                                      : false_position(lo->speed, lo->growth, hi->speed, hi->growth);
  // A bracket left wider than the tolerance says so: its estimate is no better than the bracket.
  auto not_narrowed = [&](const char* what, double low, double high) {
    if (narrow(low, high, o.tolerance)) return;
    const std::string why = unjudged.empty() ? std::string("the runs allowed were used up") : unjudged;
    b.problem += (b.problem.empty() ? "" : "; ") + std::string(what) + labelled(" lies between speed ", low) +
                 labelled(" and ", high) + ", not narrowed to the tolerance: " + why;
  };
  not_narrowed("the onset", lo->speed, hi->speed);
  b.frequency =
      off_the_growth_curve(*hi) || std::abs(hi->growth) < std::abs(lo->growth) ? hi->frequency : lo->frequency;
  if (is_stopped(*hi)) b.rests_on_stopped = true;

  // The band's end: between the highest limit cycle below the lowest growing run and that run.
  double lowest_growing = INFINITY;
  for (const auto& r : b.runs)
    if (unbounded(r)) lowest_growing = std::min(lowest_growing, r.speed);
  double highest_cycle = -INFINITY;
  for (const auto& r : b.runs)
    if (is_limit_cycle(r) && r.speed < lowest_growing) highest_cycle = std::max(highest_cycle, r.speed);
  if (!std::isfinite(highest_cycle)) {
    b.band_end = b.speed;  // no limit cycles: a hard crossing
    return b;
  }
  b.soft = true;
  if (!std::isfinite(lowest_growing)) {
    b.problem = labelled("limit cycles up to the top of the interval, speed ", o.speed_high);
    return b;
  }
  double bounded = highest_cycle, growing = lowest_growing;
  unjudged.clear();
  while (budget_left() && !narrow(bounded, growing, o.tolerance)) {
    const double v = 0.5 * (bounded + growing);
    const RunVerdict r = evaluate(v);
    if (!usable(r)) {
      unjudged = not_judged(r);
      break;
    }
    (unbounded(r) ? growing : bounded) = v;
  }
  not_narrowed("the band's end", bounded, growing);
  b.band_end = 0.5 * (bounded + growing);
  for (const auto& r : b.runs)
    if (is_stopped(r) && r.speed == growing) b.rests_on_stopped = true;
  return b;
}

namespace {

struct JudgedRun {
  RunVerdict verdict;
  analysis::QuantityResponse response;
  double period = NAN;
};

JudgedRun judge(double speed, const fs::path& history, const std::string& quantity) {
  analysis::ResponseOptions options;
  options.quantities = {quantity};
  const auto summary = analysis::analyze_history(history, options);
  const auto& q = summary.quantities.front();
  JudgedRun j;
  j.response = q;
  j.period = summary.reference_period;
  RunVerdict& r = j.verdict;
  r.speed = speed;
  r.kind = q.kind;
  r.shape = q.shape;
  r.growth = q.rms_growth;
  r.log_change = q.log_change;
  r.frequency = q.peaks.empty() ? q.fit.frequency : q.peaks.front().frequency;
  r.amplitude = q.amplitude;
  r.peak = q.peak;
  r.envelope_period = q.beating.beating ? q.beating.envelope_period : 0;
  r.problem = q.kind == ResponseKind::stopped ? analysis::describe_stop(q, summary) : q.problem;
  return j;
}

}  // namespace

RunVerdict verdict_of_run(double speed, const fs::path& history, const std::string& quantity) {
  return judge(speed, history, quantity).verdict;
}

RunVerdict verdict_of_two_starts(double speed, const fs::path& small_history, const fs::path& high_history,
                                 const std::string& quantity) {
  using analysis::AttractorKind;
  const JudgedRun small = judge(speed, small_history, quantity), high = judge(speed, high_history, quantity);
  const auto both = analysis::classify_attractor(small.response, high.response, small.period);
  RunVerdict r = small.verdict;
  r.both_starts = analysis::attractor_kind_name(both.kind);
  switch (both.kind) {
    case AttractorKind::limit_cycle:
    case AttractorKind::bistable:
      if (r.kind != ResponseKind::decaying) r.kind = ResponseKind::limit_cycle;
      r.band_low = both.band_low;
      r.band_high = both.band_high;
      if (!both.note.empty()) r.problem = both.note;
      break;
    case AttractorKind::decaying: r.kind = ResponseKind::decaying; break;
    case AttractorKind::growing: r.kind = ResponseKind::growing; break;
    case AttractorKind::stopped: r.kind = ResponseKind::stopped; break;
    case AttractorKind::not_decided: r.problem = "not decided from both starts: " + both.to_decide; break;
  }
  return r;
}

std::string describe_verdict(const RunVerdict& r) {
  // Three digits: a line to read (the tables keep every digit).
  auto brief = [](double v) { return fmt::format("{:.3g}", v); };
  std::string text = analysis::response_kind_name(r.kind);
  if (r.kind == ResponseKind::limit_cycle) text += ", amplitude " + brief(r.amplitude);
  if (std::isfinite(r.growth)) text += ", growth " + brief(r.growth) + " /s";
  if (!r.both_starts.empty()) text += "; both starts: " + r.both_starts;
  if (!r.problem.empty()) text += "; " + r.problem;
  return text;
}

bool needs_high_start(const RunVerdict& r, const BoundaryOptions& o) {
  if (o.high_start.empty()) return false;
  return r.kind == ResponseKind::neutral || r.kind == ResponseKind::limit_cycle ||
         (r.kind == ResponseKind::growing && r.log_change < o.slow_growth_log_change);
}

std::vector<BoundaryPoint> find_boundary(const SweepOptions& run, const BoundaryOptions& o) {
  std::vector<double> machs = o.machs;
  if (machs.empty()) machs.push_back(NAN);
  std::vector<BoundaryPoint> out;
  for (double mach : machs) {
    const fs::path mach_dir = run.out_dir / (std::isnan(mach) ? std::string("case_mach") : labelled("mach_", mach));
    const std::string where = std::isnan(mach) ? std::string() : "Mach " + format_value(mach) + ", ";
    int runs_made = 0;
    auto run_once = [&](double speed) {
      SweepPoint p;
      if (!std::isnan(mach)) p.assignments.emplace_back(o.mach_key, format_value(mach));
      p.assignments.emplace_back(o.speed_key, format_value(speed));
      const fs::path dir = mach_dir / labelled("speed_", speed);
      const int code = run_point_in(run, p, dir);
      if (!(code == 0 || code == 3)) {
        RunVerdict failed;
        failed.problem =
            "the run ended with exit code " + std::to_string(code) + "; see " + (dir / "console.log").string();
        failed.growth = NAN;
        return failed;
      }
      const RunVerdict small = verdict_of_run(speed, dir / "history.h5", o.quantity);
      if (!needs_high_start(small, o)) return small;
      SweepPoint high = p;
      const auto eq = o.high_start.find('=');
      high.assignments.emplace_back(o.high_start.substr(0, eq), o.high_start.substr(eq + 1));
      const fs::path high_dir = mach_dir / (labelled("speed_", speed) + "_high");
      const int high_code = run_point_in(run, high, high_dir);
      if (!(high_code == 0 || high_code == 3)) {
        RunVerdict failed = small;
        failed.problem = "the high start ended with exit code " + std::to_string(high_code) + "; see " +
                         (high_dir / "console.log").string();
        return failed;
      }
      return verdict_of_two_starts(speed, dir / "history.h5", high_dir / "history.h5", o.quantity);
    };
    // One line a run as it ends, so that a search of hours shows where it is (its tables are
    // written at the end); a run found finished by an earlier search takes no time.
    auto run_at = [&](double speed) {
      const auto started = std::chrono::steady_clock::now();
      const RunVerdict r = run_once(speed);
      spdlog::info("{}run {} of at most {}: {} = {}: {} ({:.1f} min)", where, ++runs_made, o.max_evaluations,
                   o.speed_key, format_value(speed), describe_verdict(r), seconds_since(started) / 60);
      return r;
    };
    BoundaryPoint b = search_boundaries(run_at, o);
    b.mach = mach;
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace sloshwing::sweep

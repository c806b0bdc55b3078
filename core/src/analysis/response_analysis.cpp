#include "analysis/response_analysis.hpp"

#include "io/hdf5_handle.hpp"

#include <sloshwing/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace sloshwing::analysis {
namespace {

// Motion columns of /history/motion, as docs/output.md documents them.
const std::vector<std::string> motion_columns{"x", "y", "theta", "vx", "vy", "omega", "ax", "ay", "alpha"};

std::vector<std::string> available_quantities(hid_t history) {
  std::vector<std::string> names = motion_columns;
  if (io::link_exists(history, "scalars")) {
    io::Handle scalars = io::open_group(history, "scalars");
    for (const auto& role : io::child_names(scalars.get())) {
      io::Handle g = io::open_group(scalars.get(), role);
      for (const auto& n : io::child_names(g.get())) names.push_back(role + "/" + n);
    }
  }
  return names;
}

std::vector<double> read_quantity(hid_t history, const std::string& name, const std::filesystem::path& file) {
  for (std::size_t c = 0; c < motion_columns.size(); ++c)
    if (motion_columns[c] == name) return io::read_column(history, "motion", c);
  const auto slash = name.find('/');
  if (slash != std::string::npos && io::link_exists(history, "scalars")) {
    io::Handle scalars = io::open_group(history, "scalars");
    const std::string role = name.substr(0, slash), scalar = name.substr(slash + 1);
    if (io::link_exists(scalars.get(), role)) {
      io::Handle g = io::open_group(scalars.get(), role);
      if (io::link_exists(g.get(), scalar)) return io::read_doubles(g.get(), scalar);
    }
  }
  std::string known;
  for (const auto& n : available_quantities(history)) known += (known.empty() ? "" : ", ") + n;
  throw InputError(SourceLocation{file.string(), 0}, name, "no such quantity in the history; it has: " + known);
}

}  // namespace

const char* response_kind_name(ResponseKind k) {
  switch (k) {
    case ResponseKind::decaying: return "decaying";
    case ResponseKind::neutral: return "neutral";
    case ResponseKind::limit_cycle: return "limit-cycle";
    case ResponseKind::growing: return "growing";
    case ResponseKind::undetermined: return "undetermined";
    case ResponseKind::stopped: return "stopped";
  }
  return "?";
}

const char* approach_name(Approach a) {
  switch (a) {
    case Approach::none: return "-";
    case Approach::from_below: return "from below";
    case Approach::from_above: return "from above";
  }
  return "?";
}

const char* cycle_shape_name(CycleShape s) {
  switch (s) {
    case CycleShape::none: return "-";
    case CycleShape::steady: return "steady";
    case CycleShape::beating: return "beating";
    case CycleShape::irregular: return "irregular";
  }
  return "?";
}

namespace {

struct Range {
  std::size_t begin, end;
};

Range samples_after(const std::vector<double>& t, double from) {
  return {std::size_t(std::lower_bound(t.begin(), t.end(), from) - t.begin()), t.size()};
}

double mean_over(const std::vector<double>& y, Range r) {
  double m = 0;
  for (std::size_t i = r.begin; i < r.end; ++i) m += y[i];
  return m / double(r.end - r.begin);
}

double largest_excursion(const std::vector<double>& y, Range r, double about) {
  double e = 0;
  for (std::size_t i = r.begin; i < r.end; ++i) e = std::max(e, std::abs(y[i] - about));
  return e;
}

// Coefficient of variation of the magnitudes of the local extrema of y - about in r.
double extrema_spread(const std::vector<double>& y, Range r, double about) {
  std::vector<double> m;
  for (std::size_t i = r.begin + 1; i + 1 < r.end; ++i) {
    const double a = y[i - 1] - about, b = y[i] - about, c = y[i + 1] - about;
    if ((b > a && b >= c && b > 0) || (b < a && b <= c && b < 0)) m.push_back(std::abs(b));
  }
  if (m.size() < 4) return 0;
  double mean = 0, sq = 0;
  for (double v : m) mean += v;
  mean /= double(m.size());
  for (double v : m) sq += (v - mean) * (v - mean);
  return mean > 0 ? std::sqrt(sq / double(m.size())) / mean : 0;
}

// A record too short for spans of rms (a run that blew up within a few steps): the largest
// excursion of its last third against that of its first.
double short_record_growth(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t third = t.size() / 3;
  double first = 0, last = 0;
  for (std::size_t i = 0; i < third; ++i) first = std::max(first, std::abs(y[i] - y.front()));
  for (std::size_t i = t.size() - third; i < t.size(); ++i) last = std::max(last, std::abs(y[i] - y.front()));
  return first > 0 && last > 0 ? std::log(last / first) / (t[t.size() - third] - t[third - 1]) : NAN;
}

}  // namespace

QuantityResponse analyze_series(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                                const ResponseOptions& options) {
  QuantityResponse r;
  r.name = name;
  if (t.size() != y.size()) throw std::invalid_argument("analyze_series: t and y differ in length");
  if (t.size() < 6) {
    r.rms_growth = NAN;  // no trend: a search must not take it for a point of the growth curve
    r.problem = "fewer than 6 samples";
    return r;
  }
  r.fit = fit_oscillation(t, y, options.window);
  const double duration = t.back() - t.front();
  const double window_from = t.front() + options.window.skip_fraction * duration;
  const double window_to = t.front() + options.window.end_fraction * duration;
  const double window = window_to - window_from;
  const Range in_window{samples_after(t, window_from).begin,
                        std::size_t(std::upper_bound(t.begin(), t.end(), window_to) - t.begin())};

  // 1. Spectrum of the window.
  if (in_window.end > in_window.begin + 8) {
    const std::vector<double> tw(t.begin() + long(in_window.begin), t.begin() + long(in_window.end));
    const std::vector<double> yw(y.begin() + long(in_window.begin), y.begin() + long(in_window.end));
    r.peaks = dominant_frequencies(tw, yw);
    r.beating = detect_beating(r.peaks, options.beating);
  }
  const double mean = in_window.end > in_window.begin ? mean_over(y, in_window) : y.back();
  r.peak = largest_excursion(y, in_window, mean);
  r.amplitude_spread = extrema_spread(y, in_window, mean);

  // Amplitude at the end: over the last tenth of the record, or its last envelope period.
  const double tail = std::max(0.1 * duration, r.beating.beating ? r.beating.envelope_period : 0.0);
  const Range end_range = samples_after(t, t.back() - std::min(tail, duration));
  {
    const double m = mean_over(y, end_range);
    double sq = 0;
    for (std::size_t i = end_range.begin; i < end_range.end; ++i) sq += (y[i] - m) * (y[i] - m);
    r.amplitude = std::sqrt(2 * sq / double(end_range.end - end_range.begin));
  }
  // Amplitude at the start: the record's first period (of its dominant frequency).
  const double first_period = r.peaks.empty() ? 0.05 * duration : 2 * std::numbers::pi / r.peaks.front().frequency;
  const Range start_range{0, samples_after(t, t.front() + std::min(first_period, duration)).begin};
  r.start_amplitude = largest_excursion(y, {0, std::max<std::size_t>(2, start_range.end)}, mean);

  // 2. The trend, over spans of whole envelope periods when the record beats (the window is cut
  // short to a whole number of them; three spans at least, so that the trend has a standard
  // error). A window of fewer than three envelope periods is cut into the usual spans; their trend
  // is then believed only where it exceeds the envelope's own swing, ln((a1 + a2) / (a1 - a2)).
  int pieces = 8;
  FitWindow trend_window = options.window;
  double believable = options.bounded_log_change;
  if (r.beating.beating) {
    const int whole = int(window / r.beating.envelope_period);
    if (whole >= 3) {
      pieces = std::min(whole, 8);
      const double used = pieces * (whole / pieces) * r.beating.envelope_period;
      trend_window.end_fraction = options.window.skip_fraction + used / duration;
    } else {
      const double a1 = r.beating.first.amplitude, a2 = r.beating.second.amplitude;
      believable = std::max(believable, a2 < a1 ? std::log((a1 + a2) / (a1 - a2)) : INFINITY);
    }
  }
  const RmsTrend trend = rms_trend(t, y, trend_window, pieces);
  r.rms_growth = std::isnan(trend.slope) ? short_record_growth(t, y) : trend.slope;
  if (std::isnan(r.rms_growth)) {
    r.problem = "no amplitude trend: the record is constant or too short";
    return r;
  }
  r.log_change = r.rms_growth * window;
  if (std::abs(r.log_change) <= believable && believable > options.bounded_log_change) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the record beats with an envelope period of %.4g and its window (%.4g) holds fewer than three: "
                  "run longer",
                  r.beating.envelope_period, window);
    r.problem = text;
    return r;
  }
  // A trend within twice its standard error of zero is not told from the scatter of an irregular
  // amplitude.
  const double threshold = std::max(options.bounded_log_change,
                                    std::isfinite(trend.standard_error) ? 2 * trend.standard_error * window : 0.0);
  // 3. Has the amplitude settled? The window's second half first, then shorter stretches at its end
  // down to min_settled_fraction of it: the longest that holds still, against a change of at least
  // settle_ratio times as much over the part of the window before it.
  bool settled = false;
  if (!r.beating.beating) {
    const double from = trend_window.skip_fraction, to = trend_window.end_fraction;
    constexpr int kSplits = 24;  // candidate stretches: whole 24ths of the window
    const int shortest = int(std::ceil(options.min_settled_fraction * kSplits - 1e-9));
    // A stretch shorter than the halves must also hold min_settled_periods of the response, or
    // its four spans of rms would be fractions of a cycle.
    const double period = r.peaks.empty() ? INFINITY : 2 * std::numbers::pi / r.peaks.front().frequency;
    for (int k = kSplits / 2; k >= std::max(shortest, 1) && !settled; --k) {
      const double split = to - (to - from) * double(k) / kSplits;
      if (k < kSplits / 2 && (to - split) * duration < options.min_settled_periods * period) break;
      const RmsTrend early = rms_trend(t, y, FitWindow{from, split}, 4);
      const RmsTrend late = rms_trend(t, y, FitWindow{split, to}, 4);
      const double early_change = early.slope * (split - from) * duration;
      const double late_change = late.slope * (to - split) * duration;
      // Holding still is judged at the halves' resolution of rate: a shorter stretch may change
      // only its share of bounded_log_change, or a slow steady decay or growth after a fast
      // transient would pass over a short enough end.
      const double still = options.bounded_log_change * double(k) / (kSplits / 2);
      settled =
          std::abs(late_change) <= still && options.settle_ratio * std::abs(late_change) <= std::abs(early_change);
      if (k == kSplits / 2 || settled) {
        r.early_log_change = early_change;
        r.late_log_change = late_change;
      }
      if (settled) r.settled_from = t.front() + split * duration;
    }
  }
  const double largest = largest_excursion(y, {0, t.size()}, mean);
  const bool above_zero = r.amplitude > options.zero_fraction * largest;
  if (r.log_change > threshold) {
    r.kind = settled ? ResponseKind::limit_cycle : ResponseKind::growing;
    if (settled) r.approach = Approach::from_below;
  } else if (r.log_change < -threshold) {
    r.kind = settled && above_zero ? ResponseKind::limit_cycle : ResponseKind::decaying;
    if (r.kind == ResponseKind::limit_cycle) r.approach = Approach::from_above;
  } else {
    // 4. Bounded: a limit cycle if it grew to its amplitude or settled onto it from above.
    const double ratio = r.start_amplitude > 0 ? r.amplitude / r.start_amplitude : INFINITY;
    r.approach = ratio > options.limit_cycle_ratio                     ? Approach::from_below
                 : ratio * options.limit_cycle_ratio < 1 && above_zero ? Approach::from_above
                                                                       : Approach::none;
    r.kind = r.approach == Approach::none ? ResponseKind::neutral : ResponseKind::limit_cycle;
  }
  // 5. Its shape.
  if (r.kind == ResponseKind::limit_cycle)
    r.shape = r.beating.beating                               ? CycleShape::beating
              : r.amplitude_spread > options.irregular_spread ? CycleShape::irregular
                                                              : CycleShape::steady;
  return r;
}

void mark_stopped(QuantityResponse& q, const std::vector<double>& t, const std::vector<double>& y, double period) {
  q.before_stop = q.kind;
  q.kind = ResponseKind::stopped;
  q.shape = CycleShape::none;
  q.approach = Approach::none;
  if (t.empty()) return;
  const double span = std::isfinite(period) && period > 0 ? period : 0.1 * (t.back() - t.front());
  const Range last = samples_after(t, t.back() - span);
  const double about = mean_over(y, {0, t.size()});
  q.last_amplitude = largest_excursion(y, last, about);
}

std::string describe_stop(const QuantityResponse& q, const ResponseSummary& s) {
  if (!s.stop) return "";
  const bool angle = q.name.find("alpha") != std::string::npos || q.name == "theta";
  char text[160];
  const double when = s.t_end;
  if (angle)
    std::snprintf(text, sizeof text, "stopped at %.3g deg", q.last_amplitude * 180 / std::numbers::pi);
  else
    std::snprintf(text, sizeof text, "stopped at %.4g", q.last_amplitude);
  std::string out = text;
  if (std::isfinite(s.reference_period) && s.reference_period > 0)
    std::snprintf(text, sizeof text, " after %.3g periods", when / s.reference_period);
  else
    std::snprintf(text, sizeof text, " after %.4g s", when);
  out += text;
  return out + " (" + s.stop->by + ": " + s.stop->reason + ")";
}

namespace {

struct OpenHistory {
  io::Handle file, history;
};

OpenHistory open_history(const std::filesystem::path& file) {
  OpenHistory h{io::open_file(file, false), {}};
  if (!io::link_exists(h.file.get(), "history"))
    throw InputError(SourceLocation{file.string(), 0}, "", "not a sloshwing history file (no /history group)");
  h.history = io::open_group(h.file.get(), "history");
  return h;
}

// The rows of t up to `periods` reference periods (all of them when periods is infinite).
std::size_t rows_until(const std::vector<double>& t, double period, double periods, const std::filesystem::path& file) {
  if (!std::isfinite(periods)) return t.size();
  const SourceLocation where{file.string(), 0};
  if (!(period > 0))
    throw InputError(where, "", "the history has no reference period, so its first periods cannot be cut out");
  const double end = periods * period;
  // A row at the cut's time within rounding belongs to the part kept.
  const auto rows = std::size_t(std::upper_bound(t.begin(), t.end(), end * (1 + 1e-12)) - t.begin());
  if (rows < 3) {
    char text[160];
    std::snprintf(text, sizeof text, "its first %g periods (%.4g s) hold %zu rows: too few to judge", periods, end,
                  rows);
    throw InputError(where, "", text);
  }
  return rows;
}

ResponseSummary analyze_open_history(const std::filesystem::path& file, const ResponseOptions& options) {
  const OpenHistory h = open_history(file);
  ResponseSummary s;
  s.file = file;
  if (io::attribute_exists(h.file.get(), "reference_period"))
    s.reference_period = io::read_double_attribute(h.file.get(), "reference_period");
  std::vector<double> t = io::read_doubles(h.history.get(), "t");
  const std::size_t rows = rows_until(t, s.reference_period, options.until_periods, file);
  s.cut = rows < t.size();
  t.resize(rows);
  s.steps = long(t.size()) - 1;
  s.t_end = t.empty() ? 0 : t.back();
  std::vector<std::string> names = options.quantities;
  if (names.empty()) {
    const auto known = available_quantities(h.history.get());
    const bool section = std::find(known.begin(), known.end(), "structure/alpha") != known.end();
    names =
        section ? std::vector<std::string>{"structure/alpha", "structure/h"} : std::vector<std::string>{"theta", "y"};
  }
  // A stop lies at the record's end, after the part a cut record keeps.
  if (!s.cut) s.stop = io::read_stop_record(h.history.get());
  for (const auto& n : names) {
    std::vector<double> y = read_quantity(h.history.get(), n, file);
    y.resize(rows);
    s.quantities.push_back(analyze_series(n, t, y, options));
    if (s.stop) mark_stopped(s.quantities.back(), t, y, s.reference_period);
  }
  return s;
}

}  // namespace

HistorySeries read_history_series(const std::filesystem::path& file, const std::string& quantity) {
  return io::read_history_file(file, [&]() -> HistorySeries {
    const OpenHistory h = open_history(file);
    return {io::read_doubles(h.history.get(), "t"), read_quantity(h.history.get(), quantity, file)};
  });
}

ResponseSummary analyze_history(const std::filesystem::path& file, const ResponseOptions& options) {
  return io::read_history_file(file, [&] { return analyze_open_history(file, options); });
}

}  // namespace sloshwing::analysis

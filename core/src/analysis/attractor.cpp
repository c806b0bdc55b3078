#include "analysis/attractor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sloshwing::analysis {
namespace {

bool decays(const QuantityResponse& q) { return q.kind == ResponseKind::decaying; }
bool grows(const QuantityResponse& q) { return q.kind == ResponseKind::growing; }
bool stopped(const QuantityResponse& q) { return q.kind == ResponseKind::stopped; }
// Grew until it stopped (a pitch limit, a flow or fuel that gave way at large amplitude).
bool grew_until_stopped(const QuantityResponse& q) { return stopped(q) && q.before_stop == ResponseKind::growing; }
bool undetermined(const QuantityResponse& q) { return q.kind == ResponseKind::undetermined; }

std::string one_start(const char* label, const QuantityResponse& q) {
  char text[200];
  if (stopped(q))
    std::snprintf(text, sizeof text, "%s: stopped (%s before) at %.4g", label, response_kind_name(q.before_stop),
                  q.last_amplitude);
  else
    std::snprintf(text, sizeof text, "%s: %s%s%s, amplitude %.4g, growth %.3g /s", label, response_kind_name(q.kind),
                  q.approach == Approach::none ? "" : " ",
                  q.approach == Approach::none ? "" : approach_name(q.approach), q.amplitude, q.rms_growth);
  return text;
}

}  // namespace

const char* attractor_kind_name(AttractorKind k) {
  switch (k) {
    case AttractorKind::decaying: return "decaying";
    case AttractorKind::limit_cycle: return "limit-cycle";
    case AttractorKind::bistable: return "bistable";
    case AttractorKind::growing: return "growing";
    case AttractorKind::stopped: return "stopped";
    case AttractorKind::not_decided: return "not-decided";
  }
  return "?";
}

AttractorVerdict classify_attractor(const QuantityResponse& low, const QuantityResponse& high, double period,
                                    const AttractorOptions& options) {
  AttractorVerdict v;
  v.evidence = one_start("small start", low) + "; " + one_start("high start", high);
  // 1. Stops.
  if (stopped(low)) {
    v.kind = AttractorKind::stopped;
    return v;
  }
  // 2, 3. Decay or growth from both starts.
  if (decays(low) && decays(high)) {
    v.kind = AttractorKind::decaying;
    return v;
  }
  if (undetermined(low) || undetermined(high)) {
    v.to_decide = "a start could not be judged on its own (" + (undetermined(low) ? low.problem : high.problem) + ")";
    return v;
  }
  if (grows(low) && (grows(high) || grew_until_stopped(high))) {
    v.kind = AttractorKind::growing;
    return v;
  }
  // 4. One band from both sides.
  const double a = low.amplitude, b = high.amplitude;
  const bool high_bounded = !grows(high) && !stopped(high) && !decays(high);
  const bool low_bounded = !grows(low) && !decays(low);
  const double gap = std::max(a, b) > 0 ? std::abs(b - a) / std::max(a, b) : 0.0;
  if (low_bounded && high_bounded && gap <= options.band_tolerance) {
    v.kind = AttractorKind::limit_cycle;
    v.band_low = std::min(a, b);
    v.band_high = std::max(a, b);
    return v;
  }
  // 5. Two attractors.
  char text[300];
  if (low_bounded && (grows(high) || grew_until_stopped(high))) {
    v.kind = AttractorKind::bistable;
    v.band_low = v.band_high = a;
    std::snprintf(text, sizeof text,
                  "a limit cycle of amplitude %.4g holds the small start, while the high start (%.4g at its start) "
                  "leaves it: an unstable cycle lies between them",
                  a, high.start_amplitude);
    v.note = text;
    return v;
  }
  // A small start that still decays where the high start's cycle holds (within the band's
  // tolerance) has not left that cycle: it may be settling onto it from an overshoot, or passing
  // through it to rest; rule 6 says which runs decide.
  if (decays(low) && high_bounded && high.kind == ResponseKind::limit_cycle && gap > options.band_tolerance) {
    v.kind = AttractorKind::bistable;
    v.band_low = v.band_high = b;
    std::snprintf(text, sizeof text,
                  "the small start decays to rest while the high start holds a limit cycle of amplitude %.4g", b);
    v.note = text;
    return v;
  }
  const double sign = a < b ? 1 : -1;
  const double closed_over_window = sign * (low.log_change - high.log_change);
  const bool closing = closed_over_window > options.closing_log_change;
  // A high start that had settled onto its cycle when a plugin stopped the run (fuel driven
  // through a wall in that cycle's slams) has shown the cycle all the same.
  const bool high_held_cycle =
      high.kind == ResponseKind::limit_cycle || (stopped(high) && high.before_stop == ResponseKind::limit_cycle);
  if (low.kind == ResponseKind::limit_cycle && high_held_cycle && !closing) {
    v.kind = AttractorKind::bistable;
    v.band_low = v.band_high = a;
    v.second_cycle = b;
    std::snprintf(text, sizeof text, "two limit cycles: %.4g from the small start, %.4g from the high start%s", a, b,
                  stopped(high) ? " (which held it until the run stopped)" : "");
    v.note = text;
    return v;
  }
  // 6. What would decide it.
  const bool periods = std::isfinite(period) && period > 0;
  const double unit = periods ? period : 1.0;
  const char* units = periods ? "periods" : "s";
  if (decays(low)) {
    if (stopped(high) || grows(high))
      v.to_decide =
          "the small start decays and the high start grows: rest is stable, larger amplitudes are not; no limit "
          "cycle between them is seen";
    else if (high.kind == ResponseKind::limit_cycle) {
      std::snprintf(text, sizeof text,
                    "the small start still decays at the high start's cycle (%.4g against %.4g, %.0f %% apart): "
                    "extend both runs to see whether it settles onto the cycle or passes through it to rest",
                    a, b, 100 * gap);
      v.to_decide = text;
    } else
      v.to_decide = "the small start decays while the high start has not settled: run the high start longer";
    return v;
  }
  // The gap closes when the ratio of the amplitudes changed over the windows by more than the
  // bounded threshold of one record (ResponseOptions::bounded_log_change).
  const double closing_rate = sign * (low.rms_growth - high.rms_growth);
  if (gap > options.band_tolerance && closing && std::isfinite(closing_rate)) {
    // ln of the amplitude ratio falls at `closing` per second until it is within the tolerance.
    const double to_close = std::log(std::max(a, b) / std::min(a, b)) + std::log(1 - options.band_tolerance);
    v.periods_to_decide = std::max(0.0, to_close / closing_rate / unit);
    std::snprintf(text, sizeof text,
                  "the starts are %.0f %% apart and closing: about %.3g more %s at today's rates (extend both runs "
                  "from their restart files)",
                  100 * gap, v.periods_to_decide, units);
    v.to_decide = text;
    return v;
  }
  if (gap > options.band_tolerance) {
    std::snprintf(text, sizeof text,
                  "the starts hold %.0f %% apart without closing: two attractors, or an approach slower than the "
                  "records resolve (extend both runs)",
                  100 * gap);
    v.to_decide = text;
    return v;
  }
  v.to_decide = "the starts meet, but one of them still grows or decays: extend both runs";
  return v;
}

}  // namespace sloshwing::analysis

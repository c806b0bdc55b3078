#pragma once
// What two records of one scene decide together: one from the paper's small impulsive start, one
// from a start above the limit-cycle amplitude (about twice the amplitude at which the tank's
// floor first accelerates downwards faster than gravity, so that the fuel lifts off). A limit
// cycle is an attractor: runs approach its amplitude from both sides. One record cannot tell a
// slow approach to a limit cycle from slow growth or slow decay; two that close on one amplitude
// band can.
//
// The rule (classify_attractor), on each record's classification (response_analysis.hpp):
//   1. A record that stopped before its end: both stopped, or the small start stopped, is
//      `stopped`; the small start decides the onset, so a high start that stopped is reported in
//      the evidence while the small start's verdict stands under rules 2-5.
//   2. Both decay: `decaying` to zero.
//   3. Both grow: `growing`.
//   4. Neither grows, neither decays to zero, and their end amplitudes lie within `band_tolerance`
//      of each other (relative to the larger): `limit_cycle`, the band [smaller, larger] amplitude.
//   5. Otherwise `not_decided`, with what would decide it: when the small start's amplitude lies
//      below the high start's and the gap closes (the log of their ratio fell by more than
//      `closing_log_change` over the windows), the periods until the gap falls within
//      band_tolerance at the present rates;
//      when the gap does not close, the two settle onto two amplitudes (two attractors, or a
//      slower approach than the records resolve); when the small start decays while the high start
//      holds, the small amplitude is stable and a limit cycle surrounds it from above (two
//      attractors: run the high start longer to see whether it holds).
#include "analysis/response_analysis.hpp"

#include <string>

namespace sloshwing::analysis {

enum class AttractorKind { decaying, limit_cycle, growing, stopped, not_decided };
const char* attractor_kind_name(AttractorKind k);

struct AttractorOptions {
  double band_tolerance = 0.2;  // rule 4: the two end amplitudes within 20 % of the larger
  // Rule 5: the gap closes when ln(high / small amplitude) fell by more than this over the windows
  // (ResponseOptions::bounded_log_change: what one record tells from no change).
  double closing_log_change = 0.1;
};

struct AttractorVerdict {
  AttractorKind kind = AttractorKind::not_decided;
  double band_low = 0, band_high = 0;  // the limit cycle's amplitude band (rule 4), else 0
  double periods_to_decide = 0;        // rule 5, when the gap closes: more periods at today's rates
  std::string evidence;                // one line: what each start did
  std::string to_decide;               // rule 5: what would decide it
};

// `period` converts rates to periods for rule 5 (the reference period [s]; NaN: seconds instead).
AttractorVerdict classify_attractor(const QuantityResponse& small_start, const QuantityResponse& high_start,
                                    double period, const AttractorOptions& options = {});

}  // namespace sloshwing::analysis

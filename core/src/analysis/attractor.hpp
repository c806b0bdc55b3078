#pragma once
// What two records of one scene decide together: one from the paper's small impulsive start, one
// from a start above the limit-cycle amplitude (about twice the amplitude at which the tank's
// floor first accelerates downwards faster than gravity, so that the fuel lifts off). A limit
// cycle is an attractor: runs approach its amplitude from both sides. One record cannot tell a
// slow approach to a limit cycle from slow growth or slow decay; two that close on one amplitude
// band can.
//
// The rule (classify_attractor), on each record's classification (response_analysis.hpp):
//   1. The small start stopped before its end (a pitch limit, a flow that diverged): `stopped`.
//      A start that could not be judged on its own (undetermined): `not_decided`, saying why.
//   2. Both decay: `decaying` to zero.
//   3. Both grow (the high start possibly until it stopped): `growing`.
//   4. Neither grows, neither decays to zero, and their end amplitudes lie within `band_tolerance`
//      of each other (relative to the larger): `limit_cycle`, the band [smaller, larger] amplitude.
//   5. Two attractors, `bistable`: the small start holds a limit cycle (or stays bounded) while the
//      high start grows (possibly until it stopped), so that an unstable cycle between them divides the starts that
//      return from those that leave; or the small start decays, below the band, while the high
//      start holds a limit cycle, which then surrounds a stable rest (a small start that still
//      decays at the cycle's amplitude, within band_tolerance, has not left it: rule 6); or each
//      start settles onto a limit cycle of its
//      own (both settled, apart by more than band_tolerance and not closing; the high start's may
//      have stopped after it settled, a limit cycle up to its stop): two cycles. The band
//      is the small start's cycle (or the one cycle seen), `second_cycle` the high start's.
//   6. Otherwise `not_decided`, with what would decide it (for a small start that decays at the
//      high start's cycle: longer records of both); when the small start's amplitude lies
//      below the high start's and the gap closes (the log of their ratio fell by more than
//      `closing_log_change` over the windows), the periods until the gap falls within
//      band_tolerance at the present rates; when it does not close, two amplitudes held apart (two
//      attractors, or an approach slower than the records resolve).
#include "analysis/response_analysis.hpp"

#include <string>

namespace sloshwing::analysis {

enum class AttractorKind { decaying, limit_cycle, bistable, growing, stopped, not_decided };
const char* attractor_kind_name(AttractorKind k);

struct AttractorOptions {
  double band_tolerance = 0.2;  // rule 4: the two end amplitudes within 20 % of the larger
  // Rule 6: the gap closes when ln(high / small amplitude) fell by more than this over the windows
  // (ResponseOptions::bounded_log_change: what one record tells from no change).
  double closing_log_change = 0.1;
};

struct AttractorVerdict {
  AttractorKind kind = AttractorKind::not_decided;
  double band_low = 0, band_high = 0;  // the limit cycle's amplitude band (rules 4, 5), else 0
  double second_cycle = 0;             // rule 5, two cycles: the high start's amplitude
  double periods_to_decide = 0;        // rule 6, when the gap closes: more periods at today's rates
  std::string evidence;                // one line: what each start did
  std::string note;                    // rule 5: which two attractors
  std::string to_decide;               // rule 6: what would decide it
};

// `period` converts rates to periods for rule 6 (the reference period [s]; NaN: seconds instead).
AttractorVerdict classify_attractor(const QuantityResponse& small_start, const QuantityResponse& high_start,
                                    double period, const AttractorOptions& options = {});

}  // namespace sloshwing::analysis

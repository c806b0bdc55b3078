#pragma once
// The flutter point of a p-k sweep: the lowest speed at which a mode's damping ratio changes sign
// from positive (decaying) to negative, refined by bisection between the two sweep speeds that
// bracket it.
#include "flutter/pk_solver.hpp"

#include <optional>

namespace sloshwing::flutter {

struct FlutterPoint {
  double speed_index = 0;          // V = U / (b w_a)
  double flutter_speed_index = 0;  // V_f = V / sqrt(mu), the speed index of Isogai and Alonso & Jameson
  double frequency_ratio = 0;      // w / w_a; 0 for static divergence (a real root crossing zero)
  double reduced_frequency = 0;    // k = w b / U
  int mode = 0;                    // index into PkResult::roots[i]
};

// Bisection to a bracket narrower than `tolerance` in V; the point reported is its middle.
// Brackets start at a speed > 0: at V = 0 an undamped structure has zero damping, not positive.
// Empty when no mode goes unstable within the sweep.
std::optional<FlutterPoint> find_flutter(const TypicalSection& section, const AeroOptions& aero, const PkResult& sweep,
                                         double tolerance = 1e-6);

// The default sweep of `sloshwing flutter`: 201 speeds from 0 to V_f = 3 (V = 3 sqrt(mu)), beyond
// Isogai's case A (2.37) and most typical sections.
std::vector<double> default_speeds(const TypicalSection& section);
std::optional<FlutterPoint> find_flutter(const TypicalSection& section, const AeroOptions& aero);

}  // namespace sloshwing::flutter

#pragma once
// The fuel_pendulum model's own keys, in [fuel.fuel_pendulum] (Params::model_table), declared once
// (sloshwing/keys.hpp); the tank's are fuel_tank::keys.
#include <sloshwing/keys.hpp>

namespace sloshwing::fuel_pendulum::keys {
inline const char* const model = "fuel_pendulum";
// Each key below joins this list as it is declared (sloshwing/keys.hpp), named in the sub-table.
inline KeyDeclarations declared{model};
// Mode masses fall like (2n - 1)^-3: mode 50 carries 1e-6 of mode 1's mass, on a wave 1 % of
// the tank wide. More modes add nothing but cost.
inline const IntegerKey modes = declared.add(
    IntegerKey{.name = "modes", .doc = "lateral slosh modes, one spring-mass each", .lo = 1, .hi = 50, .fallback = 3});
// Viscous damping of sloshing in a smooth-walled tank is of order 1e-3 (boundary-layer theory,
// Abramson, NASA SP-106, ch. 4); ribs and baffles of wing tanks raise it by about an order of
// magnitude. 0.01 lies between and lets start-up transients die out; set it for a given tank.
inline const NumberKey damping_ratio = declared.add(NumberKey{.name = "damping_ratio",
                                                              .doc = "linear damping ratio of every mode",
                                                              .bounds = Bounds::closed(0, 1),
                                                              .fallback = 0.01});
inline const NumberKey initial_displacement = declared.add(
    NumberKey{.name = "initial_displacement", .unit = "m", .doc = "mode 1's displacement at t = 0", .fallback = 0.0});
}  // namespace sloshwing::fuel_pendulum::keys

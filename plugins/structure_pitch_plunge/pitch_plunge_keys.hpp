#pragma once
// The keys of structure plugin "pitch_plunge", declared once (sloshwing/keys.hpp): the typical
// section's (section_keys in sloshwing/toolkit/typical_section.hpp) and the plugin's own below.
// h is in semichords, positive down; alpha nose-up; tau = omega_alpha t.
#include <sloshwing/keys.hpp>
#include <sloshwing/params.hpp>
#include <sloshwing/toolkit/typical_section.hpp>

namespace sloshwing::pitch_plunge::keys {

// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;

// Exactly one of speed_index and omega_alpha.
inline const NumberKey speed_index =
    declared.add(NumberKey{.name = "speed_index",
                           .doc = "V_f = U / (b omega_alpha sqrt(mu)), with [reference] speed",
                           .bounds = Bounds::closed(1e-3, 1e3),
                           .default_text = "or omega_alpha"});
// Torsional frequencies a section can have, from a slow model to a stiff rotor blade; an
// omega_alpha derived from speed_index must lie in the same range.
inline const NumberKey omega_alpha = declared.add(NumberKey{.name = "omega_alpha",
                                                            .unit = "rad/s",
                                                            .doc = "omega_alpha, the uncoupled pitch frequency",
                                                            .bounds = Bounds::closed(1e-3, 1e5),
                                                            .default_text = "or speed_index"});
inline const EnumKey<bool> section_properties = declared.add(EnumKey<bool>{
    .name = "section_properties",
    .doc = "dry: x_alpha, r_alpha^2 of the structure alone, f_s by hand; with_fuel: mu, x_alpha, r_alpha^2 of "
           "structure plus fuel at rest",
    .choices = {{"dry", false}, {"with_fuel", true}},
    .fallback = false});
inline const EnumKey<bool> equilibrium = declared.add(EnumKey<bool>{
    .name = "equilibrium",
    .doc = "loaded: the springs balance the fuel's weight at rest; unloaded: relaxed at the reference pose",
    .choices = {{"loaded", true}, {"unloaded", false}},
    .fallback = true});
inline const NumberKey fuel_density =
    declared.add(NumberKey{.name = "fuel_density",
                           .unit = "kg/m^3",
                           .doc = "the fuel's density for the slosh index S_f, if no fuel plugin reports one",
                           .bounds = Bounds::positive(),
                           .default_text = "the fuel plugin's"});
inline const NumberKey initial_h = declared.add(NumberKey{.name = "initial_h",
                                                          .unit = "semichords",
                                                          .doc = "initial plunge h, positive down",
                                                          .bounds = Bounds::any(),
                                                          .fallback = 0.0});
inline const NumberKey initial_alpha_deg = declared.add(NumberKey{.name = "initial_alpha_deg",
                                                                  .unit = "deg",
                                                                  .doc = "initial pitch, nose-up",
                                                                  .bounds = Bounds::closed(-90, 90),
                                                                  .fallback = 0.0});
inline const NumberKey initial_h_rate = declared.add(NumberKey{.name = "initial_h_rate",
                                                               .doc = "initial dh/dtau, semichords per unit tau",
                                                               .bounds = Bounds::any(),
                                                               .fallback = 0.0});
inline const NumberKey initial_alpha_rate = declared.add(NumberKey{.name = "initial_alpha_rate",
                                                                   .doc = "initial dalpha/dtau, rad per unit tau",
                                                                   .bounds = Bounds::any(),
                                                                   .fallback = 0.0});
inline const NumberKey limit_alpha_deg =
    declared.add(NumberKey{.name = "limit_alpha_deg",
                           .unit = "deg",
                           .doc = "the run stops (exit 3) when |alpha| exceeds this",
                           .bounds = Bounds::positive(),
                           .fallback = 90.0});
inline const NumberKey limit_h = declared.add(NumberKey{.name = "limit_h",
                                                        .unit = "semichords",
                                                        .doc = "the run stops (exit 3) when |h| exceeds this",
                                                        .bounds = Bounds::positive(),
                                                        .fallback = 100.0});

}  // namespace sloshwing::pitch_plunge::keys

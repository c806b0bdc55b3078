#pragma once
// The keys of structure plugin "prescribed", declared once (sloshwing/keys.hpp). With
// kind = "harmonic": pitch theta(t) = mean + amplitude sin(w t) about the pivot, and the pivot's
// plunge y_p(t) = A_y sin(w t + phase_y) and sway x_p(t) = A_x sin(w t + phase_x); angles nose-up
// (clockwise) positive, x downstream, y up. Only kind is read with kind = "fixed".
#include <sloshwing/keys.hpp>
#include <sloshwing/params.hpp>

namespace sloshwing::prescribed::keys {

// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;

inline const EnumKey<bool> kind = declared.add(
    EnumKey<bool>{.name = "kind",
                  .doc = "fixed: at rest in the reference position; harmonic: pitch, plunge and sway sin(w t)",
                  .choices = {{"fixed", false}, {"harmonic", true}}});
// Exactly one of frequency and reduced_frequency.
inline const NumberKey frequency = declared.add(NumberKey{.name = "frequency",
                                                          .unit = "Hz",
                                                          .doc = "f of the motion, w = 2 pi f",
                                                          .bounds = Bounds::positive(),
                                                          .default_text = "or reduced_frequency"});
inline const NumberKey reduced_frequency =
    declared.add(NumberKey{.name = "reduced_frequency",
                           .doc = "k = w b / U, with [reference] speed and semichord",
                           .bounds = Bounds::positive(),
                           .default_text = "or frequency"});
inline const NumberKey pitch_mean_deg = declared.add(NumberKey{.name = "pitch_mean_deg",
                                                               .unit = "deg",
                                                               .doc = "mean pitch, nose-up",
                                                               .bounds = Bounds::closed(-90, 90),
                                                               .fallback = 0.0});
inline const NumberKey pitch_amplitude_deg =
    declared.add(NumberKey{.name = "pitch_amplitude_deg",
                           .unit = "deg",
                           .doc = "pitch amplitude: theta(t) = mean + amplitude sin(w t)",
                           .bounds = Bounds::closed(0, 90),
                           .fallback = 0.0});
inline const NumberKey plunge_amplitude =
    declared.add(NumberKey{.name = "plunge_amplitude",
                           .unit = "m",
                           .doc = "A_y of the pivot's plunge y_p(t) = A_y sin(w t + phase_y), y up",
                           .bounds = Bounds::closed(0, 1e3),
                           .fallback = 0.0});
inline const NumberKey plunge_phase_deg = declared.add(NumberKey{.name = "plunge_phase_deg",
                                                                 .unit = "deg",
                                                                 .doc = "phase_y of the plunge",
                                                                 .bounds = Bounds::any(),
                                                                 .fallback = 0.0});
inline const NumberKey sway_amplitude =
    declared.add(NumberKey{.name = "sway_amplitude",
                           .unit = "m",
                           .doc = "A_x of the pivot's sway x_p(t) = A_x sin(w t + phase_x), x downstream",
                           .bounds = Bounds::closed(0, 1e3),
                           .fallback = 0.0});
inline const NumberKey sway_phase_deg = declared.add(NumberKey{
    .name = "sway_phase_deg", .unit = "deg", .doc = "phase_x of the sway", .bounds = Bounds::any(), .fallback = 0.0});
// [x, y]: its length is checked by the plugin, with a message of its own.
inline const VectorKey pivot = declared.add(
    VectorKey{.name = "pivot",
              .unit = "m",
              .doc = "[x, y] of the point the body pitches about, body coordinates from the reference point",
              .default_text = "[0, 0]"});

}  // namespace sloshwing::prescribed::keys

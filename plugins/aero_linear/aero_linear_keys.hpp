#pragma once
// The keys of the aero_linear plugin in [aerodynamics], declared once (sloshwing/keys.hpp); both
// are optional. The flow itself comes from [reference]: semichord, density, speed (or mach),
// elastic_axis, and sound_speed with compressibility.
#include <sloshwing/keys.hpp>

namespace sloshwing::aero_linear::keys {

// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;

inline const ChoiceKey compressibility = declared.add(ChoiceKey{
    .name = "compressibility",
    .doc = "Prandtl-Glauert correction of the circulatory lift and lag rates; needs [reference] sound_speed, M < 0.95",
    .choices = {"none", "prandtl_glauert"},
    .fallback = "none"});
inline const ChoiceKey initial_wake = declared.add(ChoiceKey{
    .name = "initial_wake",
    .doc = "the wake at t = 0: settled around the initial state (steady) or none, an impulsive start (at_rest)",
    .choices = {"steady", "at_rest"},
    .fallback = "steady"});

}  // namespace sloshwing::aero_linear::keys

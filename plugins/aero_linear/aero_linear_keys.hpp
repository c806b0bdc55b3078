#pragma once
// The keys of the aero_linear plugin in [aerodynamics], declared once (sloshwing/keys.hpp); both
// are optional. The flow itself comes from [reference]: semichord, density, speed (or mach),
// elastic_axis, and sound_speed with compressibility.
#include <sloshwing/keys.hpp>

namespace sloshwing::aero_linear::keys {

// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;

inline const EnumKey<bool> compressibility = declared.add(EnumKey<bool>{
    .name = "compressibility",
    .doc = "Prandtl-Glauert correction of the circulatory lift and lag rates; needs [reference] sound_speed, M < 0.95",
    .choices = {{"none", false}, {"prandtl_glauert", true}},
    .fallback = false});
inline const EnumKey<bool> initial_wake = declared.add(EnumKey<bool>{
    .name = "initial_wake",
    .doc = "the wake at t = 0: settled around the initial state (steady) or none, an impulsive start (at_rest)",
    .choices = {{"steady", true}, {"at_rest", false}},
    .fallback = true});

}  // namespace sloshwing::aero_linear::keys

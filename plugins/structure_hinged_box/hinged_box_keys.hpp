#pragma once
// The keys of structure plugin "hinged_box", declared once (sloshwing/keys.hpp). SI per unit
// span; body coordinates from the hinge, which is the reference point and does not move; angles
// nose-up (clockwise) positive. Gravity is [reference] gravity.
#include "hinged_box_model.hpp"

#include <sloshwing/keys.hpp>
#include <sloshwing/params.hpp>

namespace sloshwing::hinged_box::keys {

// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;

inline const NumberKey dry_mass = declared.add(
    NumberKey{.name = "dry_mass", .unit = "kg/m", .doc = "m, the mass of the empty box", .bounds = Bounds::positive()});
// [x, y]: its length is checked by the plugin, with a message of its own.
inline const VectorKey cg = declared.add(VectorKey{
    .name = "cg", .unit = "m", .doc = "[x, y] of the dry box's centre of mass from the hinge (below it: y < 0)"});
// Exactly one of inertia and inertia_about_hinge.
inline const NumberKey inertia = declared.add(NumberKey{.name = "inertia",
                                                        .unit = "kg m^2/m",
                                                        .doc = "the dry box's inertia about its centre of mass",
                                                        .bounds = Bounds::non_negative(),
                                                        .default_text = "or inertia_about_hinge"});
inline const NumberKey inertia_about_hinge =
    declared.add(NumberKey{.name = "inertia_about_hinge",
                           .unit = "kg m^2/m",
                           .doc = "the dry box's inertia about the hinge, at least dry_mass |cg|^2",
                           .bounds = Bounds::positive(),
                           .default_text = "or inertia"});
inline const NumberKey bearing_damping = declared.add(NumberKey{.name = "bearing_damping",
                                                                .unit = "N m s/rad per m",
                                                                .doc = "c, viscous bearing moment per rate",
                                                                .bounds = Bounds::non_negative(),
                                                                .fallback = BoxParameters{}.viscous_damping});
inline const NumberKey bearing_friction = declared.add(NumberKey{.name = "bearing_friction",
                                                                 .unit = "N m/m",
                                                                 .doc = "M_c, Coulomb friction moment of the bearing",
                                                                 .bounds = Bounds::non_negative(),
                                                                 .fallback = BoxParameters{}.friction_moment});
inline const NumberKey initial_angle_deg = declared.add(NumberKey{.name = "initial_angle_deg",
                                                                  .unit = "deg",
                                                                  .doc = "release angle, nose-up (clockwise) positive",
                                                                  .bounds = Bounds::closed(-180, 180),
                                                                  .fallback = 0.0});
inline const NumberKey initial_rate = declared.add(NumberKey{.name = "initial_rate",
                                                             .unit = "rad/s",
                                                             .doc = "initial rate, nose-up positive",
                                                             .bounds = Bounds::any(),
                                                             .fallback = 0.0});

}  // namespace sloshwing::hinged_box::keys

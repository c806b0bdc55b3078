#pragma once
// Toolkit (not part of the versioned interface): fuel that moves as one rigid body with the tank,
// and the load it puts on the structure (the fuel_frozen plugin's model, and the core's estimate of
// how a fuel's load follows the motion between two of its passes in a coupled step): minus the
// rate of change of its momentum and angular momentum, plus its weight,
//   F = m (g_vec - a_cg),   M = r_cg x F - I_cg alpha   (about the body's reference point),
// with a_cg = a_ref + alpha x r_cg - omega^2 r_cg for the rotated arm r_cg. Exact rigid-body
// kinematics: no small-angle approximation.
#include <sloshwing/mass.hpp>
#include <sloshwing/motion.hpp>

namespace sloshwing {

// The load of the rigid fuel `f` (its mass properties in body coordinates) on the structure at
// motion m, gravity g acting in -y.
inline Loads rigid_fuel_loads(const MassProperties& f, const Motion& m, double gravity) {
  const PointKinematics cg = body_point(m, f.x, f.y);
  const Arm r = rotate_nose_up(m.theta, f.x, f.y);
  Loads l;
  l.fx = -f.mass * cg.ax;
  l.fy = -f.mass * (cg.ay + gravity);
  l.mz = moment_about(r.x, r.y, l.fx, l.fy) - f.inertia_about_centre() * m.alpha;
  return l;
}

}  // namespace sloshwing

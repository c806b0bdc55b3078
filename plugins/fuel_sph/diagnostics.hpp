#pragma once
// Quantities a user watches in the history: energies, the sloshing mass, density extremes.
// Sums run serially in particle order so that they are reproducible bit for bit.
#include "equation_of_state.hpp"
#include "particles.hpp"

#include <sloshwing/motion.hpp>

#include <algorithm>
#include <cmath>

namespace sloshwing::fuel_sph {

struct Energies {
  double kinetic = 0;    // sum 1/2 m |v|^2 of the fluid, inertial frame [J/m]
  double potential = 0;  // sum m g y of the fluid [J/m] (absolute; the plugin reports changes)
  double elastic = 0;    // compression energy of fluid and wall particles, sum m e(rho) [J/m]
  double total() const { return kinetic + potential + elastic; }
};

// With these three terms and dynamic walls, the semi-discrete SPH equations conserve energy
// exactly in a fixed tank without viscosity; viscosity only removes energy, so there the total
// can only fall (up to time-integration error). Wall particles count only if their densities are
// a state (walls_hold_energy: the dynamic model); extrapolated walls store nothing, and the total
// is then not conserved (wall_pressure.hpp).
inline Energies energies(const Particles& s, double mass, double gravity, const TaitEquation& eos,
                         bool walls_hold_energy) {
  Energies e;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.is_fluid(i) || walls_hold_energy) e.elastic += mass * eos.elastic_energy_per_mass(s.rho[i]);
    if (!s.is_fluid(i)) continue;
    e.kinetic += 0.5 * mass * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    e.potential += mass * gravity * s.y[i];
  }
  return e;
}

// Sloshing mass: the mass of fluid moving relative to the tank faster than `threshold` [m/s],
// the relative velocity being the particle's minus that of the tank's rigid motion at its place.
// Fluid at rest in the tank (or moving with it) counts zero; a fully sloshing tank counts its
// whole fuel mass.
inline double sloshing_mass(const Particles& s, double mass, const Motion& tank, double threshold) {
  double total = 0;
  for (std::size_t i = 0; i < s.fluid_count; ++i) {
    // The tank's rigid velocity at inertial arm r is V + omega (r_y, -r_x): omega is the nose-up
    // (clockwise) rate of motion.hpp.
    const double rx = s.x[i] - tank.x, ry = s.y[i] - tank.y;
    const double ux = s.vx[i] - (tank.vx + tank.omega * ry), uy = s.vy[i] - (tank.vy - tank.omega * rx);
    if (ux * ux + uy * uy > threshold * threshold) total += mass;
  }
  return total;
}

inline double largest_fluid_density(const Particles& s) {
  double worst = 0;
  for (std::size_t i = 0; i < s.fluid_count; ++i) worst = std::max(worst, s.rho[i]);
  return worst;
}

}  // namespace sloshwing::fuel_sph

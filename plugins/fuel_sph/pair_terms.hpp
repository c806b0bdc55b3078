#pragma once
// The physics of one pair of particles: what neighbour j adds to particle i's right-hand sides of
// the paper's Eqs. 15 and 16 (sph_equations.hpp states them, and why walls and fluid pair as they
// do). Apart from the loop that finds the pairs, the threads' shares of it and the skipping of dry
// walls (SphEquations::sum), so that the physics reads on its own and a new loop driver (a
// symmetric one, lists kept over several substeps) uses the same terms.
#include <cmath>
#include <cstdint>

namespace sloshwing::fuel_sph {

// The constants of every pair term of an evaluation.
struct PairConstants {
  double mass = 0;               // m_j: one mass for every particle
  double viscosity = 0;          // kinematic nu
  double regulariser = 0;        // 0.001 h^2 in Morris's term
  double inverse_h = 0;          // 1 / h
  double support_squared = 0;    // (2 h)^2
  double gradient = 0;           // the Wendland kernel's gradient constant: grad_i W = x_ij F(r)
  double hydrostatic_slope = 0;  // rho0 g / c0^2: the hydrostatic density gradient (delta-SPH)
  bool diffuse = false;          // density diffusion on
};

// Particle i as its sums read it (packed_particles.hpp): position, velocity, density and its
// inverse, the pressure term p / rho^2, fluid or wall.
struct PairParticle {
  double x, y, u, v, rho, inv_rho, pressure_term;
  bool fluid;
};

// What particle i's neighbours added up to.
struct PairSums {
  double ax = 0, ay = 0, drho = 0, diffusion = 0;
  std::int64_t fluid_pairs = 0, wall_pairs = 0;
};

// Adds neighbour j's terms to i's sums: pressure and viscosity (momentum), the velocity
// divergence (continuity) and, between fluid particles, density diffusion. Pairs outside the
// support, of a particle with itself and of two walls add nothing.
template <bool momentum, bool continuity>
inline void add_pair(const PairConstants& c, const PairParticle& i, const PairParticle& j, PairSums& s) {
  const double dx = i.x - j.x, dy = i.y - j.y;
  const double r2 = dx * dx + dy * dy;
  if (!(r2 < c.support_squared) || r2 == 0.0 || !(i.fluid || j.fluid)) return;
  const double t = 1.0 - 0.5 * std::sqrt(r2) * c.inverse_h;
  const double F = c.gradient * t * t * t;  // grad_i W = (dx, dy) F
  const double du = i.u - j.u, dv = i.v - j.v;
  if constexpr (momentum) {
    const double pressure = -c.mass * (i.pressure_term + j.pressure_term) * F;
    const double visc = c.mass * c.viscosity * (i.inv_rho + j.inv_rho) * r2 * F / (r2 + c.regulariser);
    s.ax += pressure * dx + visc * du;
    s.ay += pressure * dy + visc * dv;
  }
  if constexpr (continuity) s.drho += c.mass * (du * dx + dv * dy) * F;
  if (j.fluid) {
    ++s.fluid_pairs;
    if (continuity && c.diffuse) {
      // x_ji . grad_i W / r^2 = -F.
      const double psi = 2.0 * ((j.rho - i.rho) - c.hydrostatic_slope * (i.y - j.y));
      s.diffusion -= psi * F * c.mass * j.inv_rho;
    }
  } else {
    ++s.wall_pairs;
  }
}

}  // namespace sloshwing::fuel_sph

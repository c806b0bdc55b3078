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

// The terms of one pair (i, j): what j adds to i's sums. What i adds to j's follows from the
// pair terms' symmetry: minus the momentum terms (a_ji = -a_ij, one mass for all particles), the
// same continuity term (u_ji . grad_j W = u_ij . grad_i W), and its own diffusion term.
struct PairTerm {
  double ax = 0, ay = 0, drho = 0;
  double diffusion_i = 0, diffusion_j = 0;  // density diffusion into i and into j
};

// The pair's terms, or false when it adds nothing: outside the support, a particle with itself,
// two walls. Pressure and viscosity (momentum), the velocity divergence (continuity) and, between
// fluid particles, density diffusion.
template <bool momentum, bool continuity>
inline bool pair_term(const PairConstants& c, const PairParticle& i, const PairParticle& j, PairTerm& out) {
  const double dx = i.x - j.x, dy = i.y - j.y;
  const double r2 = dx * dx + dy * dy;
  if (!(r2 < c.support_squared) || r2 == 0.0 || !(i.fluid || j.fluid)) return false;
  const double t = 1.0 - 0.5 * std::sqrt(r2) * c.inverse_h;
  const double F = c.gradient * t * t * t;  // grad_i W = (dx, dy) F
  const double du = i.u - j.u, dv = i.v - j.v;
  if constexpr (momentum) {
    const double pressure = -c.mass * (i.pressure_term + j.pressure_term) * F;
    const double visc = c.mass * c.viscosity * (i.inv_rho + j.inv_rho) * r2 * F / (r2 + c.regulariser);
    out.ax = pressure * dx + visc * du;
    out.ay = pressure * dy + visc * dv;
  }
  if constexpr (continuity) out.drho = c.mass * (du * dx + dv * dy) * F;
  if (continuity && c.diffuse && i.fluid && j.fluid) {
    // x_ji . grad_i W / r^2 = -F; psi_ji = -psi_ij.
    const double psi = 2.0 * ((j.rho - i.rho) - c.hydrostatic_slope * (i.y - j.y));
    out.diffusion_i = -psi * F * c.mass * j.inv_rho;
    out.diffusion_j = psi * F * c.mass * i.inv_rho;
  }
  return true;
}

// Adds neighbour j's terms to i's sums.
template <bool momentum, bool continuity>
inline void add_pair(const PairConstants& c, const PairParticle& i, const PairParticle& j, PairSums& s) {
  PairTerm t;
  if (!pair_term<momentum, continuity>(c, i, j, t)) return;
  if constexpr (momentum) {
    s.ax += t.ax;
    s.ay += t.ay;
  }
  if constexpr (continuity) {
    s.drho += t.drho;
    s.diffusion += t.diffusion_i;
  }
  if (j.fluid)
    ++s.fluid_pairs;
  else
    ++s.wall_pairs;
}

}  // namespace sloshwing::fuel_sph

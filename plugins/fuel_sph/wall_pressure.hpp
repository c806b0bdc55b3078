#pragma once
// The pressure of wall particles extrapolated from the fluid next to them (Adami, Hu & Adams
// 2012, Eq. 27), the "extrapolated" wall model:
//   p_w = ( sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf ) / sum_f W_wf
// over the fluid neighbours f of wall particle w, with g the gravity vector and a_w the wall's
// acceleration: the fluid's pressure continued into the wall with the gradient that holds the
// fluid against gravity and the wall's acceleration (dp/dn = rho (g - a) . n). The wall pushes
// back as hard as the fluid next to it presses, whatever the fluid did before.
//
// Against the "dynamic" model (wall densities integrating the continuity equation), this trades
// energy for accuracy. A dynamic wall particle's density follows the summation density of the
// fluid around it, which changes when the fluid within 2h strains, even incompressibly, because
// the wall sees only one side of it; with the stiffness rho0 c0^2 of the fluid, the walls resist
// that strain and pin the fluid within about h of them. In a tank 1 m wide and 0.5 m deep that
// makes the first sloshing period 8.3 % short at 12 particles over the depth and 5.3 % at 25;
// with extrapolated walls it is 1.6 %, 0.9 % and 0.5 % at 12, 25 and 50. But a dynamic wall stores
// the work the fluid does on it as compression energy, so the total energy is conserved exactly,
// while an extrapolated wall has no state: the work of its pressure on the fluid sliding past it
// (zero in the continuum) is a discretisation error with nothing to balance it. In that tank the
// total energy wanders by up to 15 % of the slosh's energy at 25 particles over the depth (2.5 %
// at 50), and in a tank at rest (15 particles over the depth) the kinetic energy of the residual
// acoustic motion grows tenfold in 20 s: fine for a few slosh periods, not for long runs.
//
// The pressure is kept at or above zero, so that a wall never pulls the fluid onto itself (without
// that bound a swayed tank's run blew up within 5 s); the wall's density is the one the equation
// of state gives for it, for p / rho^2 in the momentum equation.
#include "cell_list.hpp"
#include "equation_of_state.hpp"
#include "kernel.hpp"
#include "packed_particles.hpp"
#include "particles.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sloshwing::fuel_sph {

// Overwrites the wall entries of `p` (pressure, p/rho^2, rho, 1/rho) and stores each wall
// particle's density in wall_density (by wall number).
inline void extrapolate_wall_pressures(PackedParticles& p, const Particles& s, const CellList& cells,
                                       const WendlandKernel& kernel, const TaitEquation& eos, double gravity,
                                       std::vector<double>& wall_density) {
  const std::size_t n = p.size(), nf = s.fluid_count;
  wall_density.resize(s.size() - nf);
  const double r2_max = kernel.support_squared(), inv_h = kernel.inverse_h(), alpha = kernel.normalisation();
  const double* X = p.x.data();
  const double* Y = p.y.data();
  const double* RHO = p.rho.data();
  const double* P = p.pressure.data();
  const double* FLUID = p.fluid.data();
  // Chunks dealt out in turn, as in sph_equations.hpp: wall particles are not spread evenly.
#pragma omp parallel for schedule(static, 64)
  for (std::size_t k = 0; k < n; ++k) {
    if (FLUID[k] != 0.0) continue;
    const double xw = X[k], yw = Y[k];
    const std::size_t w = p.index[k] - nf;
    double sw = 0, sp = 0, srx = 0, sry = 0;
    cells.for_each_row(xw, yw, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t j = begin; j < end; ++j) {
        const double dx = xw - X[j], dy = yw - Y[j], r2 = dx * dx + dy * dy;
        if (!(r2 < r2_max) || FLUID[j] == 0.0) continue;
        const double q = std::sqrt(r2) * inv_h, t = 1.0 - 0.5 * q, t2 = t * t;
        const double W = alpha * t2 * t2 * (2.0 * q + 1.0);
        sw += W;
        sp += P[j] * W;
        srx += RHO[j] * dx * W;
        sry += RHO[j] * dy * W;
      }
    });
    // (g - a_w) with g = (0, -gravity).
    const double gx = -s.wall_ax[w], gy = -gravity - s.wall_ay[w];
    const double pw = sw > 0 ? std::max(0.0, (sp + gx * srx + gy * sry) / sw) : 0.0;
    const double rho = eos.density(pw);
    p.pressure[k] = pw;
    p.rho[k] = rho;
    p.inv_rho[k] = 1.0 / rho;
    p.pressure_term[k] = pw / (rho * rho);
    wall_density[w] = rho;
  }
}

}  // namespace sloshwing::fuel_sph

#pragma once
// The particles copied into the order of a cell list, one packed array per quantity, with what
// the pair loops need per particle computed once: 1/rho, the pressure and p/rho^2. The candidates
// of a particle are then a few contiguous ranges of these arrays, which the compiler vectorises.
#include "cell_list.hpp"
#include "equation_of_state.hpp"
#include "particles.hpp"

#include <cstdint>
#include <vector>

namespace sloshwing::fuel_sph {

struct PackedParticles {
  std::vector<double> x, y, u, v, rho, inv_rho, pressure, pressure_term;
  std::vector<double> fluid;         // 1 for a fluid particle, 0 for a wall particle (a mask)
  std::vector<std::uint32_t> index;  // position in Particles
  std::vector<std::uint32_t> slot;   // the inverse: slot[index[k]] = k
  // fluid_before[k]: fluid particles among packed [0, k), so that a range of candidates says at
  // once whether it holds any fluid (a wall particle with none has nothing to sum). Counted by
  // count_fluid(), for the gather's balance; the kept pairs know their partners and need none.
  std::vector<std::uint32_t> fluid_before;

  // Positions, velocities and densities of `s` in the order of `cells`; the pressure terms are
  // filled only if `pressures` (a continuity-only pass needs none). Wall pressures follow the
  // wall densities here; the extrapolated wall model overwrites them (wall_pressure.hpp).
  void pack(const Particles& s, const CellList& cells, const TaitEquation& eos, bool pressures) {
    const std::vector<std::uint32_t>& order = cells.order();
    const std::size_t n = order.size();
    for (std::vector<double>* a : {&x, &y, &u, &v, &rho, &inv_rho, &pressure, &pressure_term, &fluid}) a->resize(n);
    index.assign(order.begin(), order.end());
    slot.resize(n);
    const std::size_t nf = s.fluid_count;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = order[k];
      slot[i] = static_cast<std::uint32_t>(k);
      x[k] = s.x[i];
      y[k] = s.y[i];
      u[k] = s.vx[i];
      v[k] = s.vy[i];
      rho[k] = s.rho[i];
      inv_rho[k] = 1.0 / s.rho[i];
      fluid[k] = i < nf ? 1.0 : 0.0;
      if (pressures) {
        pressure[k] = eos.pressure(s.rho[i]);
        pressure_term[k] = pressure[k] * inv_rho[k] * inv_rho[k];
      }
    }
  }
  // fluid_before from the packed mask (a running count: one thread).
  void count_fluid() {
    const std::size_t n = size();
    fluid_before.resize(n + 1);
    fluid_before[0] = 0;
    for (std::size_t k = 0; k < n; ++k) fluid_before[k + 1] = fluid_before[k] + (fluid[k] != 0.0 ? 1u : 0u);
  }
  // Fluid particles among the candidates of (px, py) in `cells`; count_fluid() must have run since
  // the last pack().
  std::uint32_t fluid_candidates(const CellList& cells, double px, double py) const {
    std::uint32_t wet = 0;
    cells.for_each_row(px, py,
                       [&](std::uint32_t begin, std::uint32_t end) { wet += fluid_before[end] - fluid_before[begin]; });
    return wet;
  }
  std::size_t size() const { return index.size(); }
};

}  // namespace sloshwing::fuel_sph

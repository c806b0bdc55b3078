#pragma once
// Particle state as structure-of-arrays: one contiguous array per quantity keeps the pair loops
// streaming through memory and the footprint at nine numbers per particle. Fluid particles come
// first, wall particles after them; both carry the same arrays so that a pair loop treats a
// neighbour the same way whichever kind it is.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace sloshwing::fuel_sph {

// The time derivatives the SPH equations give at a state. For a fluid particle: its acceleration
// (Eq. 15, gravity included) and density rate (Eq. 16). For a wall particle: the force per unit
// mass the fluid exerts on it, and its density rate by the same continuity equation.
struct Rates {
  std::vector<double> ax, ay, drho;

  void resize(std::size_t n) {
    ax.resize(n);
    ay.resize(n);
    drho.resize(n);
  }
};

struct Particles {
  std::size_t fluid_count = 0;       // fluid particles are [0, fluid_count), walls the rest
  std::vector<double> x, y, vx, vy;  // inertial frame [m, m/s]
  std::vector<double> rho;           // density [kg/m^3]
  Rates rates;                       // at (x, v, rho)
  std::vector<std::int32_t> id;      // the particle's number at creation, kept through reordering
  // Acceleration of each wall particle with the tank's rigid motion (wall k is particle
  // fluid_count + k), set with the walls' positions: the extrapolated wall pressure needs it.
  std::vector<double> wall_ax, wall_ay;

  std::size_t size() const { return x.size(); }
  std::size_t wall_count() const { return size() - fluid_count; }
  bool is_fluid(std::size_t i) const { return i < fluid_count; }

  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    vx.resize(n);
    vy.resize(n);
    rho.resize(n);
    rates.resize(n);
    id.resize(n);
  }

  // Renumbers the fluid particles: new particle k is old particle order[k] (order is a
  // permutation of [0, fluid_count)). Walls keep their places: their order is fixed in the body.
  void reorder_fluid(const std::vector<std::uint32_t>& order) {
    std::vector<double> scratch(fluid_count);
    for (std::vector<double>* a : {&x, &y, &vx, &vy, &rho, &rates.ax, &rates.ay, &rates.drho})
      permute(*a, order, scratch);
    std::vector<std::int32_t> ids(fluid_count);
    for (std::size_t k = 0; k < fluid_count; ++k) ids[k] = id[order[k]];
    std::copy(ids.begin(), ids.end(), id.begin());
  }

 private:
  void permute(std::vector<double>& a, const std::vector<std::uint32_t>& order, std::vector<double>& scratch) const {
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < fluid_count; ++k) scratch[k] = a[order[k]];
    std::copy(scratch.begin(), scratch.end(), a.begin());
  }
};

}  // namespace sloshwing::fuel_sph

#pragma once
// The run stops (sloshwing::Unstable, exit code 3) as soon as the particle state stops making
// sense, naming the particle, where it is, the offending value and the time, rather than letting
// a blown-up state feed loads to the structure.
#include "cell_list.hpp"
#include "particles.hpp"

#include <sloshwing/errors.hpp>
#include <sloshwing/motion.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace sloshwing::fuel_sph {

struct StateLimits {
  double rho0 = 1000;
  double density_min_ratio = 0.5, density_max_ratio = 2.0;
  Box tank_box;       // body frame
  double margin = 0;  // a fluid particle may leave tank_box by this much (2h)
};

namespace detail {
// Whether particle i breaks a limit, and b its body-frame position (for fluid particles).
inline bool out_of_bounds(const Particles& s, std::size_t i, const StateLimits& limits, const Box& allowed,
                          const Motion& tank, const NoseUpRotation& to_body, Arm& b) {
  const double ratio = s.rho[i] / limits.rho0;
  if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
      !(ratio >= limits.density_min_ratio && ratio <= limits.density_max_ratio))
    return true;
  if (!s.is_fluid(i)) return false;
  // Body-frame position: the offset from the reference point turned back by the pitch.
  b = to_body(s.x[i] - tank.x, s.y[i] - tank.y);
  return !allowed.contains(b.x, b.y);
}
}  // namespace detail

// Throws Unstable for the lowest-numbered particle that breaks a limit. The search runs on all
// threads (it visits every particle each substep); the lowest number makes the report the same
// whatever their count.
inline void check_state(const Particles& s, const StateLimits& limits, const Motion& tank, double t) {
  const Box allowed = limits.tank_box.expanded(limits.margin);
  // Every substep visits every particle: the turn's cosine and sine once, not per particle.
  const NoseUpRotation to_body(-tank.theta);
  std::size_t first = s.size();
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::size_t i = 0; i < s.size(); ++i) {
    Arm b{};
    if (i < first && detail::out_of_bounds(s, i, limits, allowed, tank, to_body, b)) first = i;
  }
  if (first == s.size()) return;

  const std::size_t i = first;
  std::ostringstream m;
  m.precision(6);
  m << "fuel_sph: " << (s.is_fluid(i) ? "fluid" : "wall") << " particle " << i << " (id " << s.id[i] << ") at ("
    << s.x[i] << ", " << s.y[i] << ") m ";
  const double ratio = s.rho[i] / limits.rho0;
  Arm b{};
  if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
      !std::isfinite(s.rho[i])) {
    m << "has a non-finite position, velocity or density (rho = " << std::to_string(s.rho[i]) << ")";
  } else if (!(ratio >= limits.density_min_ratio && ratio <= limits.density_max_ratio)) {
    m << "has density " << s.rho[i] << " kg/m^3, " << ratio << " rho0, outside [" << limits.density_min_ratio << ", "
      << limits.density_max_ratio << "] rho0";
  } else {
    detail::out_of_bounds(s, i, limits, allowed, tank, to_body, b);
    m << "has left the tank: body-frame position (" << b.x << ", " << b.y << ") m is more than 2h = " << limits.margin
      << " m outside the tank's bounding box";
  }
  m << " at t = " << t << " s";
  throw Unstable(m.str());
}

}  // namespace sloshwing::fuel_sph

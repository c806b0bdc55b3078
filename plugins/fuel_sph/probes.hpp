#pragma once
// What a gauge in a tank would read, from the particles of the committed state: the pressure at
// a point, the height of the free surface above an abscissa, the fluid's extent and its centre
// of mass. All
// positions are in the tank's (body) frame, so a probe moves with the tank. The sums run over
// every particle (a probe is read once per coupled step, against thousands of pair sums per
// step), serially, so that they are reproducible bit for bit.
#include "equation_of_state.hpp"
#include "kernel.hpp"
#include "particles.hpp"
#include "tank_geometry.hpp"

#include <sloshwing/motion.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sloshwing::fuel_sph {

// Body-frame position of particle i at the tank pose.
inline Point body_position(const Particles& s, std::size_t i, const Motion& pose) {
  const Arm a = rotate_nose_up(-pose.theta, s.x[i] - pose.x, s.y[i] - pose.y);
  return {a.x, a.y};
}

// Pressure at body-frame point p: the kernel-weighted (Shepard) average of the pressures of the
// particles within 2h, wall particles included, so that a probe on a wall or near the floor reads
// the pressure continued into the wall rather than an average of the fluid on one side of it (at
// half a spacing above the floor that one-sided average read 3 % low in a tank at rest). Zero
// where no fluid is within 2h.
inline double probe_pressure(const Particles& s, const WendlandKernel& w, const TaitEquation& eos, double mass,
                             const Motion& pose, Point p) {
  double sum_w = 0, sum_p = 0, fluid_w = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Point b = body_position(s, i, pose);
    const double wi = mass / s.rho[i] * w.value(std::hypot(b.x - p.x, b.y - p.y));
    sum_w += wi;
    sum_p += wi * eos.pressure(s.rho[i]);
    if (s.is_fluid(i)) fluid_w += wi;
  }
  return fluid_w > 0 ? sum_p / sum_w : 0.0;
}

// Height (body-frame y) of the free surface above body-frame abscissa x: the highest point of the
// vertical line where the fluid fills at least half of the part of the kernel support inside the
// tank, i.e. sum_f V_f W >= 0.5 (1 - sum_w V_w W) with V = m / rho for fluid and dx^2 for wall
// particles, the walls filling the support outside the tank. On a flat surface that is the
// continuum surface, half a spacing above the top row; it needs no special case at a wall. The
// line is searched downwards from 2h above the highest fluid particle near it, in steps of a
// quarter spacing, then by bisection. The bottom of the tank where no fluid is near the line.
inline double probe_level(const Particles& s, const WendlandKernel& w, double mass, double dx, const Motion& pose,
                          double x, const Box& tank) {
  struct Near {
    Point b;
    double volume;
    bool fluid;
  };
  std::vector<Near> strip;
  double top = -INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Point b = body_position(s, i, pose);
    if (std::abs(b.x - x) >= w.support()) continue;
    const bool fluid = s.is_fluid(i);
    strip.push_back({b, fluid ? mass / s.rho[i] : dx * dx, fluid});
    if (fluid && std::abs(b.x - x) < w.h()) top = std::max(top, b.y);
  }
  if (!(top > -INFINITY)) return tank.y_min;
  auto wet = [&](double y) {
    double fluid = 0, wall = 0;
    for (const Near& n : strip) {
      const double v = n.volume * w.value(std::hypot(n.b.x - x, n.b.y - y));
      (n.fluid ? fluid : wall) += v;
    }
    return fluid >= 0.5 * (1.0 - wall);
  };
  double hi = top + w.support(), lo = hi;
  while (!wet(lo)) {
    hi = lo;
    lo -= 0.25 * dx;
    if (lo < tank.y_min) return tank.y_min;
  }
  for (int k = 0; k < 20 && hi - lo > 1e-6 * dx; ++k) {
    const double mid = 0.5 * (lo + hi);
    (wet(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Body-frame bounding box of the fluid: its leading edges (a dam-break surge front is x_max).
inline Box fluid_extent(const Particles& s, const Motion& pose) {
  Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (std::size_t i = 0; i < s.fluid_count; ++i) {
    const Point p = body_position(s, i, pose);
    b.x_min = std::min(b.x_min, p.x);
    b.x_max = std::max(b.x_max, p.x);
    b.y_min = std::min(b.y_min, p.y);
    b.y_max = std::max(b.y_max, p.y);
  }
  return b;
}

// Body-frame centre of mass of the fluid (every fluid particle has the same mass).
inline Point fluid_centre_of_mass(const Particles& s, const Motion& pose) {
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < s.fluid_count; ++i) {
    const Point b = body_position(s, i, pose);
    sx += b.x;
    sy += b.y;
  }
  const double n = static_cast<double>(s.fluid_count);
  return {sx / n, sy / n};
}

}  // namespace sloshwing::fuel_sph

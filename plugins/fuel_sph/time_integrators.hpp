#pragma once
// One SPH substep from t to t + dt. On entry the particle state and its rates are those at t; on
// return the state is that at t + dt and the wall rates hold the fluid's force on the walls at
// t + dt. place_walls(particles, s) puts the wall particles (positions and velocities) at the
// tank's pose at t + s dt, 0 < s <= 1.
//
// Dynamic wall densities follow the same update as fluid densities, then are kept at or above
// rho0: a wall particle below rho0 would have a negative pressure and pull the fluid onto the wall
// (the usual guard for dynamic boundary particles; it only removes compression energy).
// Extrapolated walls have a zero density rate here; the solver sets their densities from the
// fluid after each substep.
#include "sph_equations.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing::fuel_sph {

struct SubstepReport {
  PairCounts pairs;
  int iterations = 1;
  bool converged = true;
};

// The paper's integrator (section 2.2, Eqs. 18-19): Newmark-beta with gamma = 1/2, beta = 1/4 on
// positions and velocities, and the same trapezoidal rule on the densities,
//   v1 = v0 + dt/2 (a0 + a1),  x1 = x0 + dt v0 + dt^2/4 (a0 + a1),  rho1 = rho0 + dt/2 (r0 + r1),
// made implicit in a1 and r1 and solved by fixed-point iteration: starting from a1 = a0, evaluate
// the rates at the new state until an iteration moves no particle by more than
// `tolerance` * dx and changes no density by more than `tolerance` * rho0. At the acoustic CFL
// limit a tank at rest took 2 passes for 1e-6, 3-4 for 1e-8 and 6 for 1e-10.
class NewmarkIntegrator {
 public:
  NewmarkIntegrator(double tolerance, int max_iterations, double dx)
      : tolerance_(tolerance), max_iterations_(max_iterations), dx_(dx) {}

  template <class PlaceWalls>
  SubstepReport step(Particles& s, double dt, SphEquations& equations, const Box& domain, PlaceWalls&& place_walls) {
    place_walls(s, 1.0);
    start_ = s;
    const double rho0 = equations.physics().eos.reference_density();
    SubstepReport report;
    report.converged = false;
    for (int k = 1; k <= max_iterations_; ++k) {
      update(s, dt, rho0);
      report.pairs = equations.evaluate(s, domain, next_);
      const double change = largest_change(s, dt, rho0);
      std::swap(s.rates, next_);
      report.iterations = k;
      if (change <= tolerance_) {
        report.converged = true;
        break;
      }
    }
    update(s, dt, rho0);  // the state consistent with the last rates
    return report;
  }

 private:
  void update(Particles& s, double dt, double rho0) const {
    const double half = 0.5 * dt, quarter_dt2 = 0.25 * dt * dt;
    const Particles& o = start_;
    const std::size_t n = s.size(), nf = s.fluid_count;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (i < nf) {
        const double sax = o.rates.ax[i] + s.rates.ax[i], say = o.rates.ay[i] + s.rates.ay[i];
        s.x[i] = o.x[i] + dt * o.vx[i] + quarter_dt2 * sax;
        s.y[i] = o.y[i] + dt * o.vy[i] + quarter_dt2 * say;
        s.vx[i] = o.vx[i] + half * sax;
        s.vy[i] = o.vy[i] + half * say;
        s.rho[i] = o.rho[i] + half * (o.rates.drho[i] + s.rates.drho[i]);
      } else {
        s.rho[i] = std::max(rho0, o.rho[i] + half * (o.rates.drho[i] + s.rates.drho[i]));
      }
    }
  }

  // The change the new rates make to the state, relative to dx and rho0.
  double largest_change(const Particles& s, double dt, double rho0) const {
    const std::size_t n = s.size(), nf = s.fluid_count;
    double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (std::size_t i = 0; i < n; ++i) {
      double c = 0.5 * dt * std::abs(next_.drho[i] - s.rates.drho[i]) / rho0;
      if (i < nf)
        c = std::max(c, 0.25 * dt * dt * std::hypot(next_.ax[i] - s.rates.ax[i], next_.ay[i] - s.rates.ay[i]) / dx_);
      worst = std::max(worst, c);
    }
    return worst;
  }

  double tolerance_;
  int max_iterations_;
  double dx_;
  Particles start_;
  Rates next_;
};

// Explicit kick-drift-kick (velocity Verlet) with the density drifted like the positions, at
// the half step (the arrangement of Adami, Hu & Adams 2013):
//   v(1/2) = v0 + dt/2 a0,  x(1/2) = x0 + dt/2 v(1/2),
//   rho1 = rho0 + dt r(x(1/2), v(1/2)),  x1 = x(1/2) + dt/2 v(1/2),
//   v1 = v(1/2) + dt/2 a(x1, rho1).
// Kicking the density together with the velocity instead (both from the old rates) would turn the
// acoustic oscillation between density and velocity into a forward-Euler step, which gains energy
// every step; drifting it with the half-step velocity keeps the scheme symplectic for the
// pressure part. The viscous term needs velocities at t + dt, predicted as v(1/2) + dt/2 a0. Two
// neighbour passes (continuity at the half step, momentum at the end), cheaper than the two to
// four full passes of an iterated Newmark substep.
class SymplecticIntegrator {
 public:
  template <class PlaceWalls>
  SubstepReport step(Particles& s, double dt, SphEquations& equations, const Box& domain, PlaceWalls&& place_walls) {
    const double half = 0.5 * dt;
    const double rho0 = equations.physics().eos.reference_density();
    const std::size_t n = s.size(), nf = s.fluid_count;
    half_vx_.resize(nf);
    half_vy_.resize(nf);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nf; ++i) {
      s.vx[i] += half * s.rates.ax[i];
      s.vy[i] += half * s.rates.ay[i];
      s.x[i] += half * s.vx[i];
      s.y[i] += half * s.vy[i];
    }
    place_walls(s, 0.5);
    equations.evaluate(s, domain, s.rates, SphEquations::Terms::continuity);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      s.rho[i] += dt * s.rates.drho[i];
      if (i < nf) {
        s.x[i] += half * s.vx[i];
        s.y[i] += half * s.vy[i];
        half_vx_[i] = s.vx[i];
        half_vy_[i] = s.vy[i];
        s.vx[i] += half * s.rates.ax[i];
        s.vy[i] += half * s.rates.ay[i];
      } else {
        s.rho[i] = std::max(rho0, s.rho[i]);
      }
    }
    place_walls(s, 1.0);
    SubstepReport report;
    report.pairs = equations.evaluate(s, domain, s.rates, SphEquations::Terms::momentum);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nf; ++i) {
      s.vx[i] = half_vx_[i] + half * s.rates.ax[i];
      s.vy[i] = half_vy_[i] + half * s.rates.ay[i];
    }
    return report;
  }

 private:
  std::vector<double> half_vx_, half_vy_;
};

}  // namespace sloshwing::fuel_sph

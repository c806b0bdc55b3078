#pragma once
// The perfect gas of the Euler solver and its fluxes, in solver units: free-stream density 1,
// free-stream speed of sound 1, lengths in chords. So the free-stream pressure is 1/gamma, velocities
// are Mach numbers and time runs in chords per speed of sound.
#include <array>
#include <cmath>

namespace sloshwing::aero_euler {

inline constexpr double gamma_gas = 1.4;

using Conserved = std::array<double, 4>;  // rho, rho u, rho v, rho E

struct Primitive {
  double rho = 1, u = 0, v = 0, p = 1 / gamma_gas;
};

inline Primitive primitive(const Conserved& U) {
  Primitive w;
  const double per_mass = 1 / U[0];  // one division instead of two
  w.rho = U[0];
  w.u = U[1] * per_mass;
  w.v = U[2] * per_mass;
  w.p = (gamma_gas - 1) * (U[3] - 0.5 * (U[1] * w.u + U[2] * w.v));
  return w;
}

inline Conserved conserved(const Primitive& w) {
  return {w.rho, w.rho * w.u, w.rho * w.v, w.p / (gamma_gas - 1) + 0.5 * w.rho * (w.u * w.u + w.v * w.v)};
}

// A state with positive density and pressure, all of it finite.
inline bool physical(const Conserved& U) {
  if (!(U[0] > 0) || !std::isfinite(U[1]) || !std::isfinite(U[2]) || !std::isfinite(U[3])) return false;
  const Primitive w = primitive(U);
  return w.p > 0 && std::isfinite(U[0]);
}

inline double sound_speed(const Primitive& w) { return std::sqrt(gamma_gas * w.p / w.rho); }

// The free stream at Mach number M, flowing in +x.
inline Primitive free_stream(double mach) { return {1.0, mach, 0.0, 1.0 / gamma_gas}; }

// Flux of the state (w, rho E) through a face of area vector S = (sx, sy) (normal times length)
// that moves with the grid, vg = v_grid . S: the arbitrary Lagrangian-Eulerian flux F(U).S - U vg,
// which carries mass only with the velocity relative to the face.
inline Conserved ale_flux(const Primitive& w, double rhoE, double sx, double sy, double vg) {
  const double qn = w.u * sx + w.v * sy, relative = qn - vg;
  return {w.rho * relative, w.rho * w.u * relative + w.p * sx, w.rho * w.v * relative + w.p * sy,
          rhoE * relative + w.p * qn};
}

}  // namespace sloshwing::aero_euler

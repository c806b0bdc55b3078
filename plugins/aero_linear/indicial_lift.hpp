#pragma once
// Linear unsteady thin-aerofoil aerodynamics in the time domain (Leishman, Principles of
// Helicopter Aerodynamics, ch. 8; Bisplinghoff, Ashley & Halfman, ch. 5).
//
// Section of semichord b in a stream U, density rho, pitching about the elastic axis at a
// semichords aft of mid-chord. Plunge h positive DOWN, pitch alpha nose-up; lift L positive up,
// moment M nose-up about the elastic axis (Theodorsen's convention):
//
//   L = pi rho b^2 (h'' + U alpha' - b a alpha'')                         non-circulatory
//     + 2 pi rho U b  Q_eff                                               circulatory
//   M = pi rho b^2 [b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'']
//     + 2 pi rho U b^2 (a + 1/2) Q_eff
//
// Q = h' + U alpha + b (1/2 - a) alpha' is the downwash at the three-quarter chord and Q_eff its
// lagged value through Wagner's function phi(s), s = U t / b. With R.T. Jones's approximation
// phi(s) = 1 - A1 exp(-b1 s) - A2 exp(-b2 s) the lag is two states z_i with
//   dz_i/dt = Q - b_i (U/b) z_i,   Q_eff = (1 - A1 - A2) Q + (U/b)(A1 b1 z1 + A2 b2 z2),
// which reproduces phi exactly for a step in Q (z_i(0) = 0) and the Duhamel integral in general.
//
// Compressibility (option): the circulatory lift is scaled by 1/beta, beta = sqrt(1 - M^2)
// (Prandtl-Glauert), and the indicial exponents by beta^2, as in Leishman's compressible form of
// the Jones function. The non-circulatory terms are left incompressible: their exact compressible
// form decays within a few chord-lengths of travel and matters little for flutter.
#include <sloshwing/toolkit/theodorsen.hpp>

#include <array>
#include <cmath>

namespace sloshwing::aero_linear {

struct FlowScales {
  double semichord = 1, speed = 1, density = 1, elastic_axis = 0;  // b, U, rho, a
  double beta = 1;                                                 // sqrt(1 - M^2); 1 when incompressible
};

// R.T. Jones's (1940) two-exponential fit of Wagner's function, the toolkit's, whose frequency
// response is the Theodorsen function `sloshwing flutter --theodorsen jones` uses.
using sloshwing::WagnerApproximation;

// The kinematics the loads depend on, in the section's convention (h down, alpha nose-up).
struct SectionKinematics {
  double h_dot = 0, h_ddot = 0, alpha = 0, alpha_dot = 0, alpha_ddot = 0;
};

struct SectionLoads {
  double lift = 0, moment = 0;  // up; nose-up about the elastic axis
};

class IndicialLift {
 public:
  using Lag = std::array<double, 2>;  // z1, z2 [m]

  IndicialLift() = default;
  IndicialLift(FlowScales f, WagnerApproximation w) : f_(f), w_(w) {}

  double downwash(const SectionKinematics& k) const {
    return k.h_dot + f_.speed * k.alpha + f_.semichord * (0.5 - f_.elastic_axis) * k.alpha_dot;
  }
  // Decay rates of the two lag states [1/s].
  std::array<double, 2> rates() const {
    const double s = f_.speed / f_.semichord * f_.beta * f_.beta;
    return {w_.b1 * s, w_.b2 * s};
  }

  // The lag states of a flow that has been steady at downwash Q forever (dz/dt = 0).
  Lag steady(double Q) const {
    const auto r = rates();
    return {Q / r[0], Q / r[1]};
  }

  // Lag states after dt, with the downwash varying linearly from Q0 to Q1: the exact solution of
  // dz/dt = Q(t) - r z for linear Q, so the only time error is that of the kinematics.
  Lag advance(const Lag& z, double Q0, double Q1, double dt) const {
    const auto r = rates();
    Lag out;
    for (int i = 0; i < 2; ++i) {
      const double x = r[i] * dt, e = std::exp(-x);
      // (1 - e^-x)/x and (x - 1 + e^-x)/x^2, by series for small x where they cancel.
      const double f1 = x < 1e-4 ? 1 - x / 2 + x * x / 6 : (1 - e) / x;
      const double f2 = x < 1e-4 ? 0.5 - x / 6 + x * x / 24 : (x - 1 + e) / (x * x);
      out[i] = e * z[i] + dt * (Q0 * f1 + (Q1 - Q0) * f2);
    }
    return out;
  }

  double effective_downwash(double Q, const Lag& z) const {
    const auto r = rates();
    return (1 - w_.A1 - w_.A2) * Q + w_.A1 * r[0] * z[0] + w_.A2 * r[1] * z[1];
  }

  SectionLoads loads(const SectionKinematics& k, const Lag& z) const {
    const double b = f_.semichord, U = f_.speed, rho = f_.density, a = f_.elastic_axis;
    const double pi = 3.14159265358979323846;
    const double q_eff = effective_downwash(downwash(k), z) / f_.beta;
    SectionLoads l;
    l.lift = pi * rho * b * b * (k.h_ddot + U * k.alpha_dot - b * a * k.alpha_ddot) + 2 * pi * rho * U * b * q_eff;
    l.moment = pi * rho * b * b *
                   (b * a * k.h_ddot - U * b * (0.5 - a) * k.alpha_dot - b * b * (0.125 + a * a) * k.alpha_ddot) +
               2 * pi * rho * U * b * b * (a + 0.5) * q_eff;
    return l;
  }

  const FlowScales& flow() const { return f_; }

 private:
  FlowScales f_;
  WagnerApproximation w_;
};

}  // namespace sloshwing::aero_linear

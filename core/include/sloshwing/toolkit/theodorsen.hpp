#pragma once
// Unsteady thin-aerofoil theory's two descriptions of the lag of the circulatory lift, in one
// place for the time-domain aero_linear plugin and the frequency-domain `sloshwing flutter`:
//
// - Wagner's indicial function phi(s), s = U t / b, and R. T. Jones's two-exponential fit of it
//   (NACA Report 681, 1940): phi(s) ~ 1 - A1 e^(-b1 s) - A2 e^(-b2 s);
// - Theodorsen's function C(k) = F(k) + i G(k) for harmonic motion at reduced frequency
//   k = w b / U (Theodorsen, NACA Report 496, 1935; Bisplinghoff, Ashley & Halfman, Aeroelasticity,
//   1955, ch. 5), exact, or as the frequency response of Jones's phi, so that a flutter speed
//   computed with it is the one a time-domain model built on that phi should reproduce.
#include <cmath>
#include <complex>

namespace sloshwing {

// R. T. Jones (1940) two-exponential fit of Wagner's function.
struct WagnerApproximation {
  double A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.3;
};

// C(k) = H1(k) / (H1(k) + i H0(k)) with the Hankel functions of the second kind H_n = J_n - i Y_n.
// C(0) = 1 (quasi-steady flow), C(k) -> 1/2 as k -> infinity; C(-k) = conj(C(k)).
inline std::complex<double> theodorsen_exact(double k) {
  if (k < 0) return std::conj(theodorsen_exact(-k));
  // Y_n is singular at 0, but C tends to 1 there; below 1e-12 C differs from 1 by less than 1e-11.
  if (k < 1e-12) return 1.0;
  const std::complex<double> i(0, 1);
  const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return h1 / (h1 + i * h0);
}

// The frequency response of the fitted phi: C(k) ~ 1 - A1 ik/(ik + b1) - A2 ik/(ik + b2).
inline std::complex<double> theodorsen_of(const WagnerApproximation& w, double k) {
  const std::complex<double> ik(0, k);
  return 1.0 - w.A1 * ik / (ik + w.b1) - w.A2 * ik / (ik + w.b2);
}

inline std::complex<double> theodorsen_jones(double k) { return theodorsen_of(WagnerApproximation{}, k); }

}  // namespace sloshwing

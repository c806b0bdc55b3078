#pragma once
// Theodorsen's unsteady loads on the typical section in harmonic motion (Hodges & Pierce,
// Introduction to Structural Dynamics and Aeroelasticity, ch. 5; Bisplinghoff, Ashley & Halfman),
// h positive down, lift L positive up, moment M nose-up about the elastic axis:
//
//   L = pi rho b^2 (h'' + U alpha' - b a alpha'') + 2 pi rho U b C(k) [h' + U alpha + b (1/2 - a) alpha']
//   M = pi rho b^2 [b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'']
//       + 2 pi rho U b^2 (a + 1/2) C(k) [h' + U alpha + b (1/2 - a) alpha']
//
// (' = d/dt, h dimensional here). In reduced time s = U t / b with motion ~ exp(i k s) they become
// {-L / (rho U^2 b), M / (rho U^2 b^2)} = Q(k) {h/b, alpha}, and the structure of
// the section (linear_section.hpp) sees the generalised force F = f_s V^2 / (mu pi) Q(k) q,
// V = U / (b w_a), f_s its aero_force_factor.
#include "flutter/typical_section.hpp"

#include <sloshwing/toolkit/theodorsen.hpp>

#include <Eigen/Core>

namespace sloshwing::flutter {

// Theodorsen's function exact, or R. T. Jones's approximation of it (the aero_linear plugin's).
enum class TheodorsenModel { exact, jones };
std::complex<double> theodorsen(double k, TheodorsenModel model);
const char* theodorsen_model_name(TheodorsenModel model);

enum class Compressibility { none, prandtl_glauert };

struct AeroOptions {
  TheodorsenModel theodorsen = TheodorsenModel::exact;
  // Prandtl-Glauert, applied as the time-domain aero_linear plugin applies it (Leishman, Principles
  // of Helicopter Aerodynamics, ch. 8), so that the two compare like for like: the circulatory terms
  // (those with C) are divided by beta = sqrt(1 - M^2), the subsonic scaling of the lift slope
  // 2 pi / beta, and their indicial response is stretched in reduced time by 1 / beta^2 (phi(beta^2 s)),
  // which in the frequency domain is C(k / beta^2). It is an approximation for low subsonic Mach numbers: the
  // noncirculatory (apparent mass) terms stay incompressible and nothing transonic (shocks, the
  // flutter dip) is represented.
  Compressibility compressibility = Compressibility::none;
  double mach = 0;  // free-stream Mach number, [0, 1); used by prandtl_glauert only
};

const char* compressibility_name(Compressibility c);

// beta = sqrt(1 - M^2) for Prandtl-Glauert, 1 without compressibility. Throws
// std::invalid_argument for Mach numbers outside [0, 1), where the correction has no meaning.
double prandtl_glauert_beta(const AeroOptions& aero);

// The circulatory lag the loads use: C(k) incompressible, C(k / beta^2) / beta with Prandtl-Glauert.
std::complex<double> circulatory_lag(double k, const AeroOptions& aero);

// Q(k) for an elastic axis a (semichords aft of mid-chord), k >= 0.
Eigen::Matrix2cd aerodynamic_matrix(double elastic_axis, double k, const AeroOptions& aero);

// f_s V^2 / (mu pi) Q(k): the aerodynamic forces of the non-dimensional equations, per unit q.
Eigen::Matrix2cd aerodynamic_stiffness(const TypicalSection& section, const AeroOptions& aero, double speed_index,
                                       double k);

}  // namespace sloshwing::flutter

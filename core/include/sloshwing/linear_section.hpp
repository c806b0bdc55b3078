#pragma once
// The linear equations of a two-degree-of-freedom pitch-plunge section, as a structure plugin states
// them for analysis in the frequency domain (`sloshwing flutter`, the p-k method):
//
//   M q'' + C q' + K q = F,   q = (h/b, alpha),   ' = d/dtau,   tau = omega_alpha t,
//
// h the plunge of the elastic axis, positive DOWN, b the semichord, alpha the pitch, nose-up. The
// matrices are non-dimensional, normalised by a reference mass m_M per unit span (the dry mass of
// a fuelled section) and by omega_alpha. The aerodynamic generalised force of Theodorsen's loads is
//
//   F = aero_force_factor V^2 / (mu pi) Q(k) q,   V = U / (b omega_alpha),
//
// with mu = m / (pi rho b^2) for the mass m that the speed index refers to and aero_force_factor
// = m / m_M (1 when the two are the same; f_s of a section whose fuel totals are held fixed).
#include <array>

namespace sloshwing {

struct LinearSection {
  // Row-major 2 x 2 matrices in q = (h/b, alpha).
  std::array<double, 4> mass{1, 0, 0, 1};
  std::array<double, 4> damping{0, 0, 0, 0};
  std::array<double, 4> stiffness{1, 0, 0, 1};
  double mass_ratio = 1;         // mu
  double aero_force_factor = 1;  // m / m_M
};

}  // namespace sloshwing

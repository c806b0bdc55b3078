#pragma once
// The equivalent mechanical model of liquid in a 2-D rectangular tank, from linear potential
// theory (Graham & Rodriguez 1952; Abramson, NASA SP-106, 1966, ch. 6; Ibrahim, Liquid Sloshing
// Dynamics, 2005, ch. 6). Tank width L, liquid depth h, density rho, gravity g; heights are
// measured upwards from the undisturbed free surface, so every height here is negative.
//
// Only the modes antisymmetric about the tank's centre line feel lateral or pitching motion:
//   k_n = (2n - 1) pi / L,   omega_n^2 = g k_n tanh(k_n h)
//   m_n = 8 rho tanh(k_n h) / (L k_n^3),  i.e.  m_n / m_f = 8 tanh(k_n h) / ((2n - 1)^2 pi^2 k_n h)
//   H_n = -(2 / k_n) tanh(k_n h / 2)                  height of the mode mass
// Each mode is a mass m_n on a spring m_n omega_n^2, sliding along the tank's floor direction at
// height H_n and driven by the tank's acceleration and the component of gravity along that
// direction. With these values its force and moment on the tank equal those of the potential-flow
// mode for translation and for pitch alike (derived by matching the pressure force and the rate of
// change of the liquid's angular momentum term by term; the two excitations give the same H_n).
//
// The rest of the liquid is one rigid body: the impulsive liquid (the flow with the free surface
// held at zero potential) plus the omitted modes n > N, each of which, below its own frequency,
// moves with the tank like a point mass at z_n = H_n + g / omega_n^2 = (2 sech(k_n h) - 1) /
// (k_n tanh(k_n h)). Summing them gives
//   m_0       = m_f - sum_{n<=N} m_n
//   m_0 H_0   = -m_f h / 2 - sum_{n<=N} m_n H_n + R_N,  R_N = sum_{n>N} m_n g / omega_n^2
//   I_0 + m_0 H_0^2 = rho J + sum_{n>N} m_n z_n^2,
//   J = L h^3 / 3 - h L^3 / 4 + sum_{all n} 32 tanh(k_n h) / (L k_n^5)
// where rho J is the impulsive liquid's moment of inertia about the free-surface centre.
// R_N is what makes the model exact for a slowly tilted or accelerated tank whatever N: the free
// surface stays level and the liquid's centre of mass moves to the metacentric position
// (sum_{all n} m_n g / omega_n^2 = m_f L^2 / (12 h)). It also means the model's masses at rest
// put the centre of mass R_N / m_f above the liquid's (under 1e-3 L^2 / (12 h) for N = 3): the
// static sag of the omitted modes, which a rigid point cannot carry.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sloshwing::fuel_pendulum {

struct SloshMode {
  int n = 1;              // 1, 2, ...: the (2n - 1)-th half wave across the tank
  double wavenumber = 0;  // k_n [1/m]
  double omega = 0;       // natural frequency [rad/s]
  double mass = 0;        // m_n [kg/m]
  double height = 0;      // H_n: height of the mode mass above the free surface [m] (negative)
};

struct EquivalentModel {
  double liquid_mass = 0;  // m_f = rho L h [kg/m]
  std::vector<SloshMode> modes;
  double fixed_mass = 0;     // m_0 [kg/m]
  double fixed_height = 0;   // H_0: above the free surface [m]
  double fixed_inertia = 0;  // I_0: about the fixed mass's own point [kg m^2/m]
};

inline double slosh_wavenumber(int n, double width) { return (2 * n - 1) * std::numbers::pi / width; }

inline double slosh_frequency(int n, double width, double depth, double gravity) {
  const double k = slosh_wavenumber(n, width);
  return std::sqrt(gravity * k * std::tanh(k * depth));
}

// m_n / m_f.
inline double slosh_mass_fraction(int n, double width, double depth) {
  const double kh = slosh_wavenumber(n, width) * depth;
  const double odd = 2 * n - 1;
  return 8 * std::tanh(kh) / (odd * odd * std::numbers::pi * std::numbers::pi * kh);
}

inline double slosh_mass_height(int n, double width, double depth) {
  const double k = slosh_wavenumber(n, width);
  return -2 * std::tanh(0.5 * k * depth) / k;
}

// z_n: where mode n acts when it follows the tank quasi-statically (its mass plus the shift of its
// weight as the surface stays level). g / omega_n^2 = 1 / (k tanh kh) does not depend on g.
inline double quasi_static_height(int n, double width, double depth) {
  const double kh = slosh_wavenumber(n, width) * depth;
  return (2 / std::cosh(kh) - 1) / (slosh_wavenumber(n, width) * std::tanh(kh));
}

namespace detail {
// Sums f(n) over n = first..last from the small end up, which keeps the rounding of these
// series (terms falling like (2n - 1)^-5) at the level of the total.
template <class F>
double sum_down(int first, int last, F f) {
  double s = 0;
  for (int n = last; n >= first; --n) s += f(n);
  return s;
}
// Terms beyond this index change the series below by less than 1e-22 of their value.
inline constexpr int series_terms = 200000;
}  // namespace detail

// The model with the first `mode_count` modes. Requires width, depth, density > 0, mode_count >= 1.
inline EquivalentModel equivalent_model(double width, double depth, double density, double gravity, int mode_count) {
  const double L = width, h = depth, rho = density;
  EquivalentModel e;
  e.liquid_mass = rho * L * h;
  double modal_mass = 0, modal_moment = 0, modal_compliance = 0;  // sums over the retained modes
  for (int n = 1; n <= mode_count; ++n) {
    SloshMode m;
    m.n = n;
    m.wavenumber = slosh_wavenumber(n, L);
    m.omega = slosh_frequency(n, L, h, gravity);
    m.mass = e.liquid_mass * slosh_mass_fraction(n, L, h);
    m.height = slosh_mass_height(n, L, h);
    modal_mass += m.mass;
    modal_moment += m.mass * m.height;
    modal_compliance += m.mass / (m.wavenumber * std::tanh(m.wavenumber * h));  // m_n g / omega_n^2
    e.modes.push_back(m);
  }
  e.fixed_mass = e.liquid_mass - modal_mass;

  // R_N from the closed sum over all modes, sum m_n g / omega_n^2 = 8 rho sum 1/(L k_n^4) = rho L^3 / 12.
  const double omitted_compliance = rho * L * L * L / 12 - modal_compliance;
  const double first_moment = -e.liquid_mass * h / 2 - modal_moment + omitted_compliance;
  e.fixed_height = first_moment / e.fixed_mass;

  const double impulsive_series = detail::sum_down(1, detail::series_terms, [&](int n) {
    const double k = slosh_wavenumber(n, L);
    return 32 * std::tanh(k * h) / (L * std::pow(k, 5));
  });
  const double impulsive_inertia = rho * (L * h * h * h / 3 - h * L * L * L / 4 + impulsive_series);
  const double omitted_inertia = detail::sum_down(mode_count + 1, detail::series_terms, [&](int n) {
    const double z = quasi_static_height(n, L, h);
    return e.liquid_mass * slosh_mass_fraction(n, L, h) * z * z;
  });
  e.fixed_inertia = impulsive_inertia + omitted_inertia - e.fixed_mass * e.fixed_height * e.fixed_height;
  return e;
}

}  // namespace sloshwing::fuel_pendulum

#pragma once
// The 2-DOF pitch-plunge typical section of Isogai (1979), non-dimensional as in Alonso & Jameson
// (1994) and Hall et al. (2015), Eqs. 21-22:
//
//   [1  x_a ] {h}''   + f_s [(w_h/w_a)^2  0   ] {h}   = {F_h}
//   [x_a r_a^2] {a}''        [0          r_a^2] {a}     {F_a}
//
// tau = w_a t, h = plunge / b, POSITIVE DOWN; alpha nose-up. The mass matrix is normalised by the
// dry mass m_d; with fuel, f_s = (m_d + m_f) / m_d scales the stiffness, because the mass ratio
// mu and the speed index V_f = U / (b w_a sqrt(mu)) refer to the total mass m_d + m_f.
// The forcing comes from the SI loads at the coupling interface (lift Fy up, moment Mz nose-up
// about the elastic axis):  F_h = -Fy / (m_d b w_a^2),  F_a = Mz / (m_d b^2 w_a^2).
// For aerodynamic loads this is exactly f_s (V_f^2/pi) {-C_l, 2 C_m} with C_m on the chord 2b.
#include <sloshwing/motion.hpp>
#include <sloshwing/toolkit/section_parameters.hpp>
#include <sloshwing/toolkit/newmark.hpp>

#include <cmath>

namespace sloshwing::pitch_plunge {


// The section parameters are the SDK's (shared with the p-k solver).
using sloshwing::SectionParameters;

// Dimensional scales of the section.
struct SectionScales {
  double semichord;    // b [m]
  double omega_alpha;  // w_a [rad/s]
  double dry_mass;     // m_d [kg/m]
};

// The non-dimensional matrices of the section: mass normalised by the dry mass m_d, time by
// omega_alpha. With fuel whose totals are given (the paper's choice), the mass matrix is the dry
// section's and the springs are those of the total system; see fuelled_matrices below.
struct SectionMatrices {
  double x_alpha = 1.8, r_alpha_sq = 3.48;  // the structure's own static imbalance and inertia
  double k_h = 1, k_alpha = 3.48;           // plunge and pitch stiffnesses
  double m_h = 1, m_alpha = 3.48;           // the masses the damping ratios refer to
  double zeta_h = 0, zeta_alpha = 0;

  // The parameters as given: x_alpha, r_alpha^2 of the dry section, f_s by hand.
  static SectionMatrices of(const SectionParameters& p) {
    SectionMatrices m;
    m.x_alpha = p.static_imbalance;
    m.r_alpha_sq = p.radius_of_gyration_sq;
    m.k_h = p.fuel_mass_factor * p.frequency_ratio * p.frequency_ratio;
    m.k_alpha = p.fuel_mass_factor * p.radius_of_gyration_sq;
    m.m_h = 1;
    m.m_alpha = p.radius_of_gyration_sq;
    m.zeta_h = p.damping_ratio_h;
    m.zeta_alpha = p.damping_ratio_alpha;
    return m;
  }
};

// The dry section of a total (wing plus fuel at rest) whose mu, x_alpha and r_alpha^2 are `total`:
// m_d = M - m_f, S_d = S - m_f x_f, I_d = I - I_f (the fuel's inertia about the elastic axis), so
// that frozen fuel gives back exactly the total system, whose springs the section keeps
// (K_h = M w_h^2, K_alpha = I w_alpha^2). In units of m_d: f_s = M / m_d,
//   x_d = f_s x_alpha - (f_s - 1) x_f / b,  r_d^2 = f_s r_alpha^2 - I_f / (m_d b^2),
//   k_h = f_s (w_h/w_a)^2,  k_alpha = f_s r_alpha^2;
// damping ratios refer to the total's uncoupled modes. `fuel_mass` etc. are the sums over the
// fuel plugins; `total_mass` is mu pi rho b^2.
struct FuelledSection {
  SectionMatrices matrices;
  double fuel_mass_factor = 1;  // f_s
  double dry_mass = 0;          // [kg/m]
};
inline FuelledSection fuelled_matrices(const SectionParameters& total, double total_mass, double b, double fuel_mass,
                                       double fuel_moment_x, double fuel_inertia) {
  FuelledSection f;
  f.dry_mass = total_mass - fuel_mass;
  const double fs = total_mass / f.dry_mass, md = f.dry_mass;
  f.fuel_mass_factor = fs;
  SectionMatrices& m = f.matrices;
  m.x_alpha = fs * total.static_imbalance - fuel_moment_x / (md * b);
  m.r_alpha_sq = fs * total.radius_of_gyration_sq - fuel_inertia / (md * b * b);
  m.k_h = fs * total.frequency_ratio * total.frequency_ratio;
  m.k_alpha = fs * total.radius_of_gyration_sq;
  m.m_h = fs;
  m.m_alpha = fs * total.radius_of_gyration_sq;
  m.zeta_h = total.damping_ratio_h;
  m.zeta_alpha = total.damping_ratio_alpha;
  return f;
}

class Section {
 public:
  using Integrator = NewmarkLinear<2>;
  using Vector = Integrator::Vector;
  using State = Integrator::State;  // q = (h, alpha), derivatives with respect to tau

  Section() = default;
  Section(const SectionParameters& p, const SectionScales& s) : Section(SectionMatrices::of(p), s) {}
  Section(const SectionMatrices& p, const SectionScales& s) : scales_(s) {
    Integrator::Matrix M, C, K;
    M << 1, p.x_alpha, p.x_alpha, p.r_alpha_sq;
    K << p.k_h, 0, 0, p.k_alpha;
    C << 2 * p.zeta_h * std::sqrt(p.k_h * p.m_h), 0, 0, 2 * p.zeta_alpha * std::sqrt(p.k_alpha * p.m_alpha);
    integrator_ = Integrator(M, C, K);
  }

  Vector forcing(const Loads& l) const {
    const double b = scales_.semichord, w = scales_.omega_alpha, m = scales_.dry_mass;
    return Vector(-l.fy / (m * b * w * w), l.mz / (m * b * b * w * w));
  }

  Motion to_motion(const State& s) const {
    const double b = scales_.semichord, w = scales_.omega_alpha;
    Motion m;
    m.y = -b * s.q(0);
    m.theta = s.q(1);
    m.vy = -b * w * s.v(0);
    m.omega = w * s.v(1);
    m.ay = -b * w * w * s.a(0);
    m.alpha = w * w * s.a(1);
    return m;
  }

  State with_consistent_acceleration(State s, const Loads& loads) const {
    s.a = integrator_.acceleration(s.q, s.v, forcing(loads));
    return s;
  }

  State step(const State& s, double dt_seconds, const Loads& loads_end) const {
    return integrator_.step(s, dt_seconds * scales_.omega_alpha, forcing(loads_end));
  }

  double energy(const State& s) const { return integrator_.energy(s); }
  const Integrator& integrator() const { return integrator_; }
  const SectionScales& scales() const { return scales_; }

 private:
  SectionScales scales_{1, 1, 1};
  Integrator integrator_;
};

}  // namespace sloshwing::pitch_plunge

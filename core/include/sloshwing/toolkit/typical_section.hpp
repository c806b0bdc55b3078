#pragma once
// The 2-DOF pitch-plunge typical section of Isogai (1979), non-dimensional as in Alonso & Jameson
// (1994) and Hall et al. (2015), Eqs. 21-22: its parameters, how a case file gives them, and its
// matrices. The one definition that the pitch_plunge structure integrates in time and that
// `sloshwing flutter` analyses with the p-k method (through Structure::linear_section):
//
//   [1  x_a ] {h}''   + f_s [(w_h/w_a)^2  0   ] {h}   = {F_h}
//   [x_a r_a^2] {a}''        [0          r_a^2] {a}     {F_a}
//
// tau = w_a t, h = plunge / b, POSITIVE DOWN; alpha nose-up. The mass matrix is normalised by the
// dry mass m_d; with fuel, f_s = (m_d + m_f) / m_d scales the stiffness, because the mass ratio
// mu and the speed index V_f = U / (b w_a sqrt(mu)) refer to the total mass m_d + m_f.
#include <sloshwing/keys.hpp>
#include <sloshwing/linear_section.hpp>
#include <sloshwing/params.hpp>

#include <cmath>

namespace sloshwing {

// The four required values start at Isogai's case A (a section built in code, as the tests do);
// the optional ones' values here are their keys' defaults.
struct SectionParameters {
  double mass_ratio = 60;               // mu = (m_d + m_f) / (pi rho b^2)
  double static_imbalance = 1.8;        // x_alpha = S / (m_d b), centre of mass aft of the elastic axis > 0
  double radius_of_gyration_sq = 3.48;  // r_alpha^2 = I_alpha / (m_d b^2)
  double frequency_ratio = 1.0;         // omega_h / omega_alpha
  double fuel_mass_factor = 1.0;        // f_s = (m_d + m_f) / m_d
  double damping_ratio_h = 0, damping_ratio_alpha = 0;  // structural damping per uncoupled mode
};

// The keys of the section's parameters, declared once (sloshwing/keys.hpp). m is the mass the
// section is normalised by (the dry mass m_d, or the total where a plugin says so), b the semichord.
namespace typical_section::keys {
// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;
// Bounds that no real section leaves (mass ratios of wings are 10 to 1000).
inline const NumberKey mass_ratio = declared.add(
    NumberKey{.name = "mass_ratio", .doc = "mu = (m_d + m_f) / (pi rho b^2)", .bounds = Bounds{0, 1e6, true, false}});
inline const NumberKey static_imbalance =
    declared.add(NumberKey{.name = "static_imbalance",
                           .doc = "x_alpha = S / (m b), > 0 with the centre of mass aft of the elastic axis",
                           .bounds = Bounds::closed(-100, 100)});
inline const NumberKey radius_of_gyration_sq =
    declared.add(NumberKey{.name = "radius_of_gyration_sq",
                           .doc = "r_alpha^2 = I_alpha / (m b^2) (Isogai's 3.48 is the square)",
                           .bounds = Bounds{0, 1e4, true, false}});
inline const NumberKey frequency_ratio = declared.add(NumberKey{.name = "frequency_ratio",
                                                                .doc = "omega_h / omega_alpha, of the uncoupled modes",
                                                                .bounds = Bounds::closed(0, 100)});
inline const NumberKey fuel_mass_factor =
    declared.add(NumberKey{.name = "fuel_mass_factor",
                           .doc = "f_s = (m_d + m_f) / m_d, which scales the stiffness",
                           .bounds = Bounds::closed(1.0, 1e6),
                           .fallback = SectionParameters{}.fuel_mass_factor});
inline const NumberKey damping_ratio_h =
    declared.add(NumberKey{.name = "damping_ratio_h",
                           .doc = "structural damping ratio of the uncoupled plunge mode",
                           .bounds = Bounds::closed(0, 10),
                           .fallback = SectionParameters{}.damping_ratio_h});
inline const NumberKey damping_ratio_alpha =
    declared.add(NumberKey{.name = "damping_ratio_alpha",
                           .doc = "structural damping ratio of the uncoupled pitch mode",
                           .bounds = Bounds::closed(0, 10),
                           .fallback = SectionParameters{}.damping_ratio_alpha});
}  // namespace typical_section::keys

// Keys mass_ratio, static_imbalance, radius_of_gyration_sq, frequency_ratio (required) and
// fuel_mass_factor, damping_ratio_h, damping_ratio_alpha (optional), checked.
inline SectionParameters read_section_parameters(const Params& p) {
  SectionParameters s;
  s.mass_ratio = typical_section::keys::mass_ratio.read(p);
  s.static_imbalance = typical_section::keys::static_imbalance.read(p);
  s.radius_of_gyration_sq = typical_section::keys::radius_of_gyration_sq.read(p);
  if (s.radius_of_gyration_sq <= s.static_imbalance * s.static_imbalance)
    throw typical_section::keys::radius_of_gyration_sq.error(
        p,
        "must exceed static_imbalance^2 for a positive-definite mass matrix "
        "(note: Isogai's 3.48 is r_alpha squared)");
  s.frequency_ratio = typical_section::keys::frequency_ratio.read(p);
  s.fuel_mass_factor = typical_section::keys::fuel_mass_factor.read(p);
  s.damping_ratio_h = typical_section::keys::damping_ratio_h.read(p);
  s.damping_ratio_alpha = typical_section::keys::damping_ratio_alpha.read(p);
  return s;
}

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

  // M, C and K of the equations above, damping c = 2 zeta sqrt(k m) per uncoupled mode; with the
  // mass ratio and f_s they refer to, the section as Structure::linear_section states it.
  LinearSection linear(double mass_ratio, double fuel_mass_factor) const {
    LinearSection s;
    s.mass = {1, x_alpha, x_alpha, r_alpha_sq};
    s.damping = {2 * zeta_h * std::sqrt(k_h * m_h), 0, 0, 2 * zeta_alpha * std::sqrt(k_alpha * m_alpha)};
    s.stiffness = {k_h, 0, 0, k_alpha};
    s.mass_ratio = mass_ratio;
    s.aero_force_factor = fuel_mass_factor;
    return s;
  }
};

// The section of the parameters as given, in the form of Structure::linear_section.
inline LinearSection linear_section_of(const SectionParameters& p) {
  return SectionMatrices::of(p).linear(p.mass_ratio, p.fuel_mass_factor);
}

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

}  // namespace sloshwing

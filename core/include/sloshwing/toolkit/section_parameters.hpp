#pragma once
// The non-dimensional parameters of the 2-DOF typical section (Isogai 1979; Hall et al. 2015,
// Eqs. 21-22) and how a case file gives them, shared by the pitch_plunge structure and the p-k
// flutter solver so that both read a [structure] table the same way.
#include <sloshwing/params.hpp>

namespace sloshwing {

struct SectionParameters {
  double mass_ratio = 60;               // mu = (m_d + m_f) / (pi rho b^2)
  double static_imbalance = 1.8;        // x_alpha = S / (m_d b), centre of mass aft of the elastic axis > 0
  double radius_of_gyration_sq = 3.48;  // r_alpha^2 = I_alpha / (m_d b^2)
  double frequency_ratio = 1.0;         // omega_h / omega_alpha
  double fuel_mass_factor = 1.0;        // f_s = (m_d + m_f) / m_d
  double damping_ratio_h = 0, damping_ratio_alpha = 0;  // structural damping per uncoupled mode
};

// Keys mass_ratio, static_imbalance, radius_of_gyration_sq, frequency_ratio (required) and
// fuel_mass_factor, damping_ratio_h, damping_ratio_alpha (optional), checked.
inline SectionParameters read_section_parameters(const Params& p) {
  SectionParameters s;
  // Bounds that no real section leaves (mass ratios of wings are 10 to 1000).
  s.mass_ratio = p.get_number("mass_ratio", Bounds{0, 1e6, true, false});
  s.static_imbalance = p.get_number("static_imbalance", Bounds::closed(-100, 100));
  s.radius_of_gyration_sq = p.get_number("radius_of_gyration_sq", Bounds{0, 1e4, true, false});
  if (s.radius_of_gyration_sq <= s.static_imbalance * s.static_imbalance)
    throw p.error("radius_of_gyration_sq", "must exceed static_imbalance^2 for a positive-definite mass matrix "
                                           "(note: Isogai's 3.48 is r_alpha squared)");
  s.frequency_ratio = p.get_number("frequency_ratio", Bounds::closed(0, 100));
  s.fuel_mass_factor = p.get_number("fuel_mass_factor", 1.0, Bounds::closed(1.0, 1e6));
  s.damping_ratio_h = p.get_number("damping_ratio_h", 0.0, Bounds::closed(0, 10));
  s.damping_ratio_alpha = p.get_number("damping_ratio_alpha", 0.0, Bounds::closed(0, 10));
  return s;
}

}  // namespace sloshwing

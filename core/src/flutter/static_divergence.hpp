#pragma once
// Static divergence of the typical section: the speed at which the aerodynamic pitch stiffness of
// steady flow (k = 0, C = 1) cancels the structural one,
//
//   K_aa = f_s V^2 / (mu pi) * 2 pi (a + 1/2) / beta   =>   V_D = sqrt(mu (K_aa / f_s) beta / (2 (a + 1/2))),
//
// K_aa the pitch stiffness (f_s r_a^2 for Isogai's section)
//
// with beta from Prandtl-Glauert (1 when incompressible). Only an elastic axis aft of the quarter
// chord (a > -1/2) diverges. The p-k sweep follows the oscillatory roots, which need not show this
// zero-frequency root, so the command reports it beside the flutter point.
#include "flutter/aerodynamic_matrix.hpp"
#include "flutter/typical_section.hpp"

#include <optional>

namespace sloshwing::flutter {

// V_D = U_D / (b w_a); empty when the elastic axis is at or ahead of the quarter chord.
std::optional<double> divergence_speed_index(const TypicalSection& section, const AeroOptions& aero);

}  // namespace sloshwing::flutter

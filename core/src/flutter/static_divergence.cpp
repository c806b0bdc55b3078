#include "flutter/static_divergence.hpp"

#include <cmath>

namespace sloshwing::flutter {

std::optional<double> divergence_speed_index(const TypicalSection& s, const AeroOptions& aero) {
  const double arm = s.elastic_axis + 0.5;  // semichords from the quarter chord (at -1/2) aft to the axis
  if (!(arm > 0)) return std::nullopt;
  // K_alpha,alpha = f_s V^2 / (mu pi) 2 pi (a + 1/2) / beta with f_s the aero force factor.
  const LinearSection& q = s.structure;
  return std::sqrt(s.mass_ratio() * q.stiffness[3] / q.aero_force_factor * prandtl_glauert_beta(aero) / (2 * arm));
}

}  // namespace sloshwing::flutter

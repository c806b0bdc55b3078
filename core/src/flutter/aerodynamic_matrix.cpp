#include "flutter/aerodynamic_matrix.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sloshwing::flutter {

std::complex<double> theodorsen(double k, TheodorsenModel model) {
  return model == TheodorsenModel::jones ? theodorsen_jones(k) : theodorsen_exact(k);
}

const char* theodorsen_model_name(TheodorsenModel model) { return model == TheodorsenModel::jones ? "jones" : "exact"; }

const char* compressibility_name(Compressibility c) {
  return c == Compressibility::prandtl_glauert ? "prandtl_glauert" : "none";
}

double prandtl_glauert_beta(const AeroOptions& aero) {
  if (aero.compressibility == Compressibility::none) return 1.0;
  if (!(aero.mach >= 0 && aero.mach < 1)) throw std::invalid_argument("Prandtl-Glauert needs a Mach number in [0, 1)");
  return std::sqrt(1.0 - aero.mach * aero.mach);
}

std::complex<double> circulatory_lag(double k, const AeroOptions& aero) {
  const double beta = prandtl_glauert_beta(aero);
  return theodorsen(k / (beta * beta), aero.theodorsen) / beta;
}

Eigen::Matrix2cd aerodynamic_matrix(double a, double k, const AeroOptions& aero) {
  constexpr double pi = std::numbers::pi;
  const std::complex<double> s(0, k);  // d/ds of exp(i k s)
  const std::complex<double> c = circulatory_lag(k, aero);
  // The circulatory loads follow the downwash at the three-quarter chord, h' + alpha + (1/2 - a) alpha'
  // in reduced time; these are its parts per unit h/b and per unit alpha.
  const std::complex<double> downwash_h = s, downwash_alpha = 1.0 + (0.5 - a) * s;
  const std::complex<double> lift_h = pi * s * s + 2 * pi * c * downwash_h;
  const std::complex<double> lift_alpha = pi * (s - a * s * s) + 2 * pi * c * downwash_alpha;
  const std::complex<double> moment_h = pi * a * s * s + 2 * pi * (a + 0.5) * c * downwash_h;
  const std::complex<double> moment_alpha =
      -pi * ((0.5 - a) * s + (0.125 + a * a) * s * s) + 2 * pi * (a + 0.5) * c * downwash_alpha;
  Eigen::Matrix2cd q;
  // Lift up pushes the downward plunge coordinate negative.
  q << -lift_h, -lift_alpha, moment_h, moment_alpha;
  return q;
}

Eigen::Matrix2cd aerodynamic_stiffness(const TypicalSection& section, const AeroOptions& aero, double speed_index,
                                       double k) {
  const double scale =
      section.structure.aero_force_factor * speed_index * speed_index / (section.mass_ratio() * std::numbers::pi);
  return scale * aerodynamic_matrix(section.elastic_axis, k, aero);
}

}  // namespace sloshwing::flutter

#pragma once
// The spurious entropy of a computed flow: in a shock-free steady flow of an inviscid gas the
// entropy is that of the free stream everywhere, so s / s_inf - 1 with s = p / rho^gamma measures
// the scheme's numerical error (dissipation and truncation), and falls with grid refinement at
// the scheme's order. Reported as the area-weighted rms over the cells (solver units: the free
// stream has p = 1/gamma, rho = 1, so s_inf = 1/gamma).
#include "gas.hpp"
#include "grid_metrics.hpp"

#include <cmath>
#include <vector>

namespace sloshwing::aero_euler {

inline double entropy_error(const BodyMetrics& m, const std::vector<Conserved>& U) {
  double sum = 0, total_area = 0;
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    const Primitive w = primitive(U[c]);
    const double e = gamma_gas * w.p / std::pow(w.rho, gamma_gas) - 1;
    sum += m.area[c] * e * e;
    total_area += m.area[c];
  }
  return std::sqrt(sum / total_area);
}

}  // namespace sloshwing::aero_euler

#include "dual_time.hpp"

namespace sloshwing::aero_euler {

BdfCoefficients bdf_coefficients(double dt, double previous_dt, bool has_previous) {
  if (!has_previous || !(previous_dt > 0)) return {1, -1, 0};
  const double w = dt / previous_dt;
  return {(1 + 2 * w) / (1 + w), -(1 + w), w * w / (1 + w)};
}

void TimeLevels::reset(const std::vector<Conserved>& U) {
  current = U;
  previous.clear();
  has_previous = false;
  previous_dt = 0;
}

double TimeLevels::history(double dt, std::vector<Conserved>& out) const {
  const BdfCoefficients b = bdf_coefficients(dt, previous_dt, has_previous);
  out.resize(current.size());
  for (std::size_t c = 0; c < current.size(); ++c)
    for (int k = 0; k < 4; ++k) out[c][k] = (b.a1 * current[c][k] + (has_previous ? b.a2 * previous[c][k] : 0.0)) / dt;
  return b.a0 / dt;
}

void TimeLevels::advance(const std::vector<Conserved>& accepted, double dt) {
  previous.swap(current);
  current = accepted;
  has_previous = true;
  previous_dt = dt;
}

}  // namespace sloshwing::aero_euler

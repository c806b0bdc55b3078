#include "coupling/relaxation.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing {

Motion Relaxation::next(const Motion& guess, const Motion& result) {
  if (kind_ == RelaxationKind::none) return result;
  auto g = guess.as_array();
  const auto r = result.as_array();
  std::array<double, Motion::size> residual{};
  for (int i = 0; i < Motion::size; ++i) residual[i] = r[i] - g[i];

  if (kind_ == RelaxationKind::aitken && have_previous_) {
    // omega_k = -omega_{k-1} * r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2
    double numerator = 0, denominator = 0;
    for (int i = 0; i < Motion::size; ++i) {
      const double d = residual[i] - previous_residual_[i];
      numerator += previous_residual_[i] * d;
      denominator += d * d;
    }
    if (denominator > 0 && std::isfinite(numerator / denominator)) omega_ = -omega_ * numerator / denominator;
  }
  previous_residual_ = residual;
  have_previous_ = true;
  for (int i = 0; i < Motion::size; ++i) g[i] += omega_ * residual[i];
  return Motion::from_array(g);
}

void Relaxation::end_step() {
  // Only a factor that Aitken's rule produced this step carries over; a non-positive or
  // non-finite one (a step that oscillated) restarts from the case's.
  if (kind_ != RelaxationKind::aitken || !carry_over_ || !have_previous_) return;
  carried_ = std::isfinite(omega_) && omega_ > 0 ? std::min(omega_, 1.0) : 0.0;
}

}  // namespace sloshwing

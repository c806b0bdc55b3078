#include "coupling/aitken.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing {

void Aitken::restart() {
  have_previous_ = false;
  omega_ = carry_over_ && carried_ > 0 ? carried_ : factor_;
}

MotionVector Aitken::next(const MotionVector& g, const MotionVector&, const MotionVector& residual,
                          const MotionVector& scale, bool) {
  if (have_previous_) {
    const MotionVector now = scaled(residual, scale), before = scaled(previous_residual_, scale);
    MotionVector d;
    for (int i = 0; i < Motion::size; ++i) d[i] = now[i] - before[i];
    const double numerator = dot(before, d), denominator = dot(d, d);
    if (denominator > 0 && std::isfinite(numerator / denominator)) omega_ = -omega_ * numerator / denominator;
  }
  MotionVector out = g;
  for (int i = 0; i < Motion::size; ++i) out[i] += omega_ * residual[i];
  previous_residual_ = residual;
  have_previous_ = true;
  return out;
}

void Aitken::end_step() {
  // Only a factor that Aitken's rule produced this step carries over; a non-positive or
  // non-finite one (a step that oscillated) restarts from the case's.
  if (!carry_over_ || !have_previous_) return;
  carried_ = std::isfinite(omega_) && omega_ > 0 ? std::min(omega_, 1.0) : 0.0;
}

}  // namespace sloshwing

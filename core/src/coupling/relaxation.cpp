#include "coupling/relaxation.hpp"

#include "coupling/motion_groups.hpp"

#include <cmath>

namespace sloshwing {

void Relaxation::restart() {
  have_previous_ = false;
  acceleration_->restart();
}

Motion Relaxation::next(const Motion& guess, const Motion& result) {
  const Vector g = guess.as_array(), r = result.as_array();
  Vector residual{};
  for (int i = 0; i < Motion::size; ++i) residual[i] = r[i] - g[i];
  const bool first = !have_previous_;
  if (first) {
    // The step's first residual fixes each group's scale.
    const auto norms = motion_group_norms(residual);
    for (int i = 0; i < Motion::size; ++i) {
      const double n = norms[motion_group_of[i]];
      scale_[i] = scaled_ && n > 0 && std::isfinite(1 / n) ? 1 / n : 1.0;
    }
  }
  have_previous_ = true;
  return Motion::from_array(acceleration_->next(g, r, residual, scale_, first));
}

}  // namespace sloshwing

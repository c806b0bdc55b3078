#pragma once
// IQN-ILS, the interface quasi-Newton method with an inverse Jacobian from least squares over the
// iterations' residual differences (Degroote, Bathe & Vierendeels 2009, as in preCICE): the next
// guess is the result plus W c, where V c = -r in least squares (V: differences of the scaled
// residuals, W: of the results). It may keep the columns of the last `reuse_steps` steps.
#include "coupling/acceleration.hpp"

#include <deque>

namespace sloshwing {

class IqnIls : public Acceleration {
 public:
  IqnIls(double first_factor, int reuse_steps) : factor_(first_factor), reuse_steps_(reuse_steps) {}
  void restart() override;
  MotionVector next(const MotionVector& g, const MotionVector& r, const MotionVector& residual,
                    const MotionVector& scale, bool first) override;
  void forget_previous() override { have_previous_ = false; }
  void discard_step() override;
  void discard_earlier_steps() override;
  void end_step() override;
  // [steps, columns of each step (newest first)..., then per column its 9 V and 9 W values].
  std::vector<double> carried_columns() const override;
  void set_carried_columns(const std::vector<double>& flat) override;

 private:
  double factor_;  // the constant relaxation of a step with no column yet
  int reuse_steps_;
  bool have_previous_ = false;
  MotionVector previous_residual_{}, previous_result_{};
  // Newest first: those of the current step and, per earlier step kept, its own.
  std::deque<MotionVector> v_, w_;
  std::deque<int> columns_per_step_;
  int columns_this_step_ = 0;
};

}  // namespace sloshwing

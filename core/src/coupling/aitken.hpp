#pragma once
// Aitken's dynamic relaxation factor (Irons & Tuck 1969, as in preCICE and Kuettler & Wall 2008):
// omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2 on scaled residuals. Each
// step starts from the factor the previous step ended with, limited to (0, 1] (with carry_over;
// the case's factor at the first step, or always without it).
#include "coupling/acceleration.hpp"

namespace sloshwing {

class Aitken : public Acceleration {
 public:
  Aitken(double factor, bool carry_over) : factor_(factor), carry_over_(carry_over) {}
  void restart() override;
  MotionVector next(const MotionVector& g, const MotionVector& r, const MotionVector& residual,
                    const MotionVector& scale, bool first) override;
  void forget_previous() override { have_previous_ = false; }
  void discard_earlier_steps() override {
    carried_ = 0;  // the case's factor
    restart();
  }
  void end_step() override;
  double omega() const override { return omega_; }
  double carried_factor() const override { return carried_; }
  void set_carried_factor(double omega) override { carried_ = omega; }

 private:
  double factor_;
  bool carry_over_;
  double carried_ = 0;
  double omega_ = 1;
  bool have_previous_ = false;
  MotionVector previous_residual_{};
};

}  // namespace sloshwing

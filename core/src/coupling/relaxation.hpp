#pragma once
// How the next guess of a coupling iteration is made from the current guess and the structure's
// answer to it (a fixed-point problem in the motion at the end of the step), by one of the
// accelerations behind acceleration.hpp:
// - none: the answer itself;
// - constant under-relaxation  guess <- guess + omega (result - guess);
// - Aitken's dynamic omega (aitken.hpp), restarted at every time step from the factor the previous
//   step ended with (limited to (0, 1]; the case's factor at the first step, or always with
//   aitken_start = "factor");
// - IQN-ILS (iqn_ils.hpp), which may keep the columns of the last `iqn_reuse_steps` steps.
// The motion mixes units (metres, radians, their rates and accelerations), so every dot product is
// taken over residuals scaled per group (motion_groups.hpp: displacement, rotation, velocity,
// angular velocity, acceleration, angular acceleration) by the group's first residual of the step,
// as the convergence measure scales them (relaxation_scaling = "groups"; "none" takes the raw SI
// values). This class computes those scales and hands them to the acceleration.
#include "coupling/acceleration.hpp"

#include <sloshwing/motion.hpp>

#include <memory>
#include <vector>

namespace sloshwing {

class Relaxation {
 public:
  using Vector = MotionVector;

  explicit Relaxation(const CouplingSettings& s) : scaled_(s.group_scaling), acceleration_(make_acceleration(s)) {}

  // Call at the start of each time step.
  void restart();
  // The function changed by an offset since the last next() (see Acceleration::forget_previous).
  void forget_previous() { acceleration_->forget_previous(); }
  // The step is taken again from its first iteration (Acceleration::discard_step).
  void discard_step() {
    have_previous_ = false;
    acceleration_->discard_step();
  }
  // ... and what earlier steps taught too (Acceleration::discard_earlier_steps).
  void discard_earlier_steps() {
    have_previous_ = false;
    acceleration_->discard_earlier_steps();
  }
  // Call when a step has converged: what the acceleration learnt carries over to the next steps.
  void end_step() { acceleration_->end_step(); }
  // The factor the next step starts from (0: the case's), for restart files.
  double carried() const { return acceleration_->carried_factor(); }
  void set_carried(double omega) { acceleration_->set_carried_factor(omega); }
  // IQN-ILS's columns of the steps kept for the next ones, flattened for restart files (empty
  // without any); load_columns() restores them (InputError on a malformed vector).
  std::vector<double> saved_columns() const { return acceleration_->carried_columns(); }
  void load_columns(const std::vector<double>& flat) { acceleration_->set_carried_columns(flat); }

  // The next guess from the current guess and the structure's answer to it.
  Motion next(const Motion& guess, const Motion& result);

  double omega() const { return acceleration_->omega(); }

 private:
  bool scaled_;
  std::unique_ptr<Acceleration> acceleration_;
  bool have_previous_ = false;
  Vector scale_{};  // 1 / the group's first residual norm of the step
};

}  // namespace sloshwing

#pragma once
// How the next guess of a coupling iteration is made from the current guess and the structure's
// answer to it (a fixed-point problem in the motion at the end of the step):
// - constant under-relaxation  guess <- guess + omega (result - guess);
// - Aitken's dynamic omega (Irons & Tuck 1969, as in preCICE and Kuettler & Wall 2008), restarted
//   at every time step from the factor the previous step ended with (limited to (0, 1]; the case's
//   factor at the first step, or always with aitken_start = "factor");
// - IQN-ILS, the interface quasi-Newton method with an inverse Jacobian from least squares over the
//   iterations' residual differences (Degroote, Bathe & Vierendeels 2009, as in preCICE), which may
//   keep the columns of the last `iqn_reuse_steps` steps.
// The motion mixes units (metres, radians, their rates and accelerations), so every dot product is
// taken over residuals scaled per group (displacement, rotation, velocity, angular velocity,
// acceleration, angular acceleration) by the group's first residual of the step, as the convergence
// measure scales them (relaxation_scaling = "groups"; "none" takes the raw SI values).
#include "case/run_settings.hpp"

#include <array>
#include <deque>
#include <sloshwing/motion.hpp>
#include <vector>

namespace sloshwing {

class Relaxation {
 public:
  using Vector = std::array<double, Motion::size>;

  explicit Relaxation(const CouplingSettings& s)
      : kind_(s.relaxation), factor_(s.relaxation_factor), carry_over_(s.aitken_carry_over),
        scaled_(s.group_scaling), reuse_steps_(static_cast<int>(s.iqn_reuse_steps)) {}

  // Call at the start of each time step.
  void restart();
  // Call when a step has converged: its last Aitken factor is the next step's first; its
  // quasi-Newton columns are kept for the next steps' (iqn_reuse_steps).
  void end_step();
  // The factor the next step starts from (0: the case's), for restart files.
  double carried() const { return carried_; }
  void set_carried(double omega) { carried_ = omega; }
  // IQN-ILS's columns of the steps kept for the next ones, flattened for restart files:
  // [steps, columns of each step (newest first)..., then per column its 9 V and 9 W values];
  // empty without any. load_columns() restores them (InputError on a malformed vector).
  std::vector<double> saved_columns() const;
  void load_columns(const std::vector<double>& flat);

  // The next guess from the current guess and the structure's answer to it.
  Motion next(const Motion& guess, const Motion& result);

  double omega() const { return omega_; }

 private:
  Vector scaled(const Vector& v) const;
  // Aitken's secant update of omega_ from this residual and the previous one.
  void update_aitken_factor(const Vector& residual);
  Vector quasi_newton(const Vector& guess, const Vector& result, const Vector& residual);

  RelaxationKind kind_;
  double factor_;
  bool carry_over_, scaled_;
  int reuse_steps_;
  double carried_ = 0;
  double omega_ = 1;
  bool have_previous_ = false;
  Vector scale_{};                 // 1 / the group's first residual norm of the step
  Vector previous_residual_{}, previous_result_{};
  // IQN-ILS columns: differences of the residuals (V, scaled when used) and of the results (W),
  // newest first;
  // those of the current step and, per earlier step kept, its own.
  std::deque<Vector> v_, w_;
  std::deque<int> columns_per_step_;
  int columns_this_step_ = 0;
};

}  // namespace sloshwing

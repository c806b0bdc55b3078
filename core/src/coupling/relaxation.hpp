#pragma once
// Under-relaxation of the coupling fixed point  guess <- guess + omega * (result - guess):
// constant omega, or Aitken's dynamic omega (Irons & Tuck 1969, as in preCICE and Kuettler & Wall
// 2008), restarted at every time step from the factor the previous step ended with (limited to
// (0, 1]; the case's factor at the first step, or always with aitken_start = "factor").
#include "case/run_settings.hpp"

#include <array>
#include <sloshwing/motion.hpp>

namespace sloshwing {

class Relaxation {
 public:
  explicit Relaxation(const CouplingSettings& s)
      : kind_(s.relaxation), factor_(s.relaxation_factor), carry_over_(s.aitken_carry_over) {}

  // Call at the start of each time step.
  void restart() {
    have_previous_ = false;
    omega_ = carry_over_ && kind_ == RelaxationKind::aitken && carried_ > 0 ? carried_ : factor_;
  }
  // Call when a step has converged: its last Aitken factor is the next step's first.
  void end_step();
  // The factor the next step starts from (0: the case's), for restart files.
  double carried() const { return carried_; }
  void set_carried(double omega) { carried_ = omega; }

  // The next guess from the current guess and the structure's answer to it.
  Motion next(const Motion& guess, const Motion& result);

  double omega() const { return omega_; }

 private:
  RelaxationKind kind_;
  double factor_;
  bool carry_over_;
  double carried_ = 0;
  double omega_ = 1;
  bool have_previous_ = false;
  std::array<double, Motion::size> previous_residual_{};
};

}  // namespace sloshwing

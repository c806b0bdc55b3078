#pragma once
// The fuel's loads between two of its passes in a coupled step ([coupling] fuel_in_iterations =
// "rigid_inertia"). A fuel solver's pass over a step (its substeps from the committed state) is
// most of a fuelled step's cost, and the coupling iterations call it again for every new guess of
// the end motion although the guesses after the first differ little. What such a change does to
// the fuel's load follows the change of the rigid fuel's load R (its inertia and weight moving as
// one body with the tank, toolkit/rigid_fuel_loads.hpp), but only in part: the tank's motion over
// the step is interpolated linearly from the committed motion, so a change of the end motion
// reaches the fuel gradually over the substeps and its pressure answers with an acoustic lag:
// on the 40 % tank the lift and moment change by about 27 % of the rigid change, and each
// component of the load answers to the others' rigid change too. So between two passes the load
// is estimated as
//     F(m) = F_pass + B (R(m) - R(m_pass))
// with F_pass the last pass's load (fx, fy, mz) at its end motion m_pass, and B a 3 x 3 response
// fitted by least squares to the pairs of passes of the steps so far (weighted towards the recent
// ones, and towards B = I, the rigid response, where they say nothing). The scheduler passes
// again once the iterations converge on the estimate and accepts the step only when the pass
// confirms it.
//
// Before a step's first pass, the estimate starts from the loads and motion of the steps committed
// last, extrapolated in time to the step's end: linearly through the last two (F_pass and m_pass
// above are then 2 F_n - F_n-1 and 2 m_n - m_n-1) or quadratically through the last three
// (3 F_n - 3 F_n-1 + F_n-2), whichever has missed the committed loads less over the last steps
// (both are scored at every step, with the fit's forgetting factor). The iterations converge on
// that first, so that the step's first pass is made at a motion close to the step's answer, and
// sometimes confirms it. Measured on the 40 % tank at dx 4 cm (2026-12-24): while the fuel sloshes
// smoothly the linear extrapolation misses the next step's load by 15-17 % of the step's change and
// the quadratic one by 2-3 %; after the slams the loads jitter from step to step and the linear one
// (34-87 %) is the better, the quadratic one missing by up to 150 %.
//
// Within a step, from its second pass on, the estimate is also made exact along the step's own
// last pair of passes (a secant correction of B of rank one, dropped when the step ends): the
// fit follows the last ten or so steps' pairs, while the iterations after a second pass move the
// motion mostly along the direction that pair did. After the slams the fitted B misses the
// fuel's response of the moment: under the paper's measure 507 of the 799 steps of periods 10-30
// took four passes or more (the 4 cm run at V_f 0.95), and with the correction the 30-period run
// takes 3.22 passes a step instead of 3.49.
#include <sloshwing/mass.hpp>
#include <sloshwing/motion.hpp>

#include <array>
#include <vector>

namespace sloshwing {

class FuelBetweenPasses {
 public:
  // `fuel`: the fuel at rest (Fuel::mass_at_rest); gravity [m/s^2] acting in -y.
  FuelBetweenPasses(const MassProperties& fuel, double gravity) : fuel_(fuel), gravity_(gravity) {}

  // A new coupled step from the committed end motion and fuel load of the last step: its first
  // pass comes next.
  void start_step(const Motion& committed, const Loads& committed_loads);
  // Whether an estimate is known before the step's first pass (two committed steps seen).
  bool estimates_before_pass() const { return committed_seen_ >= 2; }
  // Whether that estimate is the quadratic extrapolation (three committed steps seen, and it has
  // missed less than the linear one).
  bool extrapolates_quadratically() const { return quadratic_; }
  // Whether a pair of passes has fitted the response yet. Before, the estimate would be the rigid
  // fuel's own response, about four times the 40 % tank's, and the first step's iterations on it
  // took 12 passes where passing in every iteration takes about 4: so the scheduler passes in
  // every iteration until then.
  bool response_fitted() const { return fitted_square_[0][0] + fitted_square_[1][1] + fitted_square_[2][2] > 0; }
  // A pass of the fuel solver over the step ending at `end` gave `loads`; a second pass in the
  // same step also teaches the fitted response.
  void passed(const Motion& end, const Loads& loads);
  // The estimate for the step ending at `end`.
  Loads loads(const Motion& end) const;
  // The fitted response to a change of the rigid load.
  std::array<double, 3> response_to(const std::array<double, 3>& rigid_change) const;

  // Everything the estimate carries from step to step (the fit, the extrapolations' scores and the
  // last committed steps), for restart files: kStateSize numbers. set_state() restores it (false
  // when the vector does not fit); a state of kStateSizeLinear numbers, from before the quadratic
  // extrapolation, restores the fit and the last step, and the extrapolation starts linear.
  static constexpr std::size_t kStateSize = 2 + 3 * Motion::size + 3 * 3 + 2 + 18;
  static constexpr std::size_t kStateSizeLinear = 2 + 2 * Motion::size + 3 + 18;
  std::vector<double> state() const;
  bool set_state(const std::vector<double>& v);

 private:
  MassProperties fuel_;
  double gravity_;
  Loads pass_loads_, pass_rigid_;
  Motion pass_end_;
  int passes_this_step_ = 0;
  // The last three committed steps' end motion and load, the newest first.
  Motion committed_motion_[3];
  Loads committed_loads_[3];
  int committed_seen_ = 0;
  // Each extrapolation's squared misses of the committed loads, summed with the forgetting factor.
  double linear_miss_ = 0, quadratic_miss_ = 0;
  bool quadratic_ = false;
  // Weighted sums over the pairs of passes, sum dF dR^T and sum dR dR^T, and the response B.
  std::array<std::array<double, 3>, 3> fitted_cross_{}, fitted_square_{};
  std::array<std::array<double, 3>, 3> response_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  // The step's secant correction of the response: its estimate adds secant_load_ times the
  // projection secant_weight_ . (R(m) - R(m_pass)); zero until the step's second pass.
  std::array<double, 3> secant_load_{}, secant_weight_{};

  void fit();
  void correct_along(const std::array<double, 3>& df, const std::array<double, 3>& dr);
};

}  // namespace sloshwing

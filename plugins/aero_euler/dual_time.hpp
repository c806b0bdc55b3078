#pragma once
// Real-time integration by the second-order backward difference (BDF2), solved by dual time
// stepping: each real step is a steady problem in pseudo time (pseudo_time_solver.hpp),
//   A dU/dt + R(U) = 0,  dU/dt ~ (a0 U^{n+1} + a1 U^n + a2 U^{n-1}) / dt,
// with the variable-step coefficients (w = dt / dt_previous)
//   a0 = (1 + 2w)/(1 + w),  a1 = -(1 + w),  a2 = w^2/(1 + w)     (3/2, -2, 1/2 for equal steps)
// and the first step, with no earlier level, by the backward Euler step (1, -1, 0). The cell areas
// are constant (rigid grid), so they factor out of the time derivative.
//
// The committed levels U^n, U^{n-1} change only on commit(); a trial step reads them and writes its
// own state, so every coupling iteration of a step starts from the same committed levels.
#include "gas.hpp"

#include <vector>

namespace sloshwing::aero_euler {

struct BdfCoefficients {
  double a0 = 1, a1 = -1, a2 = 0;
};
BdfCoefficients bdf_coefficients(double dt, double previous_dt, bool has_previous);

struct TimeLevels {
  std::vector<Conserved> current;   // U^n, committed
  std::vector<Conserved> previous;  // U^{n-1}, when has_previous
  bool has_previous = false;
  double previous_dt = 0;  // spacing of current and previous [solver time]

  // Starts the history from one state (no earlier level: the next step is backward Euler).
  void reset(const std::vector<Conserved>& U);
  // a0 / dt and the known part (a1 U^n + a2 U^{n-1}) / dt of the next step of length dt.
  double history(double dt, std::vector<Conserved>& out) const;
  // Shifts the levels: U^{n-1} = U^n, U^n = accepted.
  void advance(const std::vector<Conserved>& accepted, double dt);
};

}  // namespace sloshwing::aero_euler

#pragma once
// Pseudo-time marching to the solution of R*(U) = 0, where
//   R*(U) = R(U) + A (a0 U + h)                 (dual time: a0, h from the real-time BDF, dual_time.hpp)
//   R*(U) = R(U)                                (steady: a0 = 0, h = 0)
// with R the JST residual. Jameson's five-stage Runge-Kutta scheme with the dissipation evaluated
// at stages 1, 3 and 5 and blended (0.56, 0.44), which damps high frequencies well and costs three
// dissipation evaluations per step; local pseudo-time steps dtau = CFL A / (lambda_i + lambda_j);
// implicit residual smoothing. The real-time term is point-implicit (Melson, Sanetrik & Atkins 1993):
//   U(k) = U(0) - alpha_k [dtau/A (R(U(k-1)) + A (a0 U(0) + h))]~ / (1 + alpha_k dtau a0),
// which keeps the scheme stable when dtau exceeds the real time step in the large far-field cells.
//
// The spectral radii, and with them the dissipation coefficients, the local time steps and the
// smoothing coefficients, are those of the state a step starts from, frozen over its five stages
// (the dissipation itself is re-evaluated at stages 1, 3 and 5). Nothing of this changes the
// converged solution, where the stages all see the same state.
//
// In dual time (solve() with a real-time term) the local time steps and the smoothing's
// factorisation are refreshed every `coefficient_refresh` steps only: over one real step's
// iterations the state, and with it the spectral radii, changes by a fraction of a per cent, and
// these coefficients shape the path to the solution, not the solution (the dissipation, which does
// set it, always takes the current radii). Factorising the smoothing's tridiagonal systems was a
// tenth of an iteration's cost. Steady solves, which start far from their solution, refresh them
// at every step.
//
// Convergence is judged on the root mean square over the cells of the density component of R*/A,
// measured before each step; the sums run in a fixed order, so the number of steps, like the
// solution, does not depend on the number of threads.
//
// A multigrid cycle (multigrid.hpp) drives the same steps with a forcing term P added to R* on the
// coarse grids.
#include "jst_scheme.hpp"
#include "residual_smoothing.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sloshwing::aero_euler {

struct PseudoTimeSettings {
  double cfl = 6.0;
  int coefficient_refresh = 4;      // dual time: steps between new local time steps and smoothing factors
  SmoothingCoefficients smoothing;  // cfl_ratio = cfl / 3: cfl over the unsmoothed limit (about 3)
};

// The real-time part of R*: a0 multiplies the unknown, history = (a1 U^n + a2 U^{n-1}) / dt.
struct UnsteadyTerm {
  double a0 = 0;
  const std::vector<Conserved>* history = nullptr;
  bool steady() const { return history == nullptr; }
};

struct ConvergenceControl {
  int max_iterations = 100;
  double drop_orders = 3;                                       // stop when the residual is 10^-drop of the reference
  double reference = std::numeric_limits<double>::quiet_NaN();  // NaN: the first residual
  double floor = 1e-12;  // stop below this whatever the reference (round-off level)
};

struct SolveReport {
  int iterations = 0;         // pseudo-time steps taken
  double first_residual = 0;  // of the starting state
  double final_residual = 0;  // of the returned state
  bool converged = false;
};

// Applies a ConvergenceControl to the residuals of successive iterations.
class ConvergenceMonitor {
 public:
  explicit ConvergenceMonitor(const ConvergenceControl& control) : control_(control) {}
  // The residual of the state before the next iteration: true when the iterations stop there.
  bool done(double residual);
  const SolveReport& report() const { return report_; }

 private:
  ConvergenceControl control_;
  SolveReport report_;
  double target_ = 0;
  int seen_ = 0;
};

// The state left the physical range: cell index and its conserved variables.
class FlowDiverged : public std::runtime_error {
 public:
  FlowDiverged(long cell, const Conserved& state) : std::runtime_error("flow diverged"), cell_(cell), state_(state) {}
  long cell() const { return cell_; }
  const Conserved& state() const { return state_; }

 private:
  long cell_;
  Conserved state_;
};

class PseudoTimeSolver {
 public:
  PseudoTimeSolver(JstScheme& scheme, PseudoTimeSettings settings);

  // Starts the steps of one solve of R*(U) = 0 (solve() calls it; so does the multigrid for its
  // finest grid): sets how often step() refreshes the local time steps and smoothing factors.
  void begin_solve(const UnsteadyTerm& term);
  // Marches U in place. Throws FlowDiverged.
  SolveReport solve(std::vector<Conserved>& U, const UnsteadyTerm& term, const ConvergenceControl& control);
  // The residual norm of U, without changing it.
  double residual_norm(const std::vector<Conserved>& U, const UnsteadyTerm& term);

  // One pseudo-time step towards R*(U) + P = 0, P = *forcing (extensive, per cell; null: none).
  // `stop` is given the residual norm of U before the step; when it says true, U is left as it
  // was and the call returns false. It is called by one thread inside the step's parallel region
  // (`omp single`): a region it opens runs on that thread alone, and it must not reach a barrier
  // or an orphaned loop of that region (no *_in_team call). What it throws is thrown from step().
  bool step(std::vector<Conserved>& U, const UnsteadyTerm& term, const std::vector<Conserved>* forcing,
            const std::function<bool(double)>& stop);
  // R*(U) + P per cell (extensive), with the dissipation of U itself.
  void residual(const std::vector<Conserved>& U, const UnsteadyTerm& term, const std::vector<Conserved>* forcing,
                std::vector<Conserved>& out);

  JstScheme& scheme() { return scheme_; }
  // Multiplies the configured CFL number from the next solve on (1: as configured), for a retry
  // of a solve that diverged.
  void set_cfl_scale(double scale) { cfl_scale_ = scale; }
  // Stage updates of a cell that the positivity safeguard shortened (step()), since construction.
  long limited_updates() const { return limited_updates_; }

 private:
  void check(const std::vector<Conserved>& U);
  // Stage residual: the convective sums, the dissipative ones blended with weight w (w = 1: fresh
  // only; w = 0: the previous blend), the real-time term at `start` and the forcing, scaled by
  // dtau/A into residual_; with want_norm, each row's sum of squared density residuals per area.
  // A part of step()'s parallel region, by rows in a static schedule, ending without a barrier.
  void assemble_in_team(const std::vector<Conserved>& start, const UnsteadyTerm& term,
                        const std::vector<Conserved>* forcing, double w, bool want_norm);
  // The rms of the density residual per area from the rows' sums of the last assemble_in_team.
  double assembled_norm() const;

  JstScheme& scheme_;
  PseudoTimeSettings settings_;
  ResidualSmoother smoother_;
  std::vector<Conserved> start_, blended_, residual_;
  std::vector<Conserved> unscaled_;  // R* itself, for residual_norm()
  std::vector<double> dtau_;
  std::vector<double> row_sums_;
  // step() computes dtau and the smoothing factors afresh when steps_taken_ % refresh_every_ == 0.
  int refresh_every_ = 1;
  long steps_taken_ = 0;
  long limited_updates_ = 0;
  double cfl_scale_ = 1;
};

}  // namespace sloshwing::aero_euler

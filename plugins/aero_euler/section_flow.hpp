#pragma once
// The flow around the moving section, step by step: the state the plugin commits, the trial steps
// it takes from it, and their loads. Everything in solver units inside; SDK motion in, force
// coefficients out (section_frame.hpp maps them to loads).
//
// Modes:
//   unsteady  BDF2 dual time stepping; the first step from a free-stream or steady start is
//             backward Euler (there is no earlier level).
//   steady    each step is the steady solution at the pose of the end of the step (rates ignored):
//             a quasi-steady model, and the way to compute one steady flow (a single step).
#include "dual_time.hpp"
#include "grid_metrics.hpp"
#include "jst_scheme.hpp"
#include "multigrid.hpp"
#include "pseudo_time_solver.hpp"
#include "section_frame.hpp"

#include <sloshwing/plugin.hpp>

#include <array>
#include <memory>
#include <vector>

namespace sloshwing::aero_euler {

struct FlowSettings {
  DissipationSettings dissipation;
  PseudoTimeSettings pseudo_time;
  ConvergenceControl inner;   // per real time step
  ConvergenceControl steady;  // steady solutions
  bool steady_mode = false;
  bool steady_start = false;  // unsteady mode: start from the steady flow at the initial pose
  // Unsteady mode: start each step's pseudo-time iterations from the committed levels extrapolated
  // linearly in time, U^n + w (U^n - U^{n-1}), instead of from U^n. The inner convergence target
  // stays the same absolute one either way (inner.drop_orders below the residual of U^n), so the
  // better start only saves iterations.
  bool extrapolated_start = true;
  // Unsteady mode: a repeated trial of the same step (the next coupling iteration) starts from the
  // state the last trial reached, not from U^n again. Its grid pose differs from the last one only
  // by the coupling's last correction, so few pseudo-steps reach the step's target, which stays
  // the one set at its first trial. The committed levels, and so every restart, are unaffected.
  bool warm_retrials = true;
  InnerBoundary inner_boundary = InnerBoundary::slip_wall;
  // Grids of the multigrid cycles: `multigrid.levels` for steady solutions (the steady mode, and a
  // steady start), `inner_grids` for the dual-time inner iterations (the larger number is built).
  MultigridSettings multigrid;
  int inner_grids = 1;
};

class SectionFlow {
 public:
  SectionFlow(const StructuredGrid& grid, const ReferenceFlow& reference, const FlowSettings& settings);

  // The flow at t = 0 and its coefficients.
  ForceCoefficients initialize(const Motion& motion0);
  // A trial step from the committed state to step.t + step.dt with the grid at step.end. Throws
  // sloshwing::Unstable if the flow leaves the physical range.
  ForceCoefficients trial(const Step& step);
  // The next trial starts from the committed flow, not from the last trial's (LoadModel::discard_trials).
  void discard_trial() { has_trial_ = false; }
  void commit();

  // Committed state.
  const std::vector<Conserved>& state() const { return levels_.current; }
  const ForceCoefficients& coefficients() const { return committed_.coefficients; }
  const SolveReport& report() const { return committed_.report; }
  int step_iterations() const { return committed_.step_iterations; }
  // Inner solves retried with a smaller pseudo-time CFL after they diverged, since construction.
  long retried_solves() const { return retried_solves_; }
  // Cell updates the positivity safeguard shortened in all of the step's trials (pseudo_time_solver.cpp).
  long step_limited_updates() const { return committed_.step_limited; }
  const Motion& motion() const { return committed_.motion; }
  SectionPose pose() const { return section_pose(committed_.motion, reference_, !settings_.steady_mode); }
  // Residual of the last trial (for tests: free-stream preservation).
  const SolveReport& trial_report() const { return trial_.report; }

  const BodyMetrics& metrics() const { return metrics_; }
  const ReferenceFlow& reference() const { return reference_; }
  const FlowSettings& settings() const { return settings_; }

  // Restart: every number the next steps depend on, bit for bit.
  void save(StateStore& out) const;
  void load(const StateStore& in);

 private:
  struct Level {
    Motion motion;
    ForceCoefficients coefficients;
    SolveReport report;       // of the last trial
    int step_iterations = 0;  // pseudo-time iterations of all the step's trials
    long step_limited = 0;    // cell updates the positivity safeguard shortened in them
  };
  // Places the grid, and the coarse grids too when the coming solve uses `grids` > 1 of them.
  void place(const SectionPose& pose, int grids);
  SolveReport solve(std::vector<Conserved>& U, const UnsteadyTerm& term, const ConvergenceControl& c, double t,
                    int grids);
  // solve() for a dual-time step, retried with smaller pseudo-time steps when it diverges.
  SolveReport solve_retrying(std::vector<Conserved>& U, const UnsteadyTerm& term, ConvergenceControl c, double t);
  // The pseudo-time residual norm of U at the placed grid (U unchanged).
  double residual_of(const std::vector<Conserved>& U, const UnsteadyTerm& term, double t);
  [[noreturn]] void diverged(const FlowDiverged& e, double t) const;

  ReferenceFlow reference_;
  FlowSettings settings_;
  BodyMetrics metrics_;
  MovingGeometry placed_;
  std::unique_ptr<JstScheme> scheme_;
  std::unique_ptr<PseudoTimeSolver> solver_;
  std::unique_ptr<Multigrid> multigrid_;  // null on a single grid
  SectionPose placed_pose_;

  TimeLevels levels_;
  Level committed_;
  double steady_reference_ = 0;  // residual of the free stream at the initial pose: the steady target's scale
  // The steady flow of the last initialisation and the pose it is for (see initialize).
  std::vector<Conserved> steady_start_;
  std::array<double, 3> steady_start_pose_{};
  SolveReport steady_start_report_;

  Level trial_;
  std::vector<Conserved> trial_state_, history_;
  double trial_dt_ = 0;
  double trial_t_ = 0;  // the start of the step the last trial was for
  long retried_solves_ = 0;
  double trial_reference_ = 0;  // the inner target's reference, set at the first trial of a step
  bool has_trial_ = false;
};

}  // namespace sloshwing::aero_euler

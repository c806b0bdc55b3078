#include "section_flow.hpp"

#include "surface_loads.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sloshwing::aero_euler {
namespace {

std::vector<double> flatten(const std::vector<Conserved>& U) {
  std::vector<double> out;
  out.reserve(4 * U.size());
  for (const Conserved& u : U) out.insert(out.end(), u.begin(), u.end());
  return out;
}

std::vector<Conserved> unflatten(const std::vector<double>& v) {
  std::vector<Conserved> U(v.size() / 4);
  for (std::size_t c = 0; c < U.size(); ++c)
    for (int k = 0; k < 4; ++k) U[c][k] = v[4 * c + k];
  return U;
}

}  // namespace

SectionFlow::SectionFlow(const StructuredGrid& grid, const ReferenceFlow& reference, const FlowSettings& settings)
    : reference_(reference), settings_(settings), metrics_(body_metrics(grid, reference.axis_chord_position())) {
  scheme_ = std::make_unique<JstScheme>(metrics_, settings_.dissipation, reference_.mach, settings_.inner_boundary);
  solver_ = std::make_unique<PseudoTimeSolver>(*scheme_, settings_.pseudo_time);
  MultigridSettings grids = settings_.multigrid;
  grids.levels = std::max(grids.levels, settings_.inner_grids);
  if (grids.levels > 1)
    multigrid_ = std::make_unique<Multigrid>(grid, reference.axis_chord_position(), *solver_, settings_.dissipation,
                                             settings_.pseudo_time, reference_.mach, settings_.inner_boundary, grids);
  levels_.reset(std::vector<Conserved>(metrics_.cell_count(), conserved(free_stream(reference_.mach))));
}

void SectionFlow::place(const SectionPose& pose, int grids) {
  place_grid(metrics_, pose, placed_);
  scheme_->set_geometry(placed_);
  if (multigrid_ && grids > 1) multigrid_->place(pose);
  placed_pose_ = pose;
}

SolveReport SectionFlow::solve(std::vector<Conserved>& U, const UnsteadyTerm& term, const ConvergenceControl& c,
                               double t, int grids) {
  try {
    return multigrid_ ? multigrid_->solve(U, term, c, grids) : solver_->solve(U, term, c);
  } catch (const FlowDiverged& e) { diverged(e, t); }
}

SolveReport SectionFlow::solve_retrying(std::vector<Conserved>& U, const UnsteadyTerm& term, ConvergenceControl c,
                                        double t) {
  // A real step whose inner iterations leave the physical range is tried again from U^n with half
  // the pseudo-time CFL number and twice the iterations, twice at most: a path through pseudo time
  // that a smaller step can avoid, which changes nothing where no step diverges.
  // The smaller CFL reaches the finest grid's steps; coarse multigrid levels (inner_multigrid_levels
  // > 1) keep theirs.
  constexpr int retries = 2;
  struct ScaleReset {
    PseudoTimeSolver& solver;
    ~ScaleReset() { solver.set_cfl_scale(1); }  // on every way out, an exception's too
  } reset{*solver_};
  for (int attempt = 0;; ++attempt) {
    try {
      return multigrid_ ? multigrid_->solve(U, term, c, settings_.inner_grids) : solver_->solve(U, term, c);
    } catch (const FlowDiverged& e) {
      if (attempt == retries) diverged(e, t);
      U = levels_.current;
      solver_->set_cfl_scale(std::pow(0.5, attempt + 1));
      c.max_iterations *= 2;
      ++retried_solves_;
    }
  }
}

double SectionFlow::residual_of(const std::vector<Conserved>& U, const UnsteadyTerm& term, double t) {
  try {
    return solver_->residual_norm(U, term);
  } catch (const FlowDiverged& e) { diverged(e, t); }
}

void SectionFlow::diverged(const FlowDiverged& e, double t) const {
  const std::size_t c = static_cast<std::size_t>(e.cell());
  const int i = static_cast<int>(c % metrics_.ni), j = static_cast<int>(c / metrics_.ni);
  double rx, ry;
  placed_pose_.rotate(metrics_.centre_x[c], metrics_.centre_y[c], rx, ry);
  const double chord = reference_.chord(), a = reference_.sound_speed, rho = reference_.density;
  const Conserved& u = e.state();
  const Primitive w = primitive(u);
  std::ostringstream s;
  s << "the Euler flow diverged at t = " << t << " s in cell " << c << " (i = " << i << " around, j = " << j
    << " from the wall) at x = " << (placed_pose_.x + rx) * chord << " m, y = " << (placed_pose_.y + ry) * chord
    << " m: density " << u[0] * rho << " kg/m^3, velocity (" << w.u * a << ", " << w.v * a << ") m/s, pressure "
    << w.p * rho * a * a << " Pa; try a smaller cfl or time step";
  throw Unstable(s.str());
}

ForceCoefficients SectionFlow::initialize(const Motion& motion0) {
  std::vector<Conserved> U(metrics_.cell_count(), conserved(free_stream(reference_.mach)));
  committed_ = Level{};
  committed_.motion = motion0;
  if (settings_.steady_mode || settings_.steady_start) {
    place(section_pose(motion0, reference_, false), settings_.multigrid.levels);  // a steady flow: no grid velocity
    // The core initialises again with better initial accelerations; the steady flow depends on
    // the pose alone, so a repeat at the same pose takes the flow already found.
    const std::array<double, 3> pose{motion0.x, motion0.y, motion0.theta};
    if (!steady_start_.empty() && pose == steady_start_pose_) {
      U = steady_start_;
      committed_.report = steady_start_report_;
    } else {
      ConvergenceControl c = settings_.steady;
      c.reference = std::nan("");
      committed_.report = solve(U, UnsteadyTerm{}, c, 0.0, settings_.multigrid.levels);
      steady_reference_ = committed_.report.first_residual;
      steady_start_ = U;
      steady_start_pose_ = pose;
      steady_start_report_ = committed_.report;
    }
  }
  levels_.reset(U);
  committed_.coefficients = section_coefficients(metrics_, U, pose(), reference_.mach);
  has_trial_ = false;
  return committed_.coefficients;
}

ForceCoefficients SectionFlow::trial(const Step& step) {
  const double t_end = step.t + step.dt;
  // A trial that fails leaves no trial behind: the next one starts afresh.
  const bool same_step = has_trial_ && step.t == trial_t_;
  const long limited_before = solver_->limited_updates();
  has_trial_ = false;
  place(section_pose(step.end, reference_, !settings_.steady_mode),
        settings_.steady_mode ? settings_.multigrid.levels : settings_.inner_grids);
  if (settings_.steady_mode) {
    trial_state_ = levels_.current;
    ConvergenceControl c = settings_.steady;
    c.reference = steady_reference_;  // the same absolute target as the first solve
    trial_.report = solve(trial_state_, UnsteadyTerm{}, c, t_end, settings_.multigrid.levels);
  } else {
    const bool retrial = settings_.warm_retrials && same_step && reference_.to_solver_time(step.dt) == trial_dt_;
    trial_dt_ = reference_.to_solver_time(step.dt);
    const double a0 = levels_.history(trial_dt_, history_);
    const UnsteadyTerm term{a0, &history_};
    ConvergenceControl c = settings_.inner;
    if (retrial) {
      c.reference = trial_reference_;  // trial_state_ is where the last trial ended
    } else {
      trial_state_ = levels_.current;
      if (settings_.extrapolated_start && levels_.has_previous) {
        // The target is set by the residual of U^n, as without extrapolation; only the start moves.
        c.reference = residual_of(trial_state_, term, t_end);
        const double w = trial_dt_ / levels_.previous_dt;
        const std::vector<Conserved>& previous = levels_.previous;
        for (std::size_t k = 0; k < trial_state_.size(); ++k) {
          Conserved guess = trial_state_[k];
          for (int q = 0; q < 4; ++q) guess[q] += w * (guess[q] - previous[k][q]);
          // A shock that moved over the cell can extrapolate to no density or pressure: such a
          // cell starts from U^n instead (only where the inner iterations start, not where they end).
          if (physical(guess)) trial_state_[k] = guess;
        }
      }
    }
    trial_.report = solve_retrying(trial_state_, term, c, t_end);
    if (!retrial) trial_reference_ = std::isnan(c.reference) ? trial_.report.first_residual : c.reference;
  }
  trial_t_ = step.t;
  trial_.step_iterations = (same_step ? trial_.step_iterations : 0) + trial_.report.iterations;
  trial_.step_limited = (same_step ? trial_.step_limited : 0) + solver_->limited_updates() - limited_before;
  trial_.motion = step.end;
  trial_.coefficients = section_coefficients(metrics_, trial_state_, placed_pose_, reference_.mach);
  has_trial_ = true;
  return trial_.coefficients;
}

void SectionFlow::commit() {
  if (!has_trial_) return;
  if (settings_.steady_mode)
    levels_.reset(trial_state_);
  else
    levels_.advance(trial_state_, trial_dt_);
  committed_ = trial_;
  has_trial_ = false;
}

void SectionFlow::save(StateStore& out) const {
  out.put("current", flatten(levels_.current));
  out.put("previous", levels_.has_previous ? flatten(levels_.previous) : std::vector<double>{});
  const auto m = committed_.motion.as_array();
  out.put("motion", std::vector<double>(m.begin(), m.end()));
  const ForceCoefficients& k = committed_.coefficients;
  const SolveReport& r = committed_.report;
  out.put("reals", {levels_.previous_dt, steady_reference_, k.cl, k.cd, k.cm, r.first_residual, r.final_residual});
  out.put_integers("integers",
                   {metrics_.ni, metrics_.nj, levels_.has_previous ? 1 : 0, r.iterations, r.converged ? 1 : 0});
}

void SectionFlow::load(const StateStore& in) {
  const auto& ints = in.get_integers("integers");
  if (ints.size() != 5 || ints[0] != metrics_.ni || ints[1] != metrics_.nj)
    throw InputError("aero_euler restart state is for another grid (" +
                     (ints.size() >= 2 ? std::to_string(ints[0]) + " x " + std::to_string(ints[1]) : std::string("?")) +
                     " cells, the case has " + std::to_string(metrics_.ni) + " x " + std::to_string(metrics_.nj) + ")");
  const std::size_t n = 4 * metrics_.cell_count();
  levels_.current = unflatten(in.get("current", n));
  levels_.has_previous = ints[2] != 0;
  levels_.previous = levels_.has_previous ? unflatten(in.get("previous", n)) : std::vector<Conserved>{};
  const auto& m = in.get("motion", Motion::size);
  std::array<double, Motion::size> a{};
  std::copy(m.begin(), m.end(), a.begin());
  committed_.motion = Motion::from_array(a);
  const auto& r = in.get("reals", 7);
  levels_.previous_dt = r[0];
  steady_reference_ = r[1];
  committed_.coefficients = {r[2], r[3], r[4]};
  committed_.report = {static_cast<int>(ints[3]), r[5], r[6], ints[4] != 0};
  has_trial_ = false;
}

}  // namespace sloshwing::aero_euler

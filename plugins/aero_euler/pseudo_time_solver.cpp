#include "pseudo_time_solver.hpp"

#include <algorithm>
#include <exception>

namespace sloshwing::aero_euler {
namespace {

constexpr int stages = 5;
// Halvings of a cell's increment that the positivity safeguard tries before it gives up (2^-30:
// far below round-off of the increment).
constexpr int max_positivity_halvings = 30;
constexpr double stage_coefficient[stages] = {1.0 / 4, 1.0 / 6, 3.0 / 8, 1.0 / 2, 1.0};
// Weight of a fresh dissipation evaluation at each stage (0: keep the previous blend).
constexpr double dissipation_weight[stages] = {1.0, 0.0, 0.56, 0.0, 0.44};

// Adds to cell c's residual r the real-time term at the state `at` and the forcing: what R* and
// the multigrid add to the spatial residual.
void add_sources(Conserved& r, std::size_t c, double area, const std::vector<Conserved>& at, const UnsteadyTerm& term,
                 const std::vector<Conserved>* forcing) {
  if (!term.steady())
    for (int k = 0; k < 4; ++k) r[k] += area * (term.a0 * at[c][k] + (*term.history)[c][k]);
  if (forcing)
    for (int k = 0; k < 4; ++k) r[k] += (*forcing)[c][k];
}

// A stage may take at most this fraction of a cell's density or pressure away: increments that
// would take more are shortened (the positivity safeguard in step()), so that no cell reaches
// vacuum within one stage, nor by halving its way towards it stage after stage.
constexpr double largest_relative_drop = 0.5;

bool kept_positive(const Conserved& start, const Primitive& now) {
  const Primitive before = primitive(start);
  return now.rho >= (1 - largest_relative_drop) * before.rho && now.p >= (1 - largest_relative_drop) * before.p;
}

}  // namespace

bool ConvergenceMonitor::done(double residual) {
  if (seen_ == 0) {
    report_.first_residual = residual;
    target_ = (std::isnan(control_.reference) ? residual : control_.reference) * std::pow(10.0, -control_.drop_orders);
  }
  report_.final_residual = residual;
  report_.iterations = seen_++;
  report_.converged = residual <= target_ || residual <= control_.floor;
  return report_.converged || report_.iterations >= control_.max_iterations;
}

PseudoTimeSolver::PseudoTimeSolver(JstScheme& scheme, PseudoTimeSettings settings)
    : scheme_(scheme), settings_(settings), smoother_(scheme.metrics().ni, scheme.metrics().nj, settings.smoothing) {
  const std::size_t n = scheme.metrics().cell_count();
  for (auto* v : {&start_, &unscaled_, &blended_, &residual_}) v->resize(n);
  dtau_.resize(n);
  row_sums_.resize(scheme.metrics().nj);
}

void PseudoTimeSolver::check(const std::vector<Conserved>& U) {
  const long bad = scheme_.update_primitives(U);
  if (bad >= 0) throw FlowDiverged(bad, U[bad]);
}

void PseudoTimeSolver::assemble_in_team(const std::vector<Conserved>& start, const UnsteadyTerm& term,
                                        const std::vector<Conserved>* forcing, double w, bool want_norm) {
  const BodyMetrics& m = scheme_.metrics();
  const int ni = m.ni, nj = m.nj;
  // One pass over the cells per stage: gathering, blending, the source terms, the norm and the
  // scaling all touch a cell while it is in cache.
#pragma omp for schedule(static) nowait
  for (int j = 0; j < nj; ++j) {
    double sum = 0;
    for (int i = 0; i < ni; ++i) {
      const std::size_t c = static_cast<std::size_t>(i + ni * j);
      const Conserved q = scheme_.convective_sum(i, j);
      Conserved& b = blended_[c];
      if (w > 0) {
        const Conserved d = scheme_.dissipative_sum(i, j);
        for (int k = 0; k < 4; ++k) b[k] = w * d[k] + (1 - w) * b[k];
      }
      Conserved r;
      for (int k = 0; k < 4; ++k) r[k] = q[k] - b[k];
      add_sources(r, c, m.area[c], start, term, forcing);
      if (want_norm) {
        const double density = r[0] / m.area[c];
        sum += density * density;
      }
      const double f = dtau_[c] / m.area[c];
      for (int k = 0; k < 4; ++k) residual_[c][k] = r[k] * f;
    }
    row_sums_[j] = sum;
  }
}

double PseudoTimeSolver::assembled_norm() const {
  double total = 0;
  for (double s : row_sums_) total += s;  // in row order: the same for any number of threads
  return std::sqrt(total / static_cast<double>(scheme_.metrics().cell_count()));
}

void PseudoTimeSolver::residual(const std::vector<Conserved>& U, const UnsteadyTerm& term,
                                const std::vector<Conserved>* forcing, std::vector<Conserved>& out) {
  const BodyMetrics& m = scheme_.metrics();
  const int ni = m.ni, nj = m.nj;
  check(U);
  scheme_.update_spectral_radii();
  scheme_.convective_fluxes(U);
  scheme_.dissipative_fluxes(U);
  out.resize(m.cell_count());
#pragma omp parallel for schedule(static)
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const std::size_t c = static_cast<std::size_t>(i + ni * j);
      const Conserved q = scheme_.convective_sum(i, j), d = scheme_.dissipative_sum(i, j);
      Conserved& r = out[c];
      for (int k = 0; k < 4; ++k) r[k] = q[k] - d[k];
      add_sources(r, c, m.area[c], U, term, forcing);
    }
}

double PseudoTimeSolver::residual_norm(const std::vector<Conserved>& U, const UnsteadyTerm& term) {
  residual(U, term, nullptr, unscaled_);
  const BodyMetrics& m = scheme_.metrics();
  double total = 0;
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    const double r = unscaled_[c][0] / m.area[c];
    total += r * r;
  }
  return std::sqrt(total / static_cast<double>(m.cell_count()));
}

bool PseudoTimeSolver::step(std::vector<Conserved>& U, const UnsteadyTerm& term, const std::vector<Conserved>* forcing,
                            const std::function<bool(double)>& stop) {
  const BodyMetrics& m = scheme_.metrics();
  const long cells = static_cast<long>(m.cell_count());
  check(U);
  const bool refresh = steps_taken_ % refresh_every_ == 0;
  // Shared by the team below: what its threads decide together.
  bool stopped = false;
  std::exception_ptr failure;  // from `stop`, carried out of the region
  long first_bad = cells;      // the lowest unphysical cell of the stage that had one
  long limited = 0;
  // The five stages in one parallel region: the threads meet at a barrier where a stage reads
  // what another thread wrote, instead of starting and joining a region for every loop. Every
  // loop keeps the static schedule it had as a region of its own, so the results do not change.
#pragma omp parallel
  {
#pragma omp for schedule(static) nowait
    for (long c = 0; c < cells; ++c) start_[c] = U[c];
    scheme_.update_spectral_radii_in_team();
    if (refresh) {
      const std::vector<double>& li = scheme_.radius_i();
      const std::vector<double>& lj = scheme_.radius_j();
      const double cfl = settings_.cfl * cfl_scale_;
#pragma omp barrier
#pragma omp for schedule(static) nowait
      for (long c = 0; c < cells; ++c) dtau_[c] = cfl * m.area[c] / (li[c] + lj[c]);
      smoother_.set_coefficients_in_team(li, lj);
    }
#pragma omp barrier
    for (int s = 0; s < stages; ++s) {
      scheme_.convective_fluxes_in_team(U);
      const double w = dissipation_weight[s];
      if (w > 0) scheme_.dissipative_fluxes_in_team(U);
#pragma omp barrier
      assemble_in_team(start_, term, forcing, w, s == 0);
      if (s == 0) {
        // The residual of the state the step starts from: decide before changing it.
#pragma omp barrier
#pragma omp single
        try {
          stopped = stop(assembled_norm());
        } catch (...) {
          failure = std::current_exception();
          stopped = true;
        }
        if (stopped) break;  // every thread: the single's barrier made `stopped` the same for all
      } else if (!smoother_.active()) {
#pragma omp barrier
      }
      // The increment dtau/A R is smoothed rather than R: neighbours with very different cell
      // sizes would otherwise pass large extensive residuals into small cells. Its first sweep
      // takes the rows that assemble_in_team gave this thread, so it needs no barrier before it.
      smoother_.smooth_in_team(residual_);
      // The update, and the primitives of the next stage while each cell is at hand.
      const double alpha = stage_coefficient[s];
#pragma omp for schedule(static) reduction(min : first_bad) reduction(+ : limited)
      for (long c = 0; c < cells; ++c) {
        const double f = alpha / (1 + alpha * dtau_[c] * term.a0);
        Conserved& u = U[static_cast<std::size_t>(c)];
        for (int k = 0; k < 4; ++k) u[k] = start_[c][k] - f * residual_[c][k];
        if (scheme_.set_primitive(static_cast<std::size_t>(c), u) && kept_positive(start_[c], scheme_.primitives()[c]))
          continue;
        // Positivity: an increment that would leave the cell without density or pressure is
        // halved until it does not, which is this cell's pseudo-time step shortened for this
        // stage. The step's start is physical, so a short enough step always is; the converged
        // solution, where the increments vanish, is not changed by it.
        bool physical = false;
        double share = 1;
        for (int halving = 0; halving < max_positivity_halvings && !physical; ++halving) {
          share *= 0.5;
          for (int k = 0; k < 4; ++k) u[k] = start_[c][k] - share * f * residual_[c][k];
          physical = scheme_.set_primitive(static_cast<std::size_t>(c), u) &&
                     kept_positive(start_[c], scheme_.primitives()[c]);
        }
        if (physical)
          ++limited;
        else if (c < first_bad)
          first_bad = c;
      }
      if (first_bad < cells) break;  // every thread: the loop's barrier completed the reduction
    }
  }
  if (failure) std::rethrow_exception(failure);
  if (stopped) return false;
  limited_updates_ += limited;
  if (first_bad < cells) throw FlowDiverged(first_bad, U[static_cast<std::size_t>(first_bad)]);
  ++steps_taken_;
  return true;
}

void PseudoTimeSolver::begin_solve(const UnsteadyTerm& term) {
  refresh_every_ = term.steady() ? 1 : std::max(1, settings_.coefficient_refresh);
  steps_taken_ = 0;
}

SolveReport PseudoTimeSolver::solve(std::vector<Conserved>& U, const UnsteadyTerm& term,
                                    const ConvergenceControl& control) {
  ConvergenceMonitor monitor(control);
  begin_solve(term);
  while (step(U, term, nullptr, [&](double r) { return monitor.done(r); })) {}
  return monitor.report();
}

}  // namespace sloshwing::aero_euler

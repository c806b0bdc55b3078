#include "multigrid.hpp"

#include "grid_transfer.hpp"

#include <algorithm>
#include <stdexcept>

namespace sloshwing::aero_euler {
namespace {

bool never(double) { return false; }

}  // namespace

Multigrid::Multigrid(const StructuredGrid& fine_grid, double axis_chord, PseudoTimeSolver& fine,
                     const DissipationSettings& d, const PseudoTimeSettings& p, double mach, InnerBoundary inner,
                     MultigridSettings settings)
    : fine_(fine), settings_(settings) {
  if (!halves_to(fine_grid.ni, fine_grid.nj, settings.levels))
    throw std::invalid_argument("multigrid_levels: " + halving_rule(fine_grid.ni, fine_grid.nj, settings.levels));
  StructuredGrid g = fine_grid;
  coarse_.reserve(static_cast<std::size_t>(std::max(0, settings.levels - 1)));
  for (int l = 1; l < settings.levels; ++l) {
    g = coarsen(g);
    Level& level = coarse_.emplace_back();
    level.metrics = body_metrics(g, axis_chord);
    DissipationSettings coarse = d;
    coarse.constant_eps2 = settings.coarse_eps2;
    level.scheme = std::make_unique<JstScheme>(level.metrics, coarse, mach, inner);
    level.solver = std::make_unique<PseudoTimeSolver>(*level.scheme, p);
    level.stride = 1 << l;
  }
}

void Multigrid::place(const SectionPose& pose) {
  for (Level& level : coarse_) {
    place_grid(level.metrics, pose, level.placed);
    level.scheme->set_geometry(level.placed);
  }
}

UnsteadyTerm Multigrid::term(const Level& level) const {
  return steady_ ? UnsteadyTerm{} : UnsteadyTerm{a0_, &level.history};
}

template <class Operation>
void Multigrid::guarded(const Level& level, Operation&& operation) {
  try {
    operation();
  } catch (const FlowDiverged& e) {
    const long ni = level.metrics.ni, c = e.cell(), s = level.stride;
    throw FlowDiverged((c % ni) * s + fine_ni_ * ((c / ni) * s), e.state());
  }
}

void Multigrid::descend(std::size_t l, const BodyMetrics& above, const std::vector<Conserved>& U_above,
                        const std::vector<Conserved>& residual_above, const UnsteadyTerm& term_above) {
  Level& level = coarse_[l];
  restrict_average(above, U_above, level.U);
  level.restricted = level.U;
  if (!steady_) restrict_average(above, *term_above.history, level.history);
  guarded(level, [&] { level.solver->residual(level.U, term(level), nullptr, level.residual); });
  restrict_sum(above, residual_above, level.forcing);
  for (std::size_t c = 0; c < level.forcing.size(); ++c)
    for (int k = 0; k < 4; ++k) level.forcing[c][k] -= level.residual[c][k];
}

void Multigrid::correct(std::size_t l, const BodyMetrics& above, std::vector<Conserved>& U_above) {
  Level& level = coarse_[l];
  std::vector<Conserved>& change = level.restricted;  // reused: the restriction is not needed again
  for (std::size_t c = 0; c < change.size(); ++c)
    for (int k = 0; k < 4; ++k) change[c][k] = level.U[c][k] - change[c][k];
  add_prolonged(level.metrics, change, above, U_above);
}

void Multigrid::cycle(std::size_t l) {
  Level& level = coarse_[l];
  const UnsteadyTerm t = term(level);
  guarded(level, [&] { level.solver->step(level.U, t, &level.forcing, never); });
  if (l + 1 == coarse_levels_) return;
  guarded(level, [&] { level.solver->residual(level.U, t, &level.forcing, level.residual); });
  descend(l + 1, level.metrics, level.U, level.residual, t);
  for (int g = 0; g < settings_.gamma; ++g) cycle(l + 1);
  correct(l + 1, level.metrics, level.U);
}

SolveReport Multigrid::solve(std::vector<Conserved>& U, const UnsteadyTerm& term, const ConvergenceControl& control,
                             int grids) {
  ConvergenceMonitor monitor(control);
  coarse_levels_ = std::min(coarse_.size(), static_cast<std::size_t>(std::max(1, grids) - 1));
  a0_ = term.a0;
  steady_ = term.steady();
  const BodyMetrics& fine = fine_.scheme().metrics();
  fine_ni_ = fine.ni;
  fine_.begin_solve(term);
  while (fine_.step(U, term, nullptr, [&](double r) { return monitor.done(r); })) {
    if (coarse_levels_ == 0) continue;
    fine_.residual(U, term, nullptr, fine_residual_);
    descend(0, fine, U, fine_residual_, term);
    for (int g = 0; g < settings_.gamma; ++g) cycle(0);
    correct(0, fine, U);
  }
  return monitor.report();
}

}  // namespace sloshwing::aero_euler

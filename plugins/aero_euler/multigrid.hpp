#pragma once
// Full approximation storage (FAS) multigrid for the pseudo-time iterations (Jameson 1983; in dual
// time, Jameson 1991 and Melson, Sanetrik & Atkins 1993). Each coarse grid is made of every second
// node of the one above it (grid_transfer.hpp) and carries its own JST scheme and five-stage
// pseudo-time solver. A cycle on level l:
//   one pseudo-time step of R*_l(U_l) + P_l = 0               (P_0 = 0 on the fine grid)
//   U_{l+1} = average of U_l,  P_{l+1} = sum of [R*_l(U_l) + P_l] - R*_{l+1}(U_{l+1})
//   gamma cycles on level l + 1 (gamma = 1: V cycle, 2: W cycle)
//   U_l += prolonged (U_{l+1} - average of U_l)
// The forcing P makes the coarse problem's solution the restricted fine one, so at convergence the
// coarse grids correct nothing and the fine solution is that of the single grid; they only speed
// the way there, by damping the smooth error components the fine steps barely touch. The real-time
// term is carried down with the same a0 and the averaged history. Convergence is judged on the fine
// grid's residual before each cycle, exactly as for the single grid (PseudoTimeSolver::solve).
#include "grid_metrics.hpp"
#include "jst_scheme.hpp"
#include "o_grid.hpp"
#include "pseudo_time_solver.hpp"

#include <memory>
#include <vector>

namespace sloshwing::aero_euler {

struct MultigridSettings {
  int levels = 1;            // grids built, the fine one included; 1 is the single grid
  int gamma = 1;             // coarse cycles per cycle: 1 (V) or 2 (W)
  double coarse_eps2 = 0.5;  // the coarse grids' second-difference dissipation (< 0: the fine JST)
};

class Multigrid {
 public:
  // `fine_grid` and `fine` are the fine grid and its solver; the coarse grids are built here and
  // use the same scheme and pseudo-time settings. Throws std::invalid_argument when the grid's cell
  // counts cannot be halved levels - 1 times.
  Multigrid(const StructuredGrid& fine_grid, double axis_chord, PseudoTimeSolver& fine, const DissipationSettings& d,
            const PseudoTimeSettings& p, double mach, InnerBoundary inner, MultigridSettings settings);

  // Places the coarse grids at the pose the fine one was placed at.
  void place(const SectionPose& pose);
  // Marches U on the fine grid to control's target with the first `grids` grids (1: the fine one
  // alone). Throws FlowDiverged; from a coarse grid, with the index of the fine cell at the
  // coarse cell's corner and the coarse cell's state.
  SolveReport solve(std::vector<Conserved>& U, const UnsteadyTerm& term, const ConvergenceControl& control, int grids);

 private:
  struct Level {
    BodyMetrics metrics;
    MovingGeometry placed;
    std::unique_ptr<JstScheme> scheme;
    std::unique_ptr<PseudoTimeSolver> solver;
    std::vector<Conserved> U, restricted, forcing, history, residual;
    int stride = 1;  // fine cells per coarse cell along each direction
  };
  // Starts level l (>= 1) from the level above it: its state, history and forcing.
  void descend(std::size_t l, const BodyMetrics& above, const std::vector<Conserved>& U_above,
               const std::vector<Conserved>& residual_above, const UnsteadyTerm& term_above);
  // Level l's step and, below it, its coarse-grid corrections.
  void cycle(std::size_t l);
  // U_above += prolonged (U_l - its restriction).
  void correct(std::size_t l, const BodyMetrics& above, std::vector<Conserved>& U_above);
  UnsteadyTerm term(const Level& level) const;
  // Runs one of level l's operations; a divergence there is reported at the fine cell at the
  // corner of the coarse one.
  template <class Operation>
  void guarded(const Level& level, Operation&& operation);

  PseudoTimeSolver& fine_;
  int fine_ni_ = 0;
  MultigridSettings settings_;
  std::vector<Level> coarse_;  // coarse_[0] is level 1
  std::vector<Conserved> fine_residual_;
  double a0_ = 0;
  bool steady_ = true;
  std::size_t coarse_levels_ = 0;  // of this solve
};

}  // namespace sloshwing::aero_euler

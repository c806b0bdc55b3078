#pragma once
// The keys of the aero_euler plugin, in [aerodynamics], declared once (sloshwing/keys.hpp); every
// one has a default. Where the solver's own structs hold a default (GridParameters,
// DissipationSettings, PseudoTimeSettings, MultigridSettings, ConvergenceControl, FlowSettings)
// the key takes it from them, so the plugin and a test that fills the struct itself start from
// the same value. The grid generator relies on the bounds of the grid keys, which configure
// checks (o_grid.cpp).
#include "jst_scheme.hpp"
#include "multigrid.hpp"
#include "o_grid.hpp"
#include "pseudo_time_solver.hpp"
#include "section_flow.hpp"

#include <sloshwing/keys.hpp>

namespace sloshwing::aero_euler::keys {

// Each key below joins this list as it is declared (sloshwing/keys.hpp).
inline KeyDeclarations declared;

// ---- the O-grid (o_grid.hpp) -------------------------------------------------------------------
inline const IntegerKey cells_around = declared.add(IntegerKey{.name = "cells_around",
                                                               .doc = "grid cells around the aerofoil (even)",
                                                               .lo = 16,
                                                               .hi = 100000,
                                                               .fallback = GridParameters{}.cells_around});
inline const IntegerKey cells_normal = declared.add(IntegerKey{.name = "cells_normal",
                                                               .doc = "grid cells from the wall to the far field",
                                                               .lo = 4,
                                                               .hi = 100000,
                                                               .fallback = GridParameters{}.cells_normal});
inline const NumberKey far_field_radius_chords =
    declared.add(NumberKey{.name = "far_field_radius_chords",
                           .unit = "chords",
                           .doc = "distance of the far field from mid-chord",
                           .bounds = Bounds::closed(5, 200),
                           .fallback = GridParameters{}.far_field_radius});
inline const NumberKey wall_spacing_chords = declared.add(NumberKey{.name = "wall_spacing_chords",
                                                                    .unit = "chords",
                                                                    .doc = "height of the first cell at the wall",
                                                                    .bounds = Bounds::open(0, 0.05),
                                                                    .fallback = GridParameters{}.wall_spacing});
// The layer heights grow by the one ratio that fits cells_normal layers from the wall spacing to
// the far field.
inline const NumberKey max_stretching =
    declared.add(NumberKey{.name = "max_stretching",
                           .doc = "largest growth ratio of the grid's layers; a grid needing more is refused",
                           .bounds = Bounds::open(1, 2),
                           .fallback = GridParameters{}.max_stretching});

// ---- the flow solution -------------------------------------------------------------------------
inline const EnumKey<bool> mode =
    declared.add(EnumKey<bool>{.name = "mode",
                               .doc = "unsteady (BDF2 dual time), or steady: each step is the steady flow at its pose",
                               .choices = {{"unsteady", false}, {"steady", true}},
                               .fallback = FlowSettings{}.steady_mode});
// Steady mode always starts from the steady flow.
inline const EnumKey<bool> initial = declared.add(EnumKey<bool>{.name = "initial",
                                                                .doc = "flow at t = 0 in unsteady mode",
                                                                .choices = {{"free_stream", false}, {"steady", true}},
                                                                .fallback = FlowSettings{}.steady_start});
inline const NumberKey cfl = declared.add(NumberKey{.name = "cfl",
                                                    .doc = "pseudo-time CFL number",
                                                    .bounds = Bounds::open(0, 20),
                                                    .fallback = PseudoTimeSettings{}.cfl});
inline const NumberKey smoothing = declared.add(NumberKey{.name = "smoothing",
                                                          .doc = "implicit residual smoothing strength (<= 1: off)",
                                                          .bounds = Bounds::closed(0, 10),
                                                          .default_text = "cfl / 3"});
inline const IntegerKey coefficient_refresh =
    declared.add(IntegerKey{.name = "coefficient_refresh",
                            .doc = "dual time: pseudo-time steps between new local time steps and smoothing factors",
                            .lo = 1,
                            .hi = 1000,
                            .fallback = PseudoTimeSettings{}.coefficient_refresh});
inline const NumberKey kappa2 = declared.add(NumberKey{.name = "kappa2",
                                                       .doc = "JST second-difference dissipation coefficient",
                                                       .bounds = Bounds::closed(0, 2),
                                                       .fallback = DissipationSettings{}.kappa2});
inline const NumberKey kappa4 = declared.add(NumberKey{.name = "kappa4",
                                                       .doc = "JST fourth-difference dissipation coefficient",
                                                       .bounds = Bounds::closed(0, 0.1),
                                                       .fallback = DissipationSettings{}.kappa4});
inline const NumberKey vacuum_fraction = declared.add(NumberKey{
    .name = "vacuum_fraction",
    .doc =
        "below this fraction of the free stream's pressure or density, first-order dissipation is blended in (0: off)",
    .bounds = Bounds::closed(0, 0.5),
    .fallback = DissipationSettings{}.vacuum_fraction});

// ---- the dual-time inner iterations, per real step ---------------------------------------------
inline const IntegerKey inner_iterations = declared.add(IntegerKey{.name = "inner_iterations",
                                                                   .doc = "most pseudo-time iterations per real step",
                                                                   .lo = 1,
                                                                   .hi = 10'000'000,
                                                                   .fallback = ConvergenceControl{}.max_iterations});
inline const NumberKey inner_residual_drop =
    declared.add(NumberKey{.name = "inner_residual_drop",
                           .doc = "orders of magnitude a step's residual drops below the committed flow's",
                           .bounds = Bounds::open(0, 15),
                           .fallback = ConvergenceControl{}.drop_orders});
inline const EnumKey<bool> on_unconverged =
    declared.add(EnumKey<bool>{.name = "on_unconverged",
                               .doc = "a step whose inner iterations stop at their cap: warn, or stop the run",
                               .choices = {{"warn", false}, {"error", true}},
                               .fallback = false});
// U^n + w (U^n - U^{n-1}) needs fewer iterations to the same target than U^n.
inline const EnumKey<bool> inner_start =
    declared.add(EnumKey<bool>{.name = "inner_start",
                               .doc = "where the inner iterations start: U^n extrapolated in time, or U^n",
                               .choices = {{"extrapolated", true}, {"previous", false}},
                               .fallback = FlowSettings{}.extrapolated_start});
inline const EnumKey<bool> retrial_start = declared.add(
    EnumKey<bool>{.name = "retrial_start",
                  .doc = "a step's next coupling iteration starts where the last one ended, or as the first",
                  .choices = {{"last_trial", true}, {"committed", false}},
                  .fallback = FlowSettings{}.warm_retrials});

// ---- steady solutions and multigrid ------------------------------------------------------------
inline const IntegerKey steady_iterations = declared.add(IntegerKey{.name = "steady_iterations",
                                                                    .doc = "most iterations of a steady solution",
                                                                    .lo = 1,
                                                                    .hi = 10'000'000,
                                                                    .fallback = 6000});
inline const NumberKey steady_residual_drop =
    declared.add(NumberKey{.name = "steady_residual_drop",
                           .doc = "orders of magnitude the residual of a steady solution drops",
                           .bounds = Bounds::open(0, 15),
                           .fallback = 6.0});
// The grids halve the cell counts levels - 1 times. A level count not given is the most up to the
// fallback that the cell counts allow (aero_euler.cpp, read_grid_levels).
inline const IntegerKey multigrid_levels =
    declared.add(IntegerKey{.name = "multigrid_levels",
                            .doc = "grids of the FAS multigrid for steady solutions (1: single grid)",
                            .lo = 1,
                            .hi = 6,
                            .fallback = 3,
                            .default_text = "the most up to 3 that the cell counts allow"});
inline const IntegerKey inner_multigrid_levels =
    declared.add(IntegerKey{.name = "inner_multigrid_levels",
                            .doc = "grids of the multigrid for the dual-time inner iterations",
                            .lo = 1,
                            .hi = 6,
                            .fallback = FlowSettings{}.inner_grids});
inline const EnumKey<int> multigrid_cycle = declared.add(EnumKey<int>{.name = "multigrid_cycle",
                                                                      .doc = "coarse-grid visits per cycle: V 1, W 2",
                                                                      .choices = {{"V", 1}, {"W", 2}},
                                                                      .fallback = MultigridSettings{}.gamma});
inline const NumberKey multigrid_coarse_eps2 =
    declared.add(NumberKey{.name = "multigrid_coarse_eps2",
                           .doc = "coarse grids' second-difference dissipation (< 0: the fine grid's JST)",
                           .bounds = Bounds::closed(-1, 1),
                           .fallback = MultigridSettings{}.coarse_eps2});

}  // namespace sloshwing::aero_euler::keys

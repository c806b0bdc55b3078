#pragma once
// Transfers between an O-grid and the one made of every second of its nodes (multigrid.hpp): coarse
// cell (I, J) is fine cells (2I .. 2I+1, 2J .. 2J+1).
//   coarsen           the coarse grid itself (its faces are the unions of the fine faces)
//   restrict_average  a state: the area-weighted mean of the four fine cells (keeps their totals:
//                     the coarse cell's own area differs a little where its faces are curved)
//   restrict_sum      an extensive residual: the sum of the four
//   add_prolonged     a coarse correction, interpolated bilinearly over the cell centres in index
//                     space (weights 9/16, 3/16, 3/16, 1/16; periodic around, and next to the wall
//                     and the far field from the nearest coarse row only), added to a fine field
#include "gas.hpp"
#include "grid_metrics.hpp"
#include "o_grid.hpp"

#include <string>
#include <vector>

namespace sloshwing::aero_euler {

// Whether ni x nj cells halve to `levels` grids with at least 8 x 2 cells on the coarsest, and
// the rule in words, for the error that refuses a grid.
bool halves_to(int ni, int nj, int levels);
std::string halving_rule(int ni, int nj, int levels);

// Needs even ni and nj.
StructuredGrid coarsen(const StructuredGrid& fine);

void restrict_average(const BodyMetrics& fine, const std::vector<Conserved>& U, std::vector<Conserved>& coarse);
void restrict_sum(const BodyMetrics& fine, const std::vector<Conserved>& R, std::vector<Conserved>& coarse);
void add_prolonged(const BodyMetrics& coarse, const std::vector<Conserved>& correction, const BodyMetrics& fine,
                   std::vector<Conserved>& U);

}  // namespace sloshwing::aero_euler

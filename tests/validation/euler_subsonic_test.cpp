// Grid refinement of the Euler plugin in shock-free subsonic flow (cases/naca64a010_subsonic.toml:
// NACA 64A010, M = 0.5, alpha = 0, steady), through the sloshwing command.
//
// Reference: the exact inviscid flow has no drag and no entropy change (d'Alembert; isentropic
// flow without shocks), so cd and the spurious entropy rms(s / s_inf - 1) are errors of the scheme.
// Grids: 96 x 32, 144 x 48 and 192 x 64 cells with the first cell 0.006, 0.004 and 0.003 chords
// high, so every spacing scales by 1.5 and then by 4/3 (the far field stays at 25 chords). Each
// solve converges six orders. Observed order p = ln(e_coarse / e_fine) / ln(h_coarse / h_fine).
// The JST scheme is second order in smooth flow; measured: entropy p = 1.61 and 1.67, drag
// p = 2.61 and 2.86 (2.65 and 3.18 in the x86-64 baseline build: the finest drag, 5e-5, moves
// with the rounding). The entropy's order is below 2 because the sharp trailing edge and the
// stagnation point are singular points where the fourth-difference dissipation and the
// grid's stretching (it changes with the spacing) do not refine smoothly. Tolerance: p >= 1.5 for
// both errors at both refinements (a first-order scheme, or a dissipation that does not shrink
// with the grid, gives p <= 1), and each error smaller on each finer grid.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/naca64a010_subsonic.toml";

struct Errors {
  double cd, entropy;
};

Errors run_grid(int around, int normal, double wall_spacing) {
  const auto out = scratch_dir() / ("grid_" + std::to_string(around));
  const auto r =
      run_sloshwing("run " + quote(case_file) + " -q --no-progress --out " + quote(out.string()) +
                    " --set simulation.vtk_every=0 --set aerodynamics.cells_around=" + std::to_string(around) +
                    " --set aerodynamics.cells_normal=" + std::to_string(normal) +
                    " --set aerodynamics.wall_spacing_chords=" + std::to_string(wall_spacing));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("not converged"), std::string::npos) << r.output;
  const auto h5 = out / "history.h5";
  return {read_h5_doubles(h5, "/history/scalars/aerodynamics/cd").back(),
          read_h5_doubles(h5, "/history/scalars/aerodynamics/entropy_error").back()};
}

TEST(EulerSubsonic, DragAndSpuriousEntropyFallAtTheSchemesOrder) {
  const std::vector<int> around{96, 144, 192}, normal{32, 48, 64};
  const std::vector<double> spacing{0.006, 0.004, 0.003};
  std::vector<Errors> e;
  for (std::size_t k = 0; k < around.size(); ++k) {
    e.push_back(run_grid(around[k], normal[k], spacing[k]));
    std::cout << around[k] << " x " << normal[k] << ": cd = " << e.back().cd << ", entropy error = " << e.back().entropy
              << "\n";
  }
  for (std::size_t k = 1; k < e.size(); ++k) {
    const double ratio = double(around[k]) / double(around[k - 1]);
    ASSERT_GT(e[k].cd, 0.0);  // the drag error keeps its sign: the grids are in the asymptotic range
    const double p_cd = std::log(e[k - 1].cd / e[k].cd) / std::log(ratio);
    const double p_entropy = std::log(e[k - 1].entropy / e[k].entropy) / std::log(ratio);
    std::cout << around[k - 1] << " -> " << around[k] << ": observed order, drag " << p_cd << ", entropy " << p_entropy
              << "\n";
    EXPECT_LT(e[k].cd, e[k - 1].cd);
    EXPECT_LT(e[k].entropy, e[k - 1].entropy);
    EXPECT_GE(p_cd, 1.5);
    EXPECT_GE(p_entropy, 1.5);
  }
}

}  // namespace

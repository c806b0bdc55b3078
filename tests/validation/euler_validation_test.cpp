// The Euler plugin on the cases it is meant for (cases/naca64a010_steady.toml,
// cases/isogai_flutter.toml), through the sloshwing command. The steady case on three grids takes
// about half a minute; the flutter runs take minutes and are labelled slow.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <regex>
#include <string>

namespace {

using namespace sloshwing::test;

const std::string cases = std::string(SLOSHWING_SOURCE_DIR) + "/cases/";

TEST(EulerSteady, Naca64a010AtMach08ConvergesSixOrdersSymmetrically) {
  // alpha = 0 on a symmetric aerofoil: the converged lift and moment must vanish to round-off of
  // the converged residual; the residual must drop six orders (the design's criterion). cd on
  // three grids (the case's 160 x 48, one coarser, one finer, the same first-cell height): wave
  // drag of the weak shocks, positive and small on each, printed for the grid study.
  struct Grid {
    const char* name;
    std::string sets;
  };
  const Grid grids[] = {{"128 x 40", "--set aerodynamics.cells_around=128 --set aerodynamics.cells_normal=40"},
                        {"160 x 48", ""},
                        {"192 x 64", "--set aerodynamics.cells_around=192 --set aerodynamics.cells_normal=64"}};
  for (const Grid& grid : grids) {
    const auto out = scratch_dir() / ("grid_" + std::string(grid.name).substr(0, 3));
    const auto r = run_sloshwing("run " + quote(cases + "naca64a010_steady.toml") + " --no-progress --out " +
                                 quote(out.string()) + " --set simulation.vtk_every=0 " + grid.sets);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("residual down ([0-9.]+) orders"))) << r.output;
    const double orders = std::stod(m[1]);
    const double cl = read_h5_doubles(out / "history.h5", "/history/scalars/aerodynamics/cl").back();
    const double cd = read_h5_doubles(out / "history.h5", "/history/scalars/aerodynamics/cd").back();
    std::cout << grid.name << ": residual down " << orders << " orders, cl " << cl << ", cd " << cd << "\n";
    EXPECT_GE(orders, 6.0) << grid.name;
    EXPECT_LT(std::abs(cl), 1e-8) << grid.name;
    EXPECT_GT(cd, 0.0) << grid.name;   // a weak shock at M = 0.8: wave drag, never thrust
    EXPECT_LT(cd, 0.01) << grid.name;
  }
}

// Growth of the pitch response over a run: the largest |alpha| in the last third over that in the
// first third after the impulsive start.
double growth_ratio(const std::filesystem::path& h5) {
  const auto a = read_h5_doubles(h5, "/history/scalars/structure/alpha");
  const std::size_t n = a.size();
  double first = 0, last = 0;
  for (std::size_t i = 1; i < n / 3; ++i) first = std::max(first, std::abs(a[i]));
  for (std::size_t i = 2 * n / 3; i < n; ++i) last = std::max(last, std::abs(a[i]));
  return last / first;
}

TEST(EulerFlutter, IsogaiCaseAAtMach0825DecaysBelowAndGrowsAboveSlow) {
  // Alonso & Jameson (1994) and the paper's Fig. 6 put the boundary at M = 0.825 near V_f = 0.6
  // (the transonic dip); 0.4 must decay and 0.8 grow. A coarse grid (128 x 40) keeps the run short;
  // the margin of 0.2 either side of the boundary covers its grid dependence.
  const std::string coarse = " --set aerodynamics.cells_around=128 --set aerodynamics.cells_normal=40"
                             " --set simulation.periods=6 --set simulation.vtk_every=0";
  double ratio[2];
  const double speeds[2] = {0.4, 0.8};
  for (int i = 0; i < 2; ++i) {
    const auto out = scratch_dir() / ("vf" + std::to_string(i));
    const auto r = run_sloshwing("run " + quote(cases + "isogai_flutter.toml") + " -q --no-progress --out " +
                                 quote(out.string()) + coarse + " --set structure.speed_index=" + std::to_string(speeds[i]));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ratio[i] = growth_ratio(out / "history.h5");
    std::cout << "V_f = " << speeds[i] << ": |alpha| last third / first third = " << ratio[i] << "\n";
  }
  EXPECT_LT(ratio[0], 1.0);
  EXPECT_GT(ratio[1], 1.0);
}

}  // namespace

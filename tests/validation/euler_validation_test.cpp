// The Euler plugin on the cases it is meant for (cases/naca64a010_steady.toml,
// cases/isogai_flutter.toml and cases/isogai_flutter_above.toml), through the sloshwing command.
// The steady case on three grids takes about half a minute; the flutter runs take minutes and
// are labelled slow.
#include "analysis/response_analysis.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;

const std::string cases = std::string(SLOSHWING_SOURCE_DIR) + "/cases/";

TEST(EulerSteady, Naca64a010AtMach08ConvergesSixOrdersSymmetrically) {
  // alpha = 0 on a symmetric aerofoil: the converged lift and moment must vanish to round-off of
  // the converged residual; the residual must drop six orders (the design's criterion). cd on
  // three grids (the case's 160 x 48, one coarser, one finer, the same first-cell height): wave
  // drag of the weak shocks, positive and small on each, and converging: it falls with each
  // refinement and by less each time. The refinement ratios (1.25 and 1.2 around, 1.2 and 1.33
  // outward) make the second change the smaller one for any order of at least one.
  struct Grid {
    const char* name;
    std::string sets;
  };
  const Grid grids[] = {{"128 x 40", "--set aerodynamics.cells_around=128 --set aerodynamics.cells_normal=40"},
                        {"160 x 48", ""},
                        {"192 x 64", "--set aerodynamics.cells_around=192 --set aerodynamics.cells_normal=64"}};
  std::vector<double> cds;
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
    const double cm = read_h5_doubles(out / "history.h5", "/history/scalars/aerodynamics/cm").back();
    std::cout << grid.name << ": residual down " << orders << " orders, cl " << cl << ", cm " << cm << ", cd " << cd
              << "\n";
    cds.push_back(cd);
    EXPECT_GE(orders, 6.0) << grid.name;
    EXPECT_LT(std::abs(cl), 1e-8) << grid.name;
    EXPECT_LT(std::abs(cm), 1e-8) << grid.name;
    EXPECT_GT(cd, 0.0) << grid.name;  // a weak shock at M = 0.8: wave drag, never thrust
    EXPECT_LT(cd, 0.01) << grid.name;
  }
  ASSERT_EQ(cds.size(), 3u);
  EXPECT_LT(cds[1], cds[0]);
  EXPECT_LT(cds[2], cds[1]);
  EXPECT_LT(cds[1] - cds[2], cds[0] - cds[1]);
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
  // Alonso & Jameson (1994) and the paper's Fig. 6 put the boundary at M = 0.825 between V_f = 0.5
  // and 0.7 (the transonic dip). The two cases as they are (160 x 48, 10 periods, about a minute
  // each on 2 cores): isogai_flutter at 0.5 must decay, isogai_flutter_above at 0.7 grow. The test
  // asserts the sign of the growth only; the ratios are printed.
  const char* names[2] = {"isogai_flutter", "isogai_flutter_above"};
  double ratio[2];
  sloshwing::analysis::ResponseKind kind[2];
  for (int i = 0; i < 2; ++i) {
    const auto out = scratch_dir() / names[i];
    const auto r = run_sloshwing("run " + quote(cases + names[i] + ".toml") + " -q --no-progress --out " +
                                 quote(out.string()) + " --set simulation.vtk_every=0");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ratio[i] = growth_ratio(out / "history.h5");
    std::cout << names[i] << ": |alpha| last third / first third = " << ratio[i] << "\n";
    // The classifier on these real records (its rule: analysis/response_analysis.hpp).
    kind[i] = sloshwing::analysis::analyze_history(out / "history.h5", {}).quantities.front().kind;
  }
  EXPECT_LT(ratio[0], 1.0);
  EXPECT_GT(ratio[1], 1.0);
  EXPECT_EQ(kind[0], sloshwing::analysis::ResponseKind::decaying);
  EXPECT_EQ(kind[1], sloshwing::analysis::ResponseKind::growing);
}

}  // namespace

// The flutter boundary found by time marching (`sloshwing boundary`: runs of the coupled
// pitch_plunge + aero_linear scene, growth rate of the pitch response, regula falsi on its zero)
// against the p-k solution of the same section on Theodorsen's function.
//
// Tolerance 1%: the time-domain model uses R.T. Jones's two-exponential approximation of Wagner's
// function, which moves the p-k flutter speed by 0.6% for both sections below (printed); the
// boundary search stops at a bracket of 0.1%, and Newmark's period error at 100-200 steps per
// period is below 0.1%. Against p-k on Jones's own C(k) the agreement must be 0.3%.
#include "flutter/flutter_point.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace {

using namespace sloshwing::test;
using namespace sloshwing::flutter;

double boundary_from_csv(const std::filesystem::path& csv) {
  std::istringstream in(read_text(csv));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  // mach,found,speed_index,...
  std::vector<std::string> cells;
  std::stringstream rs(row);
  for (std::string c; std::getline(rs, c, ',');) cells.push_back(c);
  EXPECT_GE(cells.size(), 3u) << row;
  EXPECT_EQ(cells.at(1), "1") << row;
  return std::stod(cells.at(2));
}

double run_boundary(const std::string& case_name, const std::string& arguments) {
  const auto out = scratch_dir() / case_name;
  // The linear section may grow far past the model's range above the boundary; the growth rate is
  // what is measured, so the section's stop limits are lifted.
  const auto r =
      run_sloshwing("boundary " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/" + case_name) + " --out " +
                    quote(out.string()) + " " + arguments +
                    " --set simulation.vtk_every=0 --set structure.limit_alpha_deg=1e6 --set structure.limit_h=1e9");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return boundary_from_csv(out / "boundary.csv");
}

TEST(TimeMarchingBoundary, IsogaiCaseAIncompressibleMatchesPk) {
  const TypicalSection s = section_of({60, 1.8, 3.48, 1.0}, -2.0);  // mu, x_alpha, r_alpha^2, w_h/w_a; a
  const double exact = find_flutter(s, AeroOptions{}).value().flutter_speed_index;
  const double jones = find_flutter(s, AeroOptions{TheodorsenModel::jones}).value().flutter_speed_index;
  const double marched = run_boundary("isogai_linear_flutter.toml", "--vf 2.0,2.8");
  std::cout << "Isogai A: time marching V_f = " << marched << "; p-k " << exact << " (exact C(k)), " << jones
            << " (Jones)\n";
  EXPECT_NEAR(marched / exact, 1.0, 0.01);
  EXPECT_NEAR(marched / jones, 1.0, 0.003);
}

TEST(TimeMarchingBoundary, HodgesPierceSectionMatchesPk) {
  // cases/hodges_pierce_pk.toml fixes omega_alpha = 62.83 rad/s and b = 1 m, so the search runs on
  // the free-stream speed U and V = U / (b omega_alpha).
  const TypicalSection s = section_of({20, 0.1, 0.24, 0.4}, -0.2);
  const double exact = find_flutter(s, AeroOptions{}).value().speed_index;
  const double jones = find_flutter(s, AeroOptions{TheodorsenModel::jones}).value().speed_index;
  const double marched = run_boundary("hodges_pierce_pk.toml",
                                      "--key reference.speed --vf 100,180 --set simulation.periods=40 "
                                      "--set aerodynamics.plugin='\"aero_linear\"'") /
                         62.83;
  std::cout << "Hodges & Pierce: time marching V = " << marched << "; p-k " << exact << " (exact C(k)), " << jones
            << " (Jones)\n";
  EXPECT_NEAR(marched / exact, 1.0, 0.01);
  EXPECT_NEAR(marched / jones, 1.0, 0.003);
}

}  // namespace

// The strongly coupled, iterated, subcycled scheme against the exact solution of a 2-DOF linear
// system split across two plugins (cases/two_mass_exact.toml).
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <iostream>
#include <numeric>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/two_mass_exact.toml";

// Parameters of cases/two_mass_exact.toml.
constexpr double m1 = 1.0, k1 = 40.0, m2 = 0.5, k2 = 25.0, y1_0 = 0.1, t_end = 4.0;

// y1(t) of the monolithic system from its normal modes: both masses start at rest, y2(0) = y1(0).
double exact_y1(double t) {
  Eigen::Matrix2d M, K;
  M << m1, 0, 0, m2;
  K << k1 + k2, -k2, -k2, k2;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(K, M);
  const Eigen::Matrix2d phi = modes.eigenvectors();  // M-orthonormal
  const Eigen::Vector2d q0 = phi.transpose() * M * Eigen::Vector2d(y1_0, y1_0);
  double y = 0;
  for (int i = 0; i < 2; ++i) y += phi(0, i) * q0(i) * std::cos(std::sqrt(modes.eigenvalues()(i)) * t);
  return y;
}

struct RunResult {
  double y1_end = 0;
  double total_iterations = 0;
  std::size_t steps = 0;
};

RunResult run_case(const std::string& sets, const std::string& tag) {
  const auto out = scratch_dir() / tag;
  const auto r =
      run_sloshwing("run " + quote(case_file) + " --no-progress -q --out " + quote(out.string()) + " " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto h5 = out / "history.h5";
  const auto y = read_h5_column(h5, "/history/motion", "y");
  const auto t = read_h5_doubles(h5, "/history/t");
  const auto iterations = read_h5_doubles(h5, "/history/iterations");
  RunResult res;
  res.steps = t.size();
  EXPECT_NEAR(t.back(), t_end, 1e-9);
  res.y1_end = y.back();
  res.total_iterations = std::accumulate(iterations.begin(), iterations.end(), 0.0);
  return res;
}

TEST(CoupledExact, SecondOrderConvergenceToTheMonolithicSolution) {
  const double exact = exact_y1(t_end);
  std::vector<double> errors;
  for (const char* dt : {"0.02", "0.01", "0.005"}) {
    const auto r = run_case(std::string("--set simulation.dt=") + dt, std::string("dt") + dt);
    errors.push_back(std::abs(r.y1_end - exact));
    std::cout << "dt " << dt << ": y1(4) = " << r.y1_end << ", exact " << exact << ", error " << errors.back() << ", "
              << r.total_iterations / r.steps << " iterations per step\n";
  }
  // Newmark-beta and linear interpolation of the body inside the fuel substeps are each 2nd order,
  // so halving dt divides the error by 4: the observed order must lie in [1.8, 2.2].
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    std::cout << "observed order " << order << "\n";
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 2.2);
  }
  EXPECT_LT(errors.back(), 2e-3 * y1_0);  // and the finest run is close to the exact answer
}

TEST(CoupledExact, SubcyclingConvergesToTheSameSolution) {
  // With the fuel substeps refined at a fixed coupled dt, the answer changes only by the fuel's
  // own time error, far below the error of the coupled step.
  const auto one = run_case("--set coupling.fuel_substeps=1", "sub1");
  const auto sixteen = run_case("--set coupling.fuel_substeps=16", "sub16");
  const double exact = exact_y1(t_end);
  EXPECT_LT(std::abs(sixteen.y1_end - exact), 1.5 * std::abs(one.y1_end - exact) + 1e-6);
  EXPECT_NEAR(sixteen.y1_end, one.y1_end, 0.05 * y1_0);
}

TEST(CoupledExact, AitkenNeedsFewerIterationsThanConstantRelaxation) {
  const auto aitken = run_case("--set coupling.relaxation='\"aitken\"'", "aitken");
  const auto constant =
      run_case("--set coupling.relaxation='\"constant\"' --set coupling.relaxation_factor=0.5", "constant");
  std::cout << "iterations over " << aitken.steps << " steps: Aitken " << aitken.total_iterations << ", constant (0.5) "
            << constant.total_iterations << "\n";
  EXPECT_LT(aitken.total_iterations, constant.total_iterations);
  // Both reach the same converged solution (tolerance 1e-10 relative to the step's change).
  EXPECT_NEAR(aitken.y1_end, constant.y1_end, 1e-6 * y1_0);
}

TEST(CoupledExact, AutomaticSubstepsFollowTheFuelStableStep) {
  // stable_dt 0.003 with the default safety 0.9 needs ceil(0.02 / 0.0027) = 8 substeps; the
  // history records the count and the run agrees with an explicit 8.
  const auto out = scratch_dir() / "auto";
  const auto r = run_sloshwing("run " + quote(case_file) + " --no-progress -q --out " + quote(out.string()) +
                               " --set fuel.stable_dt=0.003 --set coupling.fuel_substeps='\"auto\"'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto substeps = read_h5_doubles(out / "history.h5", "/history/scalars/coupling/fuel_substeps");
  ASSERT_GT(substeps.size(), 1u);
  for (std::size_t i = 1; i < substeps.size(); ++i) EXPECT_EQ(substeps[i], 8.0) << "step " << i;  // row 0: t = 0
  // No step of this smooth run was taken again (the column marks those that were).
  const auto taken_again = read_h5_doubles(out / "history.h5", "/history/scalars/coupling/taken_again");
  ASSERT_EQ(taken_again.size(), substeps.size());
  for (double v : taken_again) EXPECT_EQ(v, 0.0);
  const auto fixed = run_case("--set coupling.fuel_substeps=8 --set fuel.stable_dt=0.003", "fixed8");
  const auto motion = read_h5_doubles(out / "history.h5", "/history/motion");
  EXPECT_DOUBLE_EQ(motion[motion.size() - 9 + 1], fixed.y1_end);
}

}  // namespace

// The fuel's work on the section (tests/bench/fuel_work.py) on cases/isogai_fuel_internal_40_in_vacuo.toml:
// the fuelled section swinging without air, where every joule the fuel's load gives or takes
// beyond the rigid fuel's shows in the pitch.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

// The fuel's damping ratio over each window, from fuel_work.py's table.
std::vector<double> fuel_zetas(const std::string& output) {
  std::vector<double> zetas;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0 || line.find("no flow") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, '|');) cells.push_back(c);
    zetas.push_back(std::stod(cells.at(4)));  // "", record, periods, w, fuel, aero
  }
  return zetas;
}

std::vector<double> swing(const std::string& name, const std::string& sets) {
  const fs::path out = scratch_dir() / name;
  const auto run =
      run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_fuel_internal_40_in_vacuo.toml") +
                    " -q --no-progress --out " + quote(out.string()) +
                    " --set simulation.periods=6 --set simulation.vtk_every=0 " + sets);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto r = run_shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SLOSHWING_PYTHON) + " " +
                           quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/bench/fuel_work.py") + " " +
                           quote(out.string()) + " --window 4 --skip 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return fuel_zetas(r.output);
}

TEST(FuelWork, RebuildsTheRigidFuelsLoadExactly) {
  // fuel_frozen's load is the rigid fuel's formula itself (toolkit/rigid_fuel_loads.hpp), which
  // fuel_work.py builds again in Python from the history's motion and fuel.rest_* parameters.
  // Pitched 20 deg about Isogai's axis at 6.7 rad/s (a prescribed motion: the loads and the motion
  // of each row are of one instant) the tank's centripetal and tangential accelerations reach
  // several g, so every term shows: they agree at every row to round-off.
  const fs::path out = scratch_dir() / "forced";
  const auto run =
      run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_tank_forced_pitch.toml") +
                    " -q --no-progress --out " + quote(out.string()) +
                    " --set simulation.periods=2 --set structure.pitch_amplitude_deg=20"
                    " --set 'fuel.plugin=\"fuel_frozen\"'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto r = run_shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SLOSHWING_PYTHON) + " " +
                           quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/bench/fuel_work.py") + " " +
                           quote(out.string()) + " --window 2 --skip 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto at = r.output.find("forced: fx ");
  ASSERT_NE(at, std::string::npos) << r.output;
  double fx = 1, fy = 1, mz = 1;
  ASSERT_EQ(std::sscanf(r.output.c_str() + at, "forced: fx %lf, fy %lf, mz %lf", &fx, &fy, &mz), 3) << r.output;
  EXPECT_LT(fx, 1e-12);
  EXPECT_LT(fy, 1e-12);
  EXPECT_LT(mz, 1e-12);
  EXPECT_LT(std::abs(fuel_zetas(r.output).at(0)), 1e-9);
}

TEST(FuelWork, FrozenFuelDoesNoWorkInTheCoupledSwing) {
  // In a coupled step the loads come from the coupling's last guess and the motion is the
  // structure's answer to it, within the coupling tolerance; over whole cycles the work beyond
  // the rigid fuel's still averages to nothing.
  const auto zetas = swing("frozen", "--set 'fuel.plugin=\"fuel_frozen\"'");
  ASSERT_EQ(zetas.size(), 1u);
  EXPECT_LT(std::abs(zetas[0]), 1e-6);
}

TEST(FuelWork, TheLastSubstepsLoadsDampTheSwingAndTheDefaultCentredOnesDoNot) {
  // Swinging at 0.1-0.15 deg and 4.9 rad/s, far above the tank's first slosh mode, the fuel in
  // linear theory moves with its tank (tank_response_test.cpp): it may trade energy with its
  // slosh modes, but a steady drain is dissipation, which a liquid this nearly inviscid does not
  // have. At dx 8 cm the last substep's loads drain the swing as a damping ratio of 0.067-0.071
  // would (2026-12-25): more than 0.03 is asserted. Their mean carried to the step's end, the
  // plugin's default (loads = "step_centred", run here without naming it), drains 0.0002: within
  // 0.003, a tenth of that.
  const auto sampled =
      swing("last_substep", "--set fuel.fuel_sph.dx=0.08 --set 'fuel.fuel_sph.loads=\"last_substep\"'");
  const auto centred = swing("default", "--set fuel.fuel_sph.dx=0.08");
  ASSERT_EQ(sampled.size(), 1u);
  ASSERT_EQ(centred.size(), 1u);
  EXPECT_GT(sampled[0], 0.03);
  EXPECT_LT(std::abs(centred[0]), 0.003);
}

}  // namespace

// A fuelled scene restarted from a restart file continues bit for bit with what the coupling
// carries from step to step: the quasi-Newton columns of earlier steps
// (cases/isogai_fuel_internal_40.toml keeps 4; /relaxation_columns) and, with
// [coupling] fuel_in_iterations = "rigid_inertia", the fuel's estimate between passes (its fitted
// response and the last committed step it extrapolates from; /fuel_estimates), so the restarted
// coupling iterates as the uninterrupted one. The scene is coarsened to keep the test short: SPH
// dx 12 cm, a 64 x 24 Euler grid (wall spacing 0.01, far field at 8 chords) started from the free
// stream, 20 steps, the restart at step 10.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string kCoarseScene =
    " -q --no-progress --set simulation.periods=0.5 --set simulation.restart_every=10 --set simulation.vtk_every=0"
    " --set reference.mach=0.825 --set fuel.fuel_sph.dx=0.12 --set aerodynamics.cells_around=64"
    " --set aerodynamics.cells_normal=24 --set aerodynamics.far_field_radius_chords=8"
    " --set aerodynamics.wall_spacing_chords=0.01 --set 'aerodynamics.initial=\"free_stream\"'";
const std::string kRigidInertia = " --set 'coupling.fuel_in_iterations=\"rigid_inertia\"'";

std::string case_file() { return quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_fuel_internal_40.toml"); }

// The coarse scene run whole into `whole` with `first_sets`, copied to `resumed` and continued
// there from its step-10 restart file with `then_sets`.
void run_and_resume(const fs::path& whole, const fs::path& resumed, const std::string& first_sets,
                    const std::string& then_sets) {
  const auto first =
      run_sloshwing("run " + case_file() + " --out " + quote(whole.string()) + kCoarseScene + first_sets);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  fs::copy(whole, resumed, fs::copy_options::recursive);
  const auto second =
      run_sloshwing("run " + case_file() + " --out " + quote(resumed.string()) + " --restart " +
                    quote((resumed / "restart" / "restart_000010.h5").string()) + kCoarseScene + then_sets);
  ASSERT_EQ(second.exit_code, 0) << second.output;
}

void expect_restart_continues_bit_for_bit(const std::string& extra_sets) {
  const auto out = scratch_dir();
  const fs::path whole = out / "whole", resumed = out / "resumed";
  run_and_resume(whole, resumed, extra_sets, extra_sets);
  if (::testing::Test::HasFatalFailure()) return;
  const auto a = read_h5_doubles(whole / "history.h5", "/history/motion");
  const auto b = read_h5_doubles(resumed / "history.h5", "/history/motion");
  ASSERT_EQ(a.size(), 21u * 9);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "motion value " << k;
  EXPECT_EQ(read_h5_doubles(whole / "history.h5", "/history/iterations"),
            read_h5_doubles(resumed / "history.h5", "/history/iterations"));
}

TEST(FuelledRestart, ContinuesBitForBitWithTheQuasiNewtonColumnsOfEarlierSteps) {
  expect_restart_continues_bit_for_bit("");
}

TEST(FuelledRestart, ContinuesBitForBitWithTheFuelEstimatedBetweenPasses) {
  expect_restart_continues_bit_for_bit(kRigidInertia);
}

// With loads = "step_centred" the fuel's load carries each step's mean on from the previous
// step's, which the fuel's restart state keeps ("step_mean_loads"): without it the restarted
// step's load, and so its motion, would differ.
TEST(FuelledRestart, ContinuesBitForBitWithTheCentredLoadsLastStepMean) {
  expect_restart_continues_bit_for_bit(kRigidInertia + " --set 'fuel.fuel_sph.loads=\"step_centred\"'");
}

// A run of "rigid_inertia" may go on with every fuel pass ("full"), for a stretch where the
// estimate does not converge: the restart file's estimates are then not needed, and the run goes
// on from the same committed state.
TEST(FuelledRestart, ARunOfTheFuelEstimatedBetweenPassesGoesOnWithEveryPass) {
  const auto out = scratch_dir();
  const fs::path whole = out / "whole", resumed = out / "resumed";
  run_and_resume(whole, resumed, kRigidInertia, " --set 'coupling.fuel_in_iterations=\"full\"'");
  if (::testing::Test::HasFatalFailure()) return;
  const auto a = read_h5_doubles(whole / "history.h5", "/history/motion");
  const auto b = read_h5_doubles(resumed / "history.h5", "/history/motion");
  ASSERT_EQ(b.size(), 21u * 9);
  for (std::size_t k = 0; k < 11 * 9; ++k) ASSERT_EQ(a[k], b[k]) << "motion value " << k << ", before the restart";
  // After it the two converge the same steps to the coupling's tolerance (1e-3 of each
  // quantity's change over the step): the pitch within a hundredth of its largest value.
  const auto pitch_whole = read_h5_column(whole / "history.h5", "/history/motion", "theta");
  const auto pitch_resumed = read_h5_column(resumed / "history.h5", "/history/motion", "theta");
  double peak = 0, apart = 0;
  for (std::size_t row = 0; row < pitch_whole.size(); ++row) {
    peak = std::max(peak, std::abs(pitch_whole[row]));
    apart = std::max(apart, std::abs(pitch_whole[row] - pitch_resumed[row]));
  }
  EXPECT_GT(peak, 0);
  EXPECT_LE(apart, 1e-2 * peak);
}

}  // namespace

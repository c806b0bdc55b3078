// `sloshwing contract`, the check every plugin here runs through sloshwing_add_plugin_test: it
// passes a plugin that keeps the contract of plugin.hpp and fails, with exit code 4 and the
// check named, one that does not (test_tuned_mass with leaky_trial: each trial starts from the
// last trial instead of the committed state). Case: tests/integration/cases/two_mass_exact.toml.
// A plugin that declares warm retrials (aero_euler's retrial_start = "last_trial") is said not to
// be checked bit for bit (cases/isogai_flutter.toml on a coarse grid).
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

const std::string two_mass = quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/two_mass_exact.toml");

TEST(PluginContract, PassesAPluginThatKeepsItAndFailsOneThatLeaksItsTrials) {
  auto r = run_sloshwing("contract " + two_mass);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("test_tuned_mass      repeated trial:  pass"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("contract: pass"), std::string::npos) << r.output;

  r = run_sloshwing("contract " + two_mass + " --set fuel.leaky_trial=true");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("test_tuned_mass      repeated trial:  FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("advance twice from the same committed state with the same input differs"), std::string::npos)
      << r.output;

  r = run_sloshwing("contract " + two_mass + " --steps 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(PluginContract, AWarmRetrialIsDeclaredAndNotCheckedBitForBit) {
  const std::string flutter =
      quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_flutter.toml") +
      " --steps 2 --set aerodynamics.cells_around=64 --set aerodynamics.cells_normal=24"
      " --set aerodynamics.far_field_radius_chords=8 --set aerodynamics.wall_spacing_chords=0.01";
  auto r = run_sloshwing("contract " + flutter);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not checked bit for bit: the plugin declares warm_retrials()"), std::string::npos)
      << r.output;
}

// With retrials from the committed flow the Euler plugin is checked bit for bit, and passes: the
// step's work counts (inner_iterations_step, which the trials add to) are the only values the trace
// check leaves out, because the plugin reports them with ScalarSink::add_work.
TEST(PluginContract, ColdRetrialsPassBitForBitWithTheWorkCountsLeftOutOfTheTrace) {
  const std::string flutter =
      quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_flutter.toml") +
      " --steps 2 --set aerodynamics.cells_around=64 --set aerodynamics.cells_normal=24"
      " --set aerodynamics.far_field_radius_chords=8 --set aerodynamics.wall_spacing_chords=0.01"
      " --set 'aerodynamics.retrial_start=\"committed\"'";
  auto r = run_sloshwing("contract " + flutter);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("not checked"), std::string::npos) << r.output;
}

}  // namespace

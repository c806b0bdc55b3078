// Plugin keys declared once (sloshwing/keys.hpp): `sloshwing plugins --keys NAME` prints what a
// plugin declares, every plugin here declares its keys, the key tables of docs/ are those lists
// (core/scripts/readme_keys.py --check), and a plugin that reads a key it does not declare is
// stopped as a plugin defect (test_spring_mass reads undeclared_key when a case gives it).
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

TEST(PluginKeys, EveryPluginDeclaresItsKeysAndThePluginsCommandPrintsThem) {
  for (const char* plugin : {"pitch_plunge", "hinged_box", "prescribed", "aero_linear", "aero_euler", "fuel_frozen",
                             "fuel_pendulum", "fuel_sph"}) {
    const auto r = run_sloshwing(std::string("plugins --keys ") + plugin + " --markdown");
    EXPECT_EQ(r.exit_code, 0) << plugin << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("| key | type | default | range | unit | meaning |\n", 0), 0u) << r.output;
  }
  auto r = run_sloshwing("plugins --keys fuel_pendulum");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fuel_pendulum.modes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[1, 50]"), std::string::npos) << r.output;
  r = run_sloshwing("plugins --keys fuel_sphh");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("did you mean 'fuel_sph'"), std::string::npos) << r.output;
}

TEST(PluginKeys, TheReadmeTablesAreThePluginsDeclarations) {
  const auto r = run_shell(std::string(SLOSHWING_PYTHON) + " " +
                           quote(std::string(SLOSHWING_SOURCE_DIR) + "/core/scripts/readme_keys.py") +
                           " --check --sloshwing " + quote(SLOSHWING_EXE));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("key blocks match"), std::string::npos) << r.output;
}

TEST(PluginKeys, APluginThatReadsAKeyItDoesNotDeclareIsStopped) {
  const std::string two_mass =
      quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/two_mass_exact.toml");
  auto r = run_sloshwing("check " + two_mass);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run_sloshwing("check " + two_mass + " --set structure.undeclared_key=1.0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("read the key 'undeclared_key', which its key list (keys()) does not declare"),
            std::string::npos)
      << r.output;
}

}  // namespace

// The SDK as a user meets it: install sloshwing, build the example plugin in tests/sdk_example
// out of tree with find_package(sloshwing), run the installed sloshwing with it, and run its
// contract test (sloshwing_add_plugin_test) with ctest.
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

TEST(SdkOutOfTree, BuildAndRunTheExamplePlugin) {
  const auto dir = scratch_dir();
  const auto prefix = dir / "prefix";
  const std::string example = std::string(SLOSHWING_SOURCE_DIR) + "/tests/sdk_example";

  auto r = run_shell("cmake --install " + quote(SLOSHWING_BINARY_DIR) + " --prefix " + quote(prefix.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(prefix / "include" / "sloshwing" / "sloshwing.hpp"));

  r = run_shell("cmake -S " + quote(example) + " -B " + quote((dir / "build").string()) +
                " -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=" + quote(prefix.string()) + " && cmake --build " +
                quote((dir / "build").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir / "build" / "libsloshwing_pitch_damper.so"));

  // The installed executable finds its own plugins under <prefix>/lib/sloshwing/plugins and the
  // example through --plugin-path.
  const std::string sloshwing = "env -u SLOSHWING_PLUGIN_PATH " + quote((prefix / "bin" / "sloshwing").string());
  r = run_shell(sloshwing + " plugins --plugin-path " + quote((dir / "build").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("pitch_damper"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pitch_plunge"), std::string::npos) << r.output;

  const auto out = dir / "out";
  r = run_shell(sloshwing + " run " + quote(example + "/case.toml") + " -q --no-progress --plugin-path " +
                quote((dir / "build").string()) + " --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // A damper takes energy out: the section's energy falls (about 0.5% of critical damping in
  // pitch over 10 periods leaves roughly half the energy).
  const auto energy = read_h5_doubles(out / "history.h5", "/history/scalars/structure/energy");
  ASSERT_EQ(energy.size(), 1001u);
  EXPECT_LT(energy.back(), 0.9 * energy.front());
  EXPECT_GT(energy.back(), 0.1 * energy.front());

  // The example's contract test (sloshwing_add_plugin_test): the installed executable, imported as
  // sloshwing::sloshwing from the package, runs `sloshwing contract` on the plugin just built.
  r = run_shell("env -u SLOSHWING_PLUGIN_PATH ctest --test-dir " + quote((dir / "build").string()) +
                " --output-on-failure");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("contract_pitch_damper"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("100% tests passed"), std::string::npos) << r.output;
}

}  // namespace

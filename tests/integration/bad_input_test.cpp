// Bad input of every kind: each is refused with exit code 2 and a message that names the file, the
// line and the key, and nothing crashes. Also the loader's error paths, with deliberately broken
// plugins from tests/plugins.
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

// A valid case the malformed variants start from.
const std::string valid_case =
    "[simulation]\n"                   // 1
    "dt = 0.01\n"                      // 2
    "steps = 5\n"                      // 3
    "vtk_every = 0\n"                  // 4
    "[structure]\n"                    // 5
    "plugin = \"test_spring_mass\"\n"  // 6
    "mass = 1.0\n"                     // 7
    "stiffness = 10.0\n";              // 8

struct BadCase {
  std::string name;
  std::string text;
  std::string expected;  // a fragment the message must hold: file:line and key or reason
  friend void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }
};

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("fixture: no '" + from + "' in the case");
  return text.replace(at, from.size(), to);
}

std::vector<BadCase> bad_cases() {
  return {
      {"syntax_error", replace(valid_case, "dt = 0.01", "dt = = 0.01"), "bad.toml:2"},
      {"unterminated_string", replace(valid_case, "\"test_spring_mass\"", "\"test_spring_mass"), "bad.toml:6"},
      {"wrong_type", replace(valid_case, "mass = 1.0", "mass = \"heavy\""), "bad.toml:7: [structure] mass"},
      {"negative_dt", replace(valid_case, "dt = 0.01", "dt = -0.01"), "bad.toml:2: [simulation] dt"},
      {"nan_dt", replace(valid_case, "dt = 0.01", "dt = nan"), "bad.toml:2: [simulation] dt"},
      {"infinite_stiffness", replace(valid_case, "stiffness = 10.0", "stiffness = inf"),
       "bad.toml:8: [structure] stiffness"},
      {"zero_mass", replace(valid_case, "mass = 1.0", "mass = 0.0"), "bad.toml:7: [structure] mass"},
      {"unknown_table", valid_case + "[fule]\nplugin = \"x\"\n", "did you mean 'fuel'"},
      {"unknown_simulation_key", replace(valid_case, "steps = 5", "stpes = 5"), "bad.toml:3"},
      {"unknown_plugin_key", valid_case + "damping = 0.1\n", "bad.toml:9: [structure] damping"},
      {"missing_plugin_key", replace(valid_case, "plugin = \"test_spring_mass\"\n", ""), "[structure] plugin"},
      {"missing_structure", "[simulation]\ndt = 0.01\nsteps = 5\n", "[structure]"},
      {"unknown_plugin", replace(valid_case, "test_spring_mass", "spring_mas"), "spring_mas"},
      {"plugin_name_is_a_path", replace(valid_case, "test_spring_mass", "../plugins/test_spring_mass"), "bad.toml:6"},
      {"missing_required_parameter", replace(valid_case, "stiffness = 10.0\n", ""), "[structure] stiffness"},
      {"both_end_time_and_steps", replace(valid_case, "steps = 5", "steps = 5\nend_time = 1.0"), "bad.toml"},
      {"no_time_step", replace(valid_case, "dt = 0.01\n", ""), "[simulation]"},
      {"fractional_steps", replace(valid_case, "steps = 5", "steps = 5.5"), "bad.toml:3: [simulation] steps"},
      {"bad_relaxation", valid_case + "[coupling]\nrelaxation = \"aitkin\"\n", "did you mean 'aitken'"},
      {"bad_tolerance", valid_case + "[coupling]\ntolerance = 0\n", "bad.toml:10: [coupling] tolerance"},
      {"zero_iterations", valid_case + "[coupling]\nmax_iterations = 0\n", "[coupling] max_iterations"},
      {"table_as_value", replace(valid_case, "mass = 1.0", "mass = { value = 1.0 }"), "[structure] mass"},
      {"simulation_not_a_table", "simulation = 3\n" + valid_case.substr(valid_case.find("[structure]")), "simulation"},
      {"wrong_role", valid_case + "[fuel]\nplugin = \"test_probe\"\n", "aerodynamics"},
      {"structure_plugin_as_fuel", valid_case + "[fuel]\nplugin = \"test_spring_mass\"\n", "structure"},
      {"date_value", replace(valid_case, "mass = 1.0", "mass = 1979-05-27"), "bad.toml:7"},
      {"empty_file", "", "required table is missing"},
      // Absurd scales a real case never has: bad input, not an unstable run.
      {"gravity_1e308", valid_case + "[reference]\ngravity = 1e308\n", "bad.toml:10: [reference] gravity"},
      {"semichord_1e_minus_308", valid_case + "[reference]\nsemichord = 1e-308\n",
       "bad.toml:10: [reference] semichord"},
      {"mach_1e6", valid_case + "[reference]\nsound_speed = 340\nmach = 1e6\n", "bad.toml:11: [reference] mach"},
      {"density_1e308", valid_case + "[reference]\ndensity = 1e308\n", "bad.toml:10: [reference] density"},
      // Particle counts are known before they are allocated: a spacing far too fine, or a tank a
      // million metres wide, is refused at once, naming the key.
      {"sph_spacing_far_too_fine",
       valid_case + "[fuel]\nplugin = \"fuel_sph\"\nfill = 0.5\n[fuel.tank]\nwidth = 1.0\nheight = "
                    "1.0\n[fuel.fuel_sph]\ndx = 1e-7\n",
       "bad.toml:16: [fuel.fuel_sph] dx"},
      {"sph_tank_a_kilometre_wide_at_a_millimetre",
       valid_case + "[fuel]\nplugin = \"fuel_sph\"\nfill = 0.5\n[fuel.tank]\nwidth = 1000\nheight = "
                    "1.0\n[fuel.fuel_sph]\ndx = 0.001\n",
       "bad.toml:16: [fuel.fuel_sph] dx"},
      {"tank_a_million_metres_wide",
       valid_case + "[fuel]\nplugin = \"fuel_sph\"\nfill = 0.5\n[fuel.tank]\nwidth = 1e6\nheight = "
                    "1.0\n[fuel.fuel_sph]\ndx = 0.01\n",
       "bad.toml:13: [fuel.tank] width"},
  };
}

class BadCaseTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseTest, ExitTwoWithFileLineAndKey) {
  const auto& c = GetParam();
  const auto dir = scratch_dir();
  const auto file = write_file(dir / "bad.toml", c.text);
  for (const std::string& command : std::vector<std::string>{"check", "run --out " + quote((dir / "out").string())}) {
    const auto r = run_sloshwing(command + " " + quote(file.string()));
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << command << ": expected '" << c.expected << "' in\n"
                                                            << r.output;
    EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  }
}

INSTANTIATE_TEST_SUITE_P(CaseFiles, BadCaseTest, ::testing::ValuesIn(bad_cases()),
                         [](const auto& test) { return test.param.name; });

TEST(BadInput, MissingCaseFile) {
  const auto r = run_sloshwing("run /nonexistent/case.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/case.toml"), std::string::npos) << r.output;
}

TEST(BadInput, BadOverride) {
  const auto dir = scratch_dir();
  const auto file = write_file(dir / "ok.toml", valid_case);
  for (const char* set : {"structure.mass", "structure.mass=[1,", "strcture.mass=2", "structure.mass=-1"}) {
    const auto r = run_sloshwing("check " + quote(file.string()) + " --set " + quote(set));
    EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.output;
    EXPECT_NE(r.output.find("--set"), std::string::npos) << set << "\n" << r.output;
  }
}

TEST(BadInput, PlannedMemoryBeyondTheLimitIsRefusedNamingTheKey) {
  // The plugins count what they would allocate before they allocate it: the fuel's lattice
  // (slosh_box: 2400 nodes, about 1 MB) against --memory-limit, and the Euler grid's cells
  // (isogai_flutter: 7680 cells, about 8 MB) against [simulation] memory_limit_gb.
  const std::string cases = std::string(SLOSHWING_SOURCE_DIR) + "/cases/";
  const auto fuel = run_sloshwing("check " + quote(cases + "slosh_box.toml") + " --memory-limit 1e-4");
  EXPECT_EQ(fuel.exit_code, 2) << fuel.output;
  EXPECT_NE(fuel.output.find("slosh_box.toml"), std::string::npos) << fuel.output;
  EXPECT_NE(fuel.output.find("[fuel.fuel_sph] dx"), std::string::npos) << fuel.output;
  EXPECT_NE(fuel.output.find("memory limit"), std::string::npos) << fuel.output;
  EXPECT_EQ(run_sloshwing("check " + quote(cases + "slosh_box.toml") + " --memory-limit 1").exit_code, 0);
  const auto flow =
      run_sloshwing("check " + quote(cases + "isogai_flutter.toml") +
                    " --set simulation.memory_limit_gb=0.001 --set 'aerodynamics.initial=\"free_stream\"'");
  EXPECT_EQ(flow.exit_code, 2) << flow.output;
  EXPECT_NE(flow.output.find("[aerodynamics] cells_normal"), std::string::npos) << flow.output;
  // The command line's limit wins over the case's.
  const auto raised = run_sloshwing("check " + quote(cases + "isogai_flutter.toml") +
                                    " --set simulation.memory_limit_gb=0.001 --memory-limit 1 --set "
                                    "'aerodynamics.initial=\"free_stream\"'");
  EXPECT_EQ(raised.exit_code, 0) << raised.output;
}

TEST(BadInput, UnknownCommandLineOption) {
  const auto r = run_sloshwing("run --no-such-option x.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(Loader, MissingPluginListsSearchedDirectoriesAndFoundPlugins) {
  const auto dir = scratch_dir();
  const auto file = write_file(dir / "c.toml", replace(valid_case, "test_spring_mass", "spring_mas"));
  const auto r = run_sloshwing("check " + quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(SLOSHWING_TEST_PLUGIN_DIR), std::string::npos) << r.output;  // searched
  EXPECT_NE(r.output.find("test_spring_mass"), std::string::npos) << r.output;         // found, suggested
}

TEST(Loader, HandshakeMismatchIsRefusedBeforeAnyObjectIsMade) {
  const auto dir = scratch_dir();
  const auto file = write_file(dir / "c.toml", valid_case + "[aerodynamics]\nplugin = \"test_bad_version\"\n");
  const auto r = run_sloshwing("check " + quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("SDK"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("constructed"), std::string::npos) << r.output;  // its factory never ran
}

TEST(Loader, ThrowingFactoryIsAnError) {
  const auto dir = scratch_dir();
  const auto file = write_file(dir / "c.toml", valid_case + "[aerodynamics]\nplugin = \"test_throwing_factory\"\n");
  const auto r = run_sloshwing("check " + quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("test_throwing_factory"), std::string::npos) << r.output;
}

TEST(Loader, ThrowInConfigureIsAnError) {
  const auto dir = scratch_dir();
  const auto file =
      write_file(dir / "c.toml", valid_case + "[aerodynamics]\nplugin = \"test_probe\"\nthrow_in_configure = true\n");
  const auto r = run_sloshwing("check " + quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("probe asked to fail in configure"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("test_probe"), std::string::npos) << r.output;
  // The plugin's path, so that a user with two builds knows which one failed.
  EXPECT_NE(r.output.find(std::string(SLOSHWING_TEST_PLUGIN_DIR) + "/libsloshwing_test_probe.so"), std::string::npos)
      << r.output;
}

TEST(Loader, PluginsCommandListsNameRoleVersionAndPath) {
  const auto r = run_sloshwing("plugins");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* expected : {"pitch_plunge", "prescribed", "test_spring_mass", "structure", "aerodynamics", "fuel",
                               "1.0", SLOSHWING_TEST_PLUGIN_DIR})
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << " in\n" << r.output;
  // The broken plugins are listed with their problem rather than crashing the listing.
  EXPECT_NE(r.output.find("test_bad_version"), std::string::npos) << r.output;
}

TEST(Loader, PluginPathInTheCaseFile) {
  const auto dir = scratch_dir();
  const auto file =
      write_file(dir / "c.toml", "plugin_path = \"" + std::string(SLOSHWING_TEST_PLUGIN_DIR) + "\"\n" + valid_case);
  // Without SLOSHWING_PLUGIN_PATH the test plugins are found only through the case's plugin_path.
  const auto r = run_shell("env -u SLOSHWING_PLUGIN_PATH " + quote(SLOSHWING_EXE) + " check " + quote(file.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto without = run_shell("env -u SLOSHWING_PLUGIN_PATH " + quote(SLOSHWING_EXE) + " check " +
                                 quote(write_file(dir / "d.toml", valid_case).string()));
  EXPECT_EQ(without.exit_code, 2) << without.output;
}

TEST(Cli, HelpEverywhere) {
  for (const char* args : {"--help", "run --help", "check --help", "plugins --help"}) {
    const auto r = run_sloshwing(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << args << "\n" << r.output;
  }
}

}  // namespace

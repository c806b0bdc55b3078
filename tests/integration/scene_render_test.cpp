// The whole fuelled flutter scene rendered headless: Isogai's section (pitch_plunge) in the Euler
// flow (aero_euler, a coarse 64 x 24 grid started from the free stream) with SPH fuel in a tank
// inside the aerofoil, run for 8 steps with VTK output every 4; one frame through
// viz/render_scene.py (flow, aerofoil, tank, walls, fuel, chord line in one picture), and the
// ParaView script viz/open_scene.py writes, which must load every series of the run in pvbatch.
// About 15 s on two cores, most of it ParaView starting.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string source_dir = SLOSHWING_SOURCE_DIR;
const std::string xvfb = "xvfb-run -a -s '-noreset -screen 0 1280x1024x24' ";

// cases/isogai_flutter.toml on a coarse grid, with a [fuel] table: a tank 0.5 b wide and 0.12 b
// high centred at [1.9 b, 0] (the leading edge is at x = b, the trailing edge at 3 b: a = -2),
// 40 % full, 32 particles across (3 over the depth, the fewest fuel_sph accepts), fuel 833 times
// as dense as the air.
const std::string scene_case = R"([simulation]
steps_per_period = 40
steps = 8
vtk_every = 4

[reference]
semichord = 1.0
density = 1.225
sound_speed = 340.3
mach = 0.825
elastic_axis = -2.0

[structure]
plugin = "pitch_plunge"
mass_ratio = 60.0
static_imbalance = 1.8
radius_of_gyration_sq = 3.48
frequency_ratio = 1.0
speed_index = 0.5
initial_alpha_rate = 0.01

[aerodynamics]
plugin = "aero_euler"
initial = "free_stream"
cells_around = 64
cells_normal = 24
far_field_radius_chords = 20
wall_spacing_chords = 0.025
inner_iterations = 100
inner_residual_drop = 3

[fuel]
plugin = "fuel_sph"
fill = 0.4
fuel_density = 1020.0
[fuel.tank]
kind = "rectangle"
width = 0.5
height = 0.12
centre = [1.9, 0.0]
[fuel.fuel_sph]
particles_across = 32
integrator = "symplectic"
delta_sph = 0.1
)";

std::string tool_missing(const std::string& tool) { return run_shell("command -v " + tool).exit_code == 0 ? "" : tool; }

// Runs the scene case into `out`; every series the render draws must be there.
void run_scene(const fs::path& out) {
  const auto case_file = write_file(out / "scene.toml", scene_case);
  const auto r = run_sloshwing("run " + quote(case_file.string()) + " -q --no-progress --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* series :
       {"aerodynamics_flow", "aerodynamics_outline", "fuel_particles", "fuel_walls", "fuel_tank", "structure_section"})
    ASSERT_TRUE(fs::exists(out / (std::string(series) + ".pvd"))) << series;
}

void expect_paraview() {
  // pvbatch and xvfb-run come from Debian packages that core/scripts/install-deps.sh installs.
  ASSERT_EQ(tool_missing("pvbatch"), "")
      << "pvbatch not found: install paraview and python3-paraview "
         "(sudo apt-get install paraview python3-paraview, or core/scripts/install-deps.sh)";
  ASSERT_EQ(tool_missing("xvfb-run"), "") << "xvfb-run not found: install xvfb (sudo apt-get install xvfb, or "
                                             "core/scripts/install-deps.sh)";
}

TEST(SceneRender, FlowAerofoilTankAndFuelInOneFrame) {
  ASSERT_NO_FATAL_FAILURE(expect_paraview());
  ASSERT_TRUE(fs::exists(SLOSHWING_PYTHON)) << SLOSHWING_PYTHON << " not found: install python3 and python3-matplotlib";
  const auto out = scratch_dir();
  ASSERT_NO_FATAL_FAILURE(run_scene(out));

  // The frame nearest step 8 (the last), small, in the section's frame.
  const auto frames = out / "frames";
  auto r = run_shell(xvfb + "pvbatch " + quote(source_dir + "/viz/render_scene.py") + " " + quote(out.string()) +
                     " --step 8 --body-frame --size 640x360 --out " + quote(frames.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto png = frames / "scene_00000.png";
  ASSERT_TRUE(fs::exists(png)) << r.output;
  EXPECT_FALSE(fs::exists(frames / "scene_00001.png"));
  // The history's reference_period turns the label into torsional periods (8 steps of 40 per
  // period), and the fixed colour ranges are reported.
  EXPECT_NE(r.output.find("step 8: T = 0.20 T_alpha"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mach colours span"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fuel pressure colours span"), std::string::npos) << r.output;

  // Decoded by matplotlib: the size, the spread of the pixel values, the number of distinct
  // colours and the share of pixels that are not background white. A blank or one-colour image
  // has 0, 1 and 0 or 1; the flow fills the window left of the colour bars, so most pixels are
  // coloured (measured on this frame: spread 0.31, 2900 colours, 0.85 drawn).
  const ImageStatistics image = image_statistics(png);
  const double width = image.width, height = image.height, spread = image.spread, colours = image.colours,
               drawn = image.drawn;
  std::printf("rendered scene: %gx%g, pixel std %.3f, %g colours, %.3f drawn\n", width, height, spread, colours, drawn);
  EXPECT_EQ(width, 640.0);
  EXPECT_EQ(height, 360.0);
  EXPECT_GT(spread, 0.05);
  EXPECT_GT(colours, 100);
  EXPECT_GT(drawn, 0.3);
  EXPECT_LT(drawn, 0.98);  // the colour bars stand on white

  // A directory without series is refused with exit code 2, before anything is rendered.
  const auto empty = scratch_dir() / "empty";
  fs::create_directories(empty);
  r = run_shell("pvbatch " + quote(source_dir + "/viz/render_scene.py") + " " + quote(empty.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("none of the series"), std::string::npos) << r.output;
}

TEST(SceneRender, OpenScriptLoadsEverySeriesInPvbatch) {
  ASSERT_NO_FATAL_FAILURE(expect_paraview());
  const auto out = scratch_dir();
  ASSERT_NO_FATAL_FAILURE(run_scene(out));
  long series = 0;
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.path().extension() == ".pvd") ++series;
  ASSERT_EQ(series, 6);

  // open_scene.py needs the standard library alone.
  auto r = run_shell(std::string(SLOSHWING_PYTHON) + " " + quote(source_dir + "/viz/open_scene.py") + " " +
                     quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto script = out / "open_in_paraview.py";
  ASSERT_TRUE(fs::exists(script)) << r.output;

  // Run as ParaView would, then count the pipeline sources it made: one reader per series.
  const auto counter = write_file(out / "count_sources.py",
                                  "import runpy, sys\n"
                                  "from paraview.simple import GetSources\n"
                                  "runpy.run_path(sys.argv[1])\n"
                                  "print('sources:', len(GetSources()))\n");
  r = run_shell(xvfb + "pvbatch " + quote(counter.string()) + " " + quote(script.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("sources: ([0-9]+)"))) << r.output;
  EXPECT_EQ(std::stol(m[1]), series) << r.output;
  EXPECT_NE(r.output.find("loaded 6 series"), std::string::npos) << r.output;

  // A directory without series: exit code 2 and no script.
  const auto empty = scratch_dir() / "empty";
  fs::create_directories(empty);
  r = run_shell(std::string(SLOSHWING_PYTHON) + " " + quote(source_dir + "/viz/open_scene.py") + " " +
                quote(empty.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(empty / "open_in_paraview.py"));
}

}  // namespace

// The SPH scenes of cases/: the hinged sloshing box (slosh_box.toml, hinged_box coupled to
// fuel_sph) swings down and loses energy to its bearing and its water, and never gains any; one of
// its frames renders headless through viz/render_slosh.py; the forced tanks (forced_sway.toml,
// baffled_tank.toml) run with loads that carry the fuel's weight and answer the forcing.
// Runs are cut short and coarse with --set; each takes seconds.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string source_dir = SLOSHWING_SOURCE_DIR;
constexpr double g = 9.80665, pi = std::numbers::pi;

// 3 x 32 water particles instead of the case's 4 x 43: the coarsest lattice fuel_sph accepts for
// the 0.0375 m depth, at under half the cost.
const std::string coarse_box = " --set fuel.fuel_sph.dx=0.0124";

// Column c of an N x 3 load history.
std::vector<double> column(const std::vector<double>& rows, int c) {
  std::vector<double> v;
  for (std::size_t i = c; i < rows.size(); i += 3) v.push_back(rows[i]);
  return v;
}

// |value| at the release (t = 0) and at every turning point of the swing after it.
std::vector<double> swing_amplitudes(const std::vector<double>& angle) {
  std::vector<double> a{std::abs(angle.front())};
  for (std::size_t i = 1; i + 1 < angle.size(); ++i)
    if ((angle[i] - angle[i - 1]) * (angle[i + 1] - angle[i]) < 0) a.push_back(std::abs(angle[i]));
  return a;
}

std::string tool_missing(const std::string& tool) { return run_shell("command -v " + tool).exit_code == 0 ? "" : tool; }

TEST(SloshBox, SwingDecaysAndTheCoupledSystemNeverGainsEnergy) {
  // Also writes the decay plot (viz/plot_history.py), checked to be a PNG.
  const auto out = scratch_dir();
  const auto r = run_sloshwing("run " + quote(source_dir + "/cases/slosh_box.toml") +
                               " -q --no-progress --set simulation.end_time=2.5 --set simulation.vtk_every=0" +
                               coarse_box + " --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h5 = out / "history.h5";
  const auto angle = read_h5_doubles(h5, "/history/scalars/structure/angle_deg");
  ASSERT_EQ(angle.size(), 206u);  // 2.5 s at 100 steps per dry period (1.223 s), and t = 0
  EXPECT_DOUBLE_EQ(angle.front(), 20.0);

  // Two swings: the release and at least three turning points, each lower than the first.
  const auto amplitude = swing_amplitudes(angle);
  ASSERT_GE(amplitude.size(), 4u);
  const double decrement = std::log(amplitude.front() / amplitude.back()) / double(amplitude.size() - 1);
  std::printf(
      "slosh box: amplitude %.3f deg at release, %.3f deg after %zu half swings; log decrement %.4f per half "
      "swing\n",
      amplitude.front(), amplitude.back(), amplitude.size() - 1, decrement);
  EXPECT_LT(amplitude.back(), amplitude.front());

  // Strongly coupled: the water's moment changes the box's motion within each step, so the
  // coupling iterates (a prescribed structure, or loads ignored, would need one pass).
  const auto iterations = read_h5_doubles(h5, "/history/iterations");
  double mean_iterations = 0;
  for (std::size_t i = 1; i < iterations.size(); ++i) mean_iterations += iterations[i] / double(iterations.size() - 1);
  EXPECT_GT(mean_iterations, 2.0);

  // Energy: the dry box's (kinetic and weight), the water's (fuel/total_energy, from t = 0) and
  // what the bearing dissipated together may only fall, the water's own dissipation taking the
  // rest. A moment of the wrong sign or about the wrong point would feed the swing energy of the
  // order of the release energy within a half swing. Allowed: 1 % of the release energy, above
  // the box's bounded Newmark error (1e-5 of it) and the coupling residuals (measured: 2e-4).
  const auto box = read_h5_doubles(h5, "/history/scalars/structure/energy");
  const auto water = read_h5_doubles(h5, "/history/scalars/fuel/total_energy");
  const auto friction = read_h5_doubles(h5, "/history/scalars/structure/friction_work");
  const auto viscous = read_h5_doubles(h5, "/history/scalars/structure/viscous_work");
  double highest = -INFINITY;
  for (std::size_t i = 0; i < box.size(); ++i)
    highest = std::max(highest, box[i] - box.front() + water[i] + friction[i] + viscous[i]);
  const double water_dissipated = -(box.back() - box.front() + water.back() + friction.back() + viscous.back());
  std::printf(
      "release energy of the dry box %.4f J/m; bearing took %.4f J/m, the water %.4f J/m; largest gain %.2g J/m\n",
      box.front(), friction.back() + viscous.back(), water_dissipated, highest);
  EXPECT_LT(highest, 0.01 * box.front());
  EXPECT_GT(water_dissipated, 0.0);
  EXPECT_GT(friction.back(), 0.0);
  EXPECT_GT(viscous.back(), 0.0);

  // The decay, plotted as the case file says: the swing angle and the water's kinetic energy.
  const auto png = out / "decay.png";
  const auto plot = run_shell("python3 " + quote(source_dir + "/viz/plot_history.py") + " " + quote(h5.string()) +
                              " -q structure/angle_deg -q fuel/kinetic_energy -o " + quote(png.string()));
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  const std::string bytes = read_text(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(SloshBox, RendersAFrameHeadless) {
  // The render runs ParaView's pvbatch under a virtual X server; both come from Debian packages
  // that core/scripts/install-deps.sh installs. Missing, the test fails and says what to install.
  ASSERT_EQ(tool_missing("pvbatch"), "")
      << "pvbatch not found: install paraview and python3-paraview "
         "(sudo apt-get install paraview python3-paraview, or core/scripts/install-deps.sh)";
  ASSERT_EQ(tool_missing("xvfb-run"), "") << "xvfb-run not found: install xvfb (sudo apt-get install xvfb, or "
                                             "core/scripts/install-deps.sh)";
  ASSERT_TRUE(fs::exists(SLOSHWING_PYTHON)) << SLOSHWING_PYTHON << " not found: install python3 and python3-matplotlib";

  const auto out = scratch_dir();
  auto r = run_sloshwing("run " + quote(source_dir + "/cases/slosh_box.toml") +
                         " -q --no-progress --set simulation.end_time=0.05 --set simulation.vtk_every=2" + coarse_box +
                         " --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "fuel_particles.pvd"));
  ASSERT_TRUE(fs::exists(out / "fuel_tank.pvd"));

  const auto frames = out / "frames";
  r = run_shell("xvfb-run -a -s '-noreset -screen 0 1280x1024x24' pvbatch " +
                quote(source_dir + "/viz/render_slosh.py") + " " + quote(out.string()) + " --frames 1 --out " +
                quote(frames.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto png = frames / "frame_00000.png";
  ASSERT_TRUE(fs::exists(png)) << r.output;

  // A blank or single-colour image has spread 0, 1 colour, 0 drawn and 0 coloured; this frame has
  // about 0.18, 2600, 0.09 and 0.013.
  const ImageStatistics image = image_statistics(png);
  const double spread = image.spread, colours = image.colours, drawn = image.drawn, coloured = image.coloured;
  std::printf("rendered frame: pixel std %.3f, %g colours, %.3f drawn, %.4f coloured\n", spread, colours, drawn,
              coloured);
  EXPECT_GT(spread, 0.05);
  EXPECT_GT(colours, 100);
  EXPECT_GT(drawn, 0.02);
  EXPECT_GT(coloured, 0.002);
}

TEST(SloshBox, RestartReproducesTheRunBitForBit) {
  const std::string run = "run " + quote(source_dir + "/cases/slosh_box.toml") +
                          " -q --no-progress --set simulation.end_time=0.2 --set simulation.vtk_every=0"
                          " --set simulation.restart_every=8" +
                          coarse_box;
  const auto full = scratch_dir() / "full", continued = scratch_dir() / "continued";
  ASSERT_EQ(run_sloshwing(run + " --out " + quote(full.string())).exit_code, 0);
  ASSERT_EQ(run_sloshwing(run + " --out " + quote(continued.string())).exit_code, 0);
  const auto restart = continued / "restart" / "restart_000008.h5";
  ASSERT_TRUE(fs::exists(restart));
  const auto r = run_sloshwing(run + " --out " + quote(continued.string()) + " --restart " + quote(restart.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"/history/motion", "/history/loads/fuel", "/history/scalars/structure/friction_work",
                           "/history/scalars/structure/load_work", "/history/scalars/structure/friction_moment"}) {
    const auto a = read_h5_doubles(full / "history.h5", name), b = read_h5_doubles(continued / "history.h5", name);
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << name << "[" << i << "]";
  }
}

// A restart file of another resolution: the same plugins, but not the same particles. Refused as
// bad input naming the file, rather than continued with the state of another case.
TEST(SloshBox, RestartOfAnotherParticleCountIsRefusedNamingTheFile) {
  const std::string run = "run " + quote(source_dir + "/cases/slosh_box.toml") +
                          " -q --no-progress --set simulation.end_time=0.1 --set simulation.vtk_every=0"
                          " --set simulation.restart_every=4";
  const auto coarse = scratch_dir() / "coarse";
  ASSERT_EQ(run_sloshwing(run + coarse_box + " --out " + quote(coarse.string())).exit_code, 0);
  const auto restart = coarse / "restart" / "restart_000004.h5";
  ASSERT_TRUE(fs::exists(restart));
  const auto r = run_sloshwing(run + " --out " + quote((scratch_dir() / "fine").string()) + " --restart " +
                               quote(restart.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(restart.string() + ": does not fit the case's fuel plugin 'fuel_sph'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("particles"), std::string::npos) << r.output;
}

// A forced-tank case run for one forcing period: its fuel mass (from the plugin's log line) and
// its fuel loads.
struct ForcedRun {
  double fuel_mass = 0;
  std::vector<double> fx, fy, mz;
};

ForcedRun run_forced(const std::string& case_name) {
  const auto out = scratch_dir() / case_name;
  const auto r = run_sloshwing("run " + quote(source_dir + "/cases/" + case_name) +
                               " --no-progress --set simulation.periods=1 --set simulation.vtk_every=0 --out " +
                               quote(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ForcedRun run;
  std::smatch m;
  if (std::regex_search(r.output, m, std::regex("fuel mass ([0-9.eE+-]+) kg/m"))) run.fuel_mass = std::stod(m[1]);
  EXPECT_GT(run.fuel_mass, 0) << r.output;
  const auto loads = read_h5_doubles(out / "history.h5", "/history/loads/fuel");
  run.fx = column(loads, 0);
  run.fy = column(loads, 1);
  run.mz = column(loads, 2);
  EXPECT_EQ(run.fy.size(), 101u);  // 100 steps per period, and t = 0
  for (double v : loads) EXPECT_TRUE(std::isfinite(v));
  return run;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}
double largest_magnitude(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Neither tank moves vertically on average, so the mean vertical load is the fuel's weight, up
// to the acoustic ringing of the weakly compressible start (0.4 % in hydrostatic.toml) and the
// tiny centripetal term of the pitching tank: allowed 1 %.
void expect_weight_carried(const ForcedRun& run, const std::string& name) {
  const double weight = run.fuel_mass * g;
  std::printf("%s: mean fy %.2f N/m, fuel weight %.2f N/m\n", name.c_str(), mean(run.fy), weight);
  EXPECT_NEAR(-mean(run.fy) / weight, 1.0, 0.01) << name;
}

TEST(ForcedTanks, SwayedTankPushesBackAtLeastAsHardAsRigidLiquid) {
  const ForcedRun run = run_forced("forced_sway.toml");
  expect_weight_carried(run, "forced_sway");
  // Sway 5 mm at 1 Hz: liquid moving with the tank would need m W^2 A; below resonance the slosh
  // adds to it, in phase with the tank's acceleration.
  const double W = 2 * pi * 1.0, rigid = run.fuel_mass * W * W * 0.005;
  std::printf("forced_sway: largest |fx| %.2f N/m, rigid liquid %.2f N/m\n", largest_magnitude(run.fx), rigid);
  EXPECT_GT(largest_magnitude(run.fx), rigid);
}

TEST(ForcedTanks, PitchedBaffledTankFeelsTheTiltedWeight) {
  const ForcedRun run = run_forced("baffled_tank.toml");
  expect_weight_carried(run, "baffled_tank");
  // Pitched +-3 degrees about the tank centre, 0.075 m above the fuel's centre of mass: frozen,
  // the fuel's weight would give m g 0.075 sin(3 deg) at the extremes. The sloshing fuel's moment
  // differs from that by the slosh and its phase, little within the first period (measured: 0.99
  // of it); half of the frozen value is a floor that a lost or misplaced moment falls below.
  const double frozen = run.fuel_mass * g * 0.075 * std::sin(3 * pi / 180);
  std::printf("baffled_tank: largest |mz| %.3f N m/m, frozen fuel %.3f N m/m\n", largest_magnitude(run.mz), frozen);
  EXPECT_GT(largest_magnitude(run.mz), 0.5 * frozen);
}

}  // namespace

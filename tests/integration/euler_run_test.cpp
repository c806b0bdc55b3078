// The Euler plugin through the sloshwing command (cases/naca64a010_pitching.toml on a coarse grid,
// a few steps): what a run leaves (the flow and outline series, surface Cp in the HDF5 history and
// its plot, viz/plot_surface_cp.py), a restart that reproduces the run bit for bit, and a
// diverging flow that stops with exit 3.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string pitching_case = std::string(SLOSHWING_SOURCE_DIR) + "/cases/naca64a010_pitching.toml";
// 64 x 32 cells: a second or two per run.
const std::string coarse =
    " --set aerodynamics.cells_around=64 --set aerodynamics.cells_normal=32"
    " --set aerodynamics.wall_spacing_chords=0.006 --set aerodynamics.far_field_radius_chords=20";

CommandResult run_pitching(const fs::path& out, const std::string& sets) {
  return run_sloshwing("run " + quote(pitching_case) + " -q --no-progress --out " + quote(out.string()) + coarse +
                       sets);
}

long count_of(const std::string& text, const std::string& what) {
  long n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(EulerRun, WritesTheFlowTheOutlineAndTheSurfaceCp) {
  const auto out = scratch_dir();
  // 0.1 period of 40 steps: 4 steps, output every 2.
  const auto r = run_pitching(out, " --set simulation.periods=0.1 --set simulation.vtk_every=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const std::string flow = read_text(out / "aerodynamics_flow.pvd");
  EXPECT_EQ(count_of(flow, "<DataSet"), 3) << flow;
  const std::string cells = read_text(out / "vtk" / "aerodynamics_flow_000004.vtu");
  EXPECT_NE(cells.find("NumberOfCells=\"2048\""), std::string::npos);  // 64 x 32
  for (const char* name : {"\"density\"", "\"velocity\"", "\"pressure\"", "\"mach\"", "\"cp\""})
    EXPECT_NE(cells.find(std::string("Name=") + name), std::string::npos) << name;
  const std::string outline = read_text(out / "vtk" / "aerodynamics_outline_000004.vtp");
  for (const char* name : {"\"cp\"", "\"x_over_c\""})
    EXPECT_NE(outline.find(std::string("Name=") + name), std::string::npos) << name;

  // Surface Cp at the three output steps, one value per wall node.
  const auto h5 = out / "history.h5";
  EXPECT_EQ(read_h5_doubles(h5, "/profiles/t").size(), 3u);
  EXPECT_EQ(h5_dims(h5, "/profiles/aerodynamics/surface_cp"), (std::vector<unsigned long long>{3, 64}));
  const auto cp = read_h5_doubles(h5, "/profiles/aerodynamics/surface_cp");
  const auto x = read_h5_doubles(h5, "/profiles/aerodynamics/surface_x_over_c");
  const auto y = read_h5_doubles(h5, "/profiles/aerodynamics/surface_y_over_c");
  ASSERT_EQ(x.size(), cp.size());
  ASSERT_EQ(y.size(), cp.size());
  // Step 0 is the steady flow at zero incidence on a grid symmetric about the chord: node i and
  // node 64 - i are mirror images, and their Cp agree to the steady solve's six orders.
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const int mirror = (n - i) % n;
    EXPECT_NEAR(y[i], -y[mirror], 1e-12) << i;
    EXPECT_NEAR(cp[i], cp[mirror], 1e-6) << i;
    EXPECT_GE(x[i], 0.0);
    EXPECT_LE(x[i], 1.0);
  }
  // The highest Cp is at the leading edge, below the isentropic stagnation value
  // 2 / (gamma M^2) [(1 + (gamma - 1) M^2 / 2)^(gamma / (gamma - 1)) - 1] = 1.169 at M = 0.796.
  // Its node value is the mean of the two faces on either side of the stagnation point, which on
  // 64 cells around are 0.002 chords long and see 0.89; the lower bound 0.7 only says "stagnation".
  const auto top = std::max_element(cp.begin(), cp.begin() + n) - cp.begin();
  EXPECT_NEAR(x[top], 0.0, 1e-12);
  const double mach = 0.796, stagnation = 2 / (1.4 * mach * mach) * (std::pow(1 + 0.2 * mach * mach, 3.5) - 1);
  EXPECT_LT(cp[top], stagnation);
  EXPECT_GT(cp[top], 0.7 * stagnation);

  // The plotting script reads the profiles back: a PNG of the step asked for, and a step that is
  // not an output step is an error that lists those there are.
  const std::string script = "python3 " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/viz/plot_surface_cp.py") + " ";
  const auto png = out / "cp.png";
  auto plot = run_shell(script + quote(h5.string()) + " --step 0 --step 4 -o " + quote(png.string()));
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  const std::string bytes = read_text(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  plot = run_shell(script + quote(h5.string()) + " --step 3");
  EXPECT_NE(plot.exit_code, 0);
  EXPECT_NE(plot.output.find("0, 2, 4"), std::string::npos) << plot.output;
}

TEST(EulerRun, RestartFromTheCommandLineReproducesTheRunBitForBit) {
  const auto dir = scratch_dir();
  // 0.2 period: 8 steps, a restart file every 4, output every 2.
  const std::string sets =
      " --set simulation.periods=0.2 --set simulation.vtk_every=2 --set simulation.restart_every=4";
  auto r = run_pitching(dir / "whole", sets);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_pitching(dir / "continued", sets);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto restart_file = dir / "continued" / "restart" / "restart_000004.h5";
  ASSERT_TRUE(fs::exists(restart_file));
  r = run_pitching(dir / "continued", sets + " --restart " + quote(restart_file.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* dataset :
       {"/history/t", "/history/motion", "/history/loads/aerodynamics", "/history/iterations",
        "/history/scalars/aerodynamics/cl", "/history/scalars/aerodynamics/cm",
        "/history/scalars/aerodynamics/inner_iterations", "/profiles/t", "/profiles/aerodynamics/surface_cp"}) {
    const auto a = read_h5_doubles(dir / "whole" / "history.h5", dataset);
    const auto b = read_h5_doubles(dir / "continued" / "history.h5", dataset);
    ASSERT_EQ(a.size(), b.size()) << dataset;
    ASSERT_FALSE(a.empty()) << dataset;
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << dataset << "[" << i << "]";  // exact
  }
  EXPECT_EQ(read_text(dir / "whole" / "aerodynamics_flow.pvd"), read_text(dir / "continued" / "aerodynamics_flow.pvd"));
}

TEST(EulerRun, FollowsAPitchOfTwentyDegreesAboutIsogaisAxisAtMach0825) {
  // cases/isogai_forced_pitch.toml: +/- 20 deg about a = -2.0 at the fuelled limit cycles' reduced
  // frequency, on their grid and time step, for one period. Before the positivity safeguards
  // (an extrapolated start that would leave a cell without pressure starts it from U^n; a stage
  // takes at most half a cell's density or pressure; first-order dissipation near vacuum) the
  // flow diverged at 12 deg in the first quarter period. It must complete, and its lift follow
  // the pitch: lift rises with nose-up pitch, so the two correlate strongly over the period.
  const auto out = scratch_dir();
  const auto r = run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_forced_pitch.toml") +
                               " -q --no-progress --out " + quote(out.string()) +
                               " --set simulation.periods=1 --set simulation.vtk_every=0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto theta = read_h5_column(out / "history.h5", "/history/motion", "theta");
  const auto cl = read_h5_doubles(out / "history.h5", "/history/scalars/aerodynamics/cl");
  ASSERT_EQ(theta.size(), 41u);
  ASSERT_EQ(cl.size(), theta.size());
  double largest = 0, st = 0, sc = 0, stc = 0;
  for (std::size_t k = 0; k < cl.size(); ++k) {
    ASSERT_TRUE(std::isfinite(cl[k])) << k;
    largest = std::max(largest, std::abs(theta[k]));
    st += theta[k] * theta[k];
    sc += cl[k] * cl[k];
    stc += theta[k] * cl[k];
  }
  EXPECT_NEAR(largest, 20 * M_PI / 180, 1e-6);
  EXPECT_GT(stc / std::sqrt(st * sc), 0.8);
}

TEST(EulerRun, ACoupledSectionKickedPastFifteenDegreesStaysPhysical) {
  // The unfuelled Isogai section on the fuelled scenes' grid at M 0.825, V_f 1.0, kicked with a
  // pitch rate of 0.7 per unit tau: the pitch passes 20 deg in the first period, then falls back
  // towards the flow's own limit cycle of about 12 deg. The coupled run must pass 15 deg and
  // complete, its loads finite.
  const auto out = scratch_dir();
  const auto r =
      run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_flutter_above.toml") +
                    " -q --no-progress --out " + quote(out.string()) +
                    " --set simulation.periods=1.25 --set simulation.vtk_every=0 --set structure.speed_index=1.0"
                    " --set structure.initial_alpha_rate=0.7 --set structure.limit_alpha_deg=40"
                    " --set aerodynamics.cells_around=128 --set aerodynamics.cells_normal=40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double largest = 0;
  for (double a : read_h5_doubles(out / "history.h5", "/history/scalars/structure/alpha"))
    largest = std::max(largest, std::abs(a));
  EXPECT_GT(largest, 15 * M_PI / 180);
  for (double cl : read_h5_doubles(out / "history.h5", "/history/scalars/aerodynamics/cl"))
    ASSERT_TRUE(std::isfinite(cl));
}

TEST(EulerRun, DivergingFlowStopsWithExitThreeAndKeepsWhatWasWritten) {
  // An impulsive start from the free stream with a pseudo-time CFL number more than six times what
  // the five-stage scheme takes without residual smoothing (about 3), so that even the retries at a
  // half and a quarter of it are unstable: the first step's flow blows up.
  const auto out = scratch_dir();
  const auto r = run_pitching(out,
                              " --set simulation.periods=0.5 --set simulation.vtk_every=2"
                              " --set aerodynamics.initial='\"free_stream\"' --set aerodynamics.cfl=19.9"
                              " --set aerodynamics.smoothing=1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("the Euler flow diverged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("in cell"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("try a smaller cfl"), std::string::npos) << r.output;
  // What was written before stays: the history row of t = 0, its VTK snapshot and its profile.
  EXPECT_EQ(read_h5_doubles(out / "history.h5", "/history/t"), std::vector<double>{0.0});
  EXPECT_TRUE(fs::exists(out / "vtk" / "aerodynamics_flow_000000.vtu"));
  EXPECT_NE(read_text(out / "aerodynamics_flow.pvd").find("<DataSet"), std::string::npos);
  EXPECT_EQ(h5_dims(out / "history.h5", "/profiles/aerodynamics/surface_cp"), (std::vector<unsigned long long>{1, 64}));
  EXPECT_NE(read_text(out / "run.log").find("diverged"), std::string::npos);
}

TEST(EulerRun, UnconvergedInnerIterationsAreCountedOrStopTheRun) {
  // Two inner iterations cannot drop the residual three orders: every step stops at the cap.
  const std::string capped = " --set simulation.periods=0.1 --set aerodynamics.inner_iterations=2";
  const auto warned_dir = scratch_dir() / "warn";
  const auto warned = run_pitching(warned_dir, capped);
  ASSERT_EQ(warned.exit_code, 0) << warned.output;
  const auto converged = read_h5_doubles(warned_dir / "history.h5", "/history/scalars/aerodynamics/inner_converged");
  ASSERT_GT(converged.size(), 1u);
  for (std::size_t i = 1; i < converged.size(); ++i) EXPECT_EQ(converged[i], 0.0) << "step " << i;
  const auto stopped = run_pitching(scratch_dir() / "error", capped + " --set 'aerodynamics.on_unconverged=\"error\"'");
  EXPECT_EQ(stopped.exit_code, 3) << stopped.output;
  EXPECT_NE(stopped.output.find("on_unconverged"), std::string::npos) << stopped.output;
}

}  // namespace

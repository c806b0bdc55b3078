// The stability envelope: each plugin pushed to its extremes (time step beyond its limit, nearly
// empty and nearly full tanks, high speed index, Mach near 1, large initial amplitude). Every run
// must end in one of three honest ways: it stays bounded (exit 0, finite history), it is refused
// at the start with the key named (exit 2), or it is stopped with a diagnostic and keeps what it
// wrote (exit 3). An internal error, a signal or silent garbage fails the test.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace sloshwing::test;

enum class Outcome { bounded, refused, stopped };

struct Extreme {
  std::string name;
  std::string case_file;  // under cases/
  std::string sets;
  Outcome expected;
  std::string message;  // a fragment the output must hold (the diagnostic), for refused/stopped
  friend void PrintTo(const Extreme& e, std::ostream* os) { *os << e.name; }
};

const std::string sph_short = " --set simulation.end_time=0.1 --set simulation.vtk_every=0 --set fuel.fuel_sph.dx=0.04";
const std::string section_short = " --set simulation.periods=10 --set simulation.vtk_every=0";

std::vector<Extreme> extremes() {
  return {
      // Structure and linear aerodynamics.
      {"far_above_flutter", "isogai_linear_flutter.toml", section_short + " --set structure.speed_index=5.0",
       Outcome::stopped, "left the range of the linear model"},
      {"large_initial_pitch", "isogai_linear_flutter.toml",
       section_short + " --set structure.initial_alpha_deg=60 --set structure.speed_index=1.0", Outcome::bounded, ""},
      {"mach_near_one", "isogai_linear_flutter.toml",
       section_short + " --set reference.sound_speed=102 --set aerodynamics.compressibility='\"prandtl_glauert\"'",
       Outcome::refused, "[aerodynamics] compressibility"},
      {"one_step_per_period", "isogai_free_vibration.toml",
       " --set simulation.steps_per_period=1 --set simulation.vtk_every=0", Outcome::bounded,
       ""},  // Newmark is unconditionally stable: inaccurate, never unbounded
      // Euler aerodynamics: multigrid on a grid whose cell counts do not halve.
      {"multigrid_on_a_grid_that_does_not_halve", "naca64a010_steady.toml",
       " --set aerodynamics.cells_around=150 --set aerodynamics.multigrid_levels=3 --set simulation.vtk_every=0",
       Outcome::refused, "[aerodynamics] multigrid_levels"},
      // SPH fuel.
      {"sph_step_beyond_limit", "hydrostatic.toml",
       sph_short + " --set coupling.fuel_substeps=1 --set simulation.dt=0.01", Outcome::refused,
       "[simulation] dt: fuel plugin 'fuel_sph' (with 1 substeps"},
      {"sph_nearly_empty", "hydrostatic.toml", sph_short + " --set fuel.fill=0.02", Outcome::refused,
       "[fuel.fuel_sph] dx"},
      {"sph_nearly_full", "hydrostatic.toml", sph_short + " --set fuel.fill=0.97", Outcome::bounded, ""},
      // Equivalent-mechanical fuel.
      {"pendulum_nearly_empty", "pendulum_sway.toml", " --set fuel.fill=0.01 --set simulation.vtk_every=0",
       Outcome::bounded, ""},
      {"pendulum_nearly_full", "pendulum_sway.toml", " --set fuel.fill=0.99 --set simulation.vtk_every=0",
       Outcome::bounded, ""},
      // The hinged box released almost upside down.
      {"box_released_near_vertical", "slosh_box.toml",
       " --set structure.initial_angle_deg=170 --set simulation.end_time=0.3 --set simulation.vtk_every=0",
       Outcome::bounded, ""},
      // Two coupled steps per swing: longer than the friction hinge's Newmark iteration allows
      // (dt < T_dry / pi), refused at the key that sets the step.
      {"box_two_steps_per_period", "slosh_box.toml",
       " --set simulation.steps_per_period=2 --set simulation.vtk_every=0", Outcome::refused,
       "[simulation] steps_per_period: structure plugin 'hinged_box' allows a time step of at most"},
      // A tank driven 0.6 m across in half a period of its forcing, two coupled steps per period:
      // the fluid is left behind outside the walls, and the run says which particle, where and when.
      {"tank_jumps_within_one_step", "forced_sway.toml",
       " --set simulation.steps_per_period=2 --set structure.sway_amplitude=0.3 --set simulation.periods=1"
       " --set simulation.vtk_every=0 --set fuel.fuel_sph.dx=0.04",
       Outcome::stopped, "has left the tank"},
  };
}

class StabilityEnvelope : public ::testing::TestWithParam<Extreme> {};

TEST_P(StabilityEnvelope, BoundedRefusedOrStoppedNeverGarbage) {
  const Extreme& e = GetParam();
  const auto out = scratch_dir();
  const auto r = run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/" + e.case_file) +
                               " -q --no-progress --out " + quote(out.string()) + e.sets);
  const int expected_code = e.expected == Outcome::bounded ? 0 : e.expected == Outcome::refused ? 2 : 3;
  ASSERT_EQ(r.exit_code, expected_code) << r.output;
  if (!e.message.empty()) { EXPECT_NE(r.output.find(e.message), std::string::npos) << r.output; }
  if (e.expected == Outcome::refused) return;
  // Bounded or stopped: the history opens, and everything in it is finite.
  const auto t = read_h5_doubles(out / "history.h5", "/history/t");
  const auto motion = read_h5_doubles(out / "history.h5", "/history/motion");
  // A run stopped in its first step keeps the initial state; a bounded one has every step.
  ASSERT_GE(t.size(), e.expected == Outcome::bounded ? 2u : 1u);
  for (double v : motion) ASSERT_TRUE(std::isfinite(v));
  if (e.expected == Outcome::stopped) {
    EXPECT_NE(r.output.find("the history up to step"), std::string::npos) << r.output;
    // The history says the run stopped, and analyze reports it so rather than as growth.
    const auto a = run_sloshwing("analyze " + quote((out / "history.h5").string()));
    ASSERT_EQ(a.exit_code, 0) << a.output;
    EXPECT_NE(a.output.find("  stopped at "), std::string::npos) << a.output;
  }
}

TEST(StabilityEnvelope, EulerNearMachOne) {
  // Steady flow at M = 0.95 on the coarse grid: a strong shock at the trailing edge. The solver
  // must converge, or stop with a diagnostic; never return garbage loads.
  const auto out = scratch_dir();
  const auto r =
      run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/naca64a010_steady.toml") +
                    " -q --no-progress --out " + quote(out.string()) +
                    " --set reference.mach=0.95 --set aerodynamics.cells_around=128 --set aerodynamics.cells_normal=40"
                    " --set simulation.vtk_every=0");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  for (const char* name : {"/history/scalars/aerodynamics/cl", "/history/scalars/aerodynamics/cd"})
    for (double v : read_h5_doubles(out / "history.h5", name)) EXPECT_TRUE(std::isfinite(v)) << name;
}

INSTANTIATE_TEST_SUITE_P(Extremes, StabilityEnvelope, ::testing::ValuesIn(extremes()),
                         [](const auto& test) { return test.param.name; });

}  // namespace

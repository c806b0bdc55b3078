// The forced tank (tests/bench/tank_response.py on cases/isogai_tank_forced_pitch.toml): the 40 %
// tank alone pitched 0.1 deg about Isogai's axis at 6.7 rad/s, its fuel's moment read against that
// of the same fuel held rigid.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

CommandResult run_tank_response(const fs::path& out, const std::string& arguments) {
  return run_shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SLOSHWING_PYTHON) + " " +
                   quote(std::string(SLOSHWING_SOURCE_DIR) + "/tests/bench/tank_response.py") + " --sloshwing " +
                   quote(SLOSHWING_EXE) + " --out " + quote(out.string()) + " " + arguments);
}

TEST(TankResponse, RigidFuelReadsAsRigid) {
  // fuel_frozen's loads are the rigid-body formula in C++ (toolkit/rigid_fuel_loads.hpp); the tool
  // builds its reference from the history's fuel.rest_* parameters and the motion in Python. They
  // agree, at the small amplitude and at one where the tank's acceleration nears g, to 1e-5 (the
  // fits differ by 1e-7 at 0.1 deg and 1e-6 at 1 deg). The formula itself is checked row by row at
  // 20 deg, where every term shows, by FuelWork.RebuildsTheRigidFuelsLoadExactly.
  const fs::path out = scratch_dir() / "frozen";
  const auto r = run_tank_response(out,
                                   "--spacings 0.04 --amplitudes 0.1,1 --periods 6 --skip 2 --set "
                                   "'fuel.plugin=\"fuel_frozen\"'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csv_records(out / "tank_response.csv");
  ASSERT_EQ(rows.size(), 2u) << r.output;
  for (const auto& row : rows) {
    EXPECT_NEAR(std::stod(row.at("in_phase")), 1.0, 1e-5) << row.at("run");
    EXPECT_NEAR(std::stod(row.at("lag")), 0.0, 1e-5) << row.at("run");
    // The fuel's inertia about the axis against the section's: 22 % (m r^2 + I_c over mu pi rho
    // b^2 r_alpha^2 b^2), the same at both amplitudes.
    EXPECT_NEAR(std::stod(row.at("rigid_inertia_share")), 0.219, 0.002) << row.at("run");
  }
}

TEST(TankResponse, SphFuelFollowsTheRigidFuelUnlessItsRingingIsSampled) {
  // Shaken 0.09 g up and down and turned 0.1 deg far above its first slosh mode, a liquid moves
  // with its tank: in linear theory its load is the rigid liquid's but for the slosh modes' share
  // of the moment, which is bounded by the fuel's inertia about its own centre, 1.5 % of that about
  // the axis, and excited far from resonance here: so within half a per cent in lag, and in phase
  // within the sampling's own error. On the linear path, whose kinks at each step's end make the
  // fuel ring, the moment sampled at the last substep lags by 7 % at this spacing (20 % at 5.7 cm);
  // more than 3 % is asserted, the artifact the others remove:
  // - the Hermite path (substep_motion = "hermite") does not kink: within half a per cent;
  // - the step's mean carried to its end (loads = "step_centred") averages the ringing out; its
  //   extrapolation over half a step overshoots a sinusoid's amplitude by about (w dt)^2 / 3,
  //   0.8 % at 40 steps a period, so in phase within 1.5 %.
  const fs::path out = scratch_dir() / "sph";
  struct Variant {
    const char* name;
    const char* sets;
  };
  std::map<std::string, std::map<std::string, std::string>> row;
  // The two paths are read through the last substep's load, the sample whose ringing they differ in.
  for (const Variant v :
       {Variant{"linear", "'fuel.fuel_sph.substep_motion=\"linear\"' --set 'fuel.fuel_sph.loads=\"last_substep\"'"},
        Variant{"hermite", "'fuel.fuel_sph.substep_motion=\"hermite\"' --set 'fuel.fuel_sph.loads=\"last_substep\"'"},
        Variant{"centred", "'fuel.fuel_sph.loads=\"step_centred\"'"}}) {
    const auto r =
        run_tank_response(out / v.name, std::string("--spacings 0.08 --periods 12 --skip 4 --set ") + v.sets);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto rows = csv_records(out / v.name / "tank_response.csv");
    ASSERT_EQ(rows.size(), 1u) << r.output;
    row[v.name] = rows.front();
  }
  EXPECT_GT(std::stod(row["linear"].at("lag")), 0.03);
  EXPECT_NEAR(std::stod(row["hermite"].at("in_phase")), 1.0, 0.005);
  EXPECT_NEAR(std::stod(row["hermite"].at("lag")), 0.0, 0.005);
  EXPECT_NEAR(std::stod(row["centred"].at("in_phase")), 1.0, 0.015);
  EXPECT_NEAR(std::stod(row["centred"].at("lag")), 0.0, 0.005);
  // The readings have settled: the two halves of the window agree.
  for (const char* v : {"hermite", "centred"}) EXPECT_LT(std::stod(row[v].at("lag_spread")), 0.005) << v;
}

TEST(TankResponse, AHistoryWithoutTheFuelsMassPropertiesIsNamed) {
  // A fuel plugin that reports no mass at rest (or an older history) cannot be read against rigid
  // fuel: the tool names the file and what is missing instead of reading nonsense.
  const fs::path out = scratch_dir() / "no_mass";
  const fs::path run = out / "dx0.04_w6.7_a0.1";
  const auto made =
      run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_tank_forced_pitch.toml") +
                    " -q --no-progress --out " + quote(run.string()) +
                    " --set simulation.periods=3 --set 'fuel.plugin=\"fuel_frozen\"'");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  run_shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SLOSHWING_PYTHON) + " -c \"import h5py; f = h5py.File('" +
            (run / "history.h5").string() + "', 'a'); del f['parameters'].attrs['fuel.rest_inertia']\"");
  const auto r = run_tank_response(out, "--report-only --spacings 0.04 --skip 1");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find((run / "history.h5").string() + " has no fuel.rest_inertia"), std::string::npos) << r.output;
}

}  // namespace

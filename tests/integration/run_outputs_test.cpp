// What a run leaves behind: the HDF5 history and VTK series, restart files that reproduce the
// uninterrupted run bit for bit, a usable history after SIGKILL, and a diagnostic with exit 3
// when a run goes unstable, and damaged restart and history files refused as bad input; the
// history records the --set assignments and every restart that continued it. Cases:
// cases/two_mass_exact.toml and cases/probe.toml.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>
#include <thread>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string cases = std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/";

std::string run_command(const std::string& case_name, const fs::path& out, const std::string& extra = "") {
  return "run " + quote(cases + case_name) + " -q --no-progress --out " + quote(out.string()) + " " + extra;
}

TEST(Restart, ReproducesTheUninterruptedRunBitForBit) {
  const auto dir = scratch_dir();
  const std::string sets = "--set simulation.restart_every=50 --set coupling.relaxation='\"aitken\"'";
  auto r = run_sloshwing(run_command("two_mass_exact.toml", dir / "full", sets));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // A second run, continued from its own restart file at step 100: its history is cut back to
  // step 100 and written again from there.
  r = run_sloshwing(run_command("two_mass_exact.toml", dir / "continued", sets));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto restart_file = dir / "continued" / "restart" / "restart_000100.h5";
  ASSERT_TRUE(fs::exists(restart_file));
  r = run_sloshwing(
      run_command("two_mass_exact.toml", dir / "continued", sets + " --restart " + quote(restart_file.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  for (const char* dataset : {"/history/t", "/history/motion", "/history/loads/fuel", "/history/iterations",
                              "/history/residual", "/history/scalars/fuel/y2", "/history/scalars/structure/energy"}) {
    const auto a = read_h5_doubles(dir / "full" / "history.h5", dataset);
    const auto b = read_h5_doubles(dir / "continued" / "history.h5", dataset);
    ASSERT_EQ(a.size(), b.size()) << dataset;
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << dataset << "[" << i << "]";  // exact
  }
  // The history says how it was made: the --set assignments, and the restart that continued it.
  const fs::path continued = dir / "continued" / "history.h5";
  EXPECT_EQ(read_h5_string_attribute(continued, "/", "case_overrides"),
            "simulation.restart_every=50\ncoupling.relaxation=\"aitken\"");
  const std::string restarts = read_h5_string_attribute(continued, "/", "restarts");
  EXPECT_EQ(restarts.rfind("step 100: " + fs::absolute(restart_file).string() + ", sloshwing ", 0), 0u) << restarts;
  EXPECT_NE(restarts.find(", --set simulation.restart_every=50, --set coupling.relaxation=\"aitken\""),
            std::string::npos)
      << restarts;
  // ... and `analyze` says it.
  r = run_sloshwing("analyze " + quote(continued.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\nmade with --set simulation.restart_every=50 --set coupling.relaxation=\"aitken\"\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\ncontinued from step 100: "), std::string::npos) << r.output;
}

// A restart into a directory without the history of the steps before writes a partial history:
// its rows start after the restart step, its /history attribute first_step says so, `analyze`
// notes it, and a later restart into that directory keeps the rows by their steps.
TEST(Restart, IntoAnEmptyDirectoryWritesAPartialHistoryThatSaysSo) {
  const auto dir = scratch_dir();
  const std::string sets = "--set simulation.restart_every=50";
  auto r = run_sloshwing(run_command("two_mass_exact.toml", dir / "full", sets));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto restart_file = dir / "full" / "restart" / "restart_000100.h5";
  r = run_sloshwing(
      run_command("two_mass_exact.toml", dir / "partial", sets + " --restart " + quote(restart_file.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("partial"), std::string::npos) << r.output;
  const auto partial = dir / "partial" / "history.h5";
  EXPECT_EQ(read_h5_double_attribute(partial, "/history", "first_step"), 101.0);
  const auto full_steps = read_h5_doubles(dir / "full" / "history.h5", "/history/step");
  const auto steps = read_h5_doubles(partial, "/history/step");
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), 101.0);
  EXPECT_EQ(steps.back(), full_steps.back());
  EXPECT_TRUE(std::isnan(read_h5_double_attribute(dir / "full" / "history.h5", "/history", "first_step")));
  r = run_sloshwing("analyze " + quote(partial.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("note: the history is partial: it starts at step 101"), std::string::npos) << r.output;
  // Restarting again from step 150 keeps the rows of steps 101..150 and writes the rest again.
  r = run_sloshwing(
      run_command("two_mass_exact.toml", dir / "partial",
                  sets + " --restart " + quote((dir / "partial" / "restart" / "restart_000150.h5").string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_h5_doubles(partial, "/history/step"), steps);
}

TEST(Restart, RefusesAFileFromAnotherScene) {
  const auto dir = scratch_dir();
  auto r = run_sloshwing(run_command("probe.toml", dir / "probe"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_sloshwing(run_command("two_mass_exact.toml", dir / "other",
                                "--restart " + quote((dir / "probe" / "restart" / "restart_000050.h5").string())));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("restart_000050.h5"), std::string::npos) << r.output;
  r = run_sloshwing(run_command("probe.toml", dir / "missing", "--restart /nonexistent/restart.h5"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

// `path` cut to its first `keep` bytes (a copy interrupted mid-way, a full disk).
fs::path truncated_copy(const fs::path& path, const fs::path& to, std::uintmax_t keep) {
  fs::copy_file(path, to, fs::copy_options::overwrite_existing);
  fs::resize_file(to, keep);
  return to;
}

// `path` with everything after its first 200 bytes overwritten (the superblock survives, the
// object headers behind it do not), as a disk error or a stray write would leave it.
fs::path overwritten_copy(const fs::path& path, const fs::path& to) {
  fs::copy_file(path, to, fs::copy_options::overwrite_existing);
  std::fstream f(to, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(200);
  const std::string junk(fs::file_size(to) - 200, '\xa5');
  f.write(junk.data(), std::streamsize(junk.size()));
  return to;
}

TEST(Restart, RefusesADamagedFileNamingIt) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run_sloshwing(run_command("probe.toml", dir / "probe")).exit_code, 0);
  const auto good = dir / "probe" / "restart" / "restart_000050.h5";
  const fs::path bad[] = {truncated_copy(good, dir / "truncated.h5", fs::file_size(good) / 3),
                          overwritten_copy(good, dir / "overwritten.h5"), write_file(dir / "text.h5", "not HDF5\n")};
  for (const auto& file : bad) {
    const auto r = run_sloshwing(
        run_command("probe.toml", dir / ("from_" + file.stem().string()), "--restart " + quote(file.string())));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("restart file '" + file.string() + "'"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
}

TEST(Analyze, RefusesAHistoryThatIsDamagedOrNotSloshwingsNamingIt) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run_sloshwing(run_command("probe.toml", dir / "probe")).exit_code, 0);
  const auto good = dir / "probe" / "history.h5";
  ASSERT_EQ(run_sloshwing("analyze " + quote(good.string())).exit_code, 0);
  const fs::path bad[] = {truncated_copy(good, dir / "truncated.h5", fs::file_size(good) / 3),
                          overwritten_copy(good, dir / "overwritten.h5"),
                          dir / "probe" / "restart" / "restart_000050.h5",  // HDF5, but no history in it
                          write_file(dir / "text.h5", "not HDF5\n"), dir / "missing.h5"};
  for (const auto& file : bad) {
    const auto r = run_sloshwing("analyze " + quote(file.string()));
    EXPECT_EQ(r.exit_code, 2) << file << "\n" << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
}

TEST(Analyze, TwoStartsOfALinearSectionBelowItsBoundaryBothDecay) {
  // The linear Isogai section below its flutter speed from a small and a ten times larger pitch
  // rate: both decay, and analyze --high-start says so for the two together.
  const auto dir = scratch_dir();
  const std::string linear = quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_linear_flutter.toml");
  const std::string sets =
      " -q --no-progress --set simulation.periods=20 --set simulation.vtk_every=0"
      " --set structure.speed_index=1.0";
  ASSERT_EQ(run_sloshwing("run " + linear + " --out " + quote((dir / "small").string()) + sets +
                          " --set structure.initial_alpha_rate=0.01")
                .exit_code,
            0);
  ASSERT_EQ(run_sloshwing("run " + linear + " --out " + quote((dir / "high").string()) + sets +
                          " --set structure.initial_alpha_rate=0.1")
                .exit_code,
            0);
  const auto r = run_sloshwing("analyze " + quote((dir / "small" / "history.h5").string()) +
                               " -Q structure/alpha --high-start " + quote((dir / "high" / "history.h5").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("structure/alpha from both starts: decaying"), std::string::npos) << r.output;
}

TEST(Kill, HistoryAfterSigkillOpensAndHoldsEveryCompletedStep) {
  const auto dir = scratch_dir();
  const auto marker = dir / "committed";
  const auto out = dir / "out";
  // 200 steps of 20 ms each, about 4 s; killed once the probe has committed ten steps (polled
  // every 50 ms, so a slow start on a loaded machine does not kill it before its first step).
  const std::string wait_for_ten_steps = "for i in $(seq 1200); do c=$(cat " + quote(marker.string()) +
                                         " 2>/dev/null); [ \"${c:-0}\" -ge 10 ] 2>/dev/null && break; kill -0 $pid "
                                         "2>/dev/null || break; sleep 0.05; done; ";
  const std::string command =
      "SLOSHWING_PLUGIN_PATH=" + quote(SLOSHWING_TEST_PLUGIN_DIR) + " " + quote(SLOSHWING_EXE) + " " +
      run_command(
          "probe.toml", out,
          "--set aerodynamics.sleep_ms=20 --set aerodynamics.commit_marker=" + quote("\"" + marker.string() + "\"")) +
      " >/dev/null 2>&1 & pid=$!; " + wait_for_ten_steps + "kill -9 $pid; wait $pid; echo killed $?";
  const auto r = run_shell(command);
  ASSERT_NE(r.output.find("killed 137"), std::string::npos) << r.output;  // 128 + SIGKILL

  long committed = 0;
  std::ifstream(marker) >> committed;
  ASSERT_GE(committed, 10);
  const auto t = read_h5_doubles(out / "history.h5", "/history/t");
  const auto motion = read_h5_doubles(out / "history.h5", "/history/motion");
  // Row 0 is t = 0; the step being written when the process died may be missing, no other.
  const long steps_in_file = long(t.size()) - 1;
  std::cout << committed << " steps committed, " << steps_in_file << " in the history\n";
  EXPECT_GE(steps_in_file, committed - 1);
  EXPECT_LE(steps_in_file, committed);
  ASSERT_EQ(motion.size(), t.size() * 9);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 0.01 * double(i), 1e-12);
  for (double v : motion) EXPECT_TRUE(std::isfinite(v));
}

// While a run goes: h5py opens its history and reads the rows written so far (the history is
// written without HDF5's file lock, every row flushed); a second run into the same output
// directory is refused (exit 2) while the first holds it; viz/plot_history.py --follow redraws
// until the run has ended. The probe run: 200 steps of 20 ms each, about 4 s.
TEST(LiveHistory, ReadWhileTheRunGoesAndOneRunPerDirectory) {
  const auto dir = scratch_dir();
  const auto marker = dir / "committed";
  const auto out = dir / "out";
  const std::string exe =
      "SLOSHWING_PLUGIN_PATH=" + quote(SLOSHWING_TEST_PLUGIN_DIR) + " " + quote(SLOSHWING_EXE) + " ";
  const std::string wait_for_ten_steps = "for i in $(seq 1200); do c=$(cat " + quote(marker.string()) +
                                         " 2>/dev/null); [ \"${c:-0}\" -ge 10 ] 2>/dev/null && break; kill -0 $pid "
                                         "2>/dev/null || break; sleep 0.05; done; ";
  const std::string read_rows =
      std::string(SLOSHWING_PYTHON) +
      " -c 'import h5py, sys; f = h5py.File(sys.argv[1], \"r\"); print(\"rows\", len(f[\"history/t\"]))' " +
      quote((out / "history.h5").string()) + "; ";
  const std::string second = exe + run_command("probe.toml", out) + " > " + quote((dir / "second.txt").string()) +
                             " 2>&1; echo second exit $?; ";
  const std::string follow = std::string(SLOSHWING_PYTHON) + " " +
                             quote(std::string(SLOSHWING_SOURCE_DIR) + "/viz/plot_history.py") + " " +
                             quote((out / "history.h5").string()) + " --follow 0.3 -o " +
                             quote((dir / "live.png").string()) + " | wc -l | sed 's/^/redraws /'; ";
  const auto r = run_shell(
      exe +
      run_command("probe.toml", out,
                  "--set simulation.steps=200 --set aerodynamics.sleep_ms=20 --set aerodynamics.commit_marker=" +
                      quote("\"" + marker.string() + "\"")) +
      " > /dev/null 2>&1 & pid=$!; " + wait_for_ten_steps + read_rows + second + follow +
      "wait $pid; echo first exit $?");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("rows ([0-9]+)"))) << r.output;
  EXPECT_GE(std::stol(m[1]), 11) << r.output;   // t = 0 and at least ten steps, mid-run
  EXPECT_LT(std::stol(m[1]), 201) << r.output;  // not yet the whole run
  EXPECT_NE(r.output.find("second exit 2"), std::string::npos) << r.output;
  const std::string refused = read_text(dir / "second.txt");
  EXPECT_NE(refused.find("another sloshwing run is writing into this output directory"), std::string::npos) << refused;
  EXPECT_NE(refused.find(out.string()), std::string::npos) << refused;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("redraws ([0-9]+)"))) << r.output;
  EXPECT_GE(std::stol(m[1]), 2) << r.output;  // at least once while running and once at the end
  EXPECT_TRUE(fs::exists(dir / "live.png"));
  EXPECT_NE(r.output.find("first exit 0"), std::string::npos) << r.output;
  EXPECT_EQ(read_h5_doubles(out / "history.h5", "/history/t").size(), 201u);
}

TEST(RunOutputs, AnOutputPathThatIsAFileIsRefusedNamingIt) {
  const auto dir = scratch_dir();
  const auto file = dir / "not_a_directory";
  std::ofstream(file) << "a file where the output directory would go\n";
  const auto r = run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_linear_flutter.toml") +
                               " -q --no-progress --out " + quote((file / "run").string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((file / "run").string() + ": cannot use this as the output directory"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST(Unstable, StopsWithExitThreeAndKeepsWhatWasWritten) {
  const auto dir = scratch_dir();
  const auto r = run_sloshwing(
      run_command("probe.toml", dir, "--set aerodynamics.nan_after_steps=30 --set simulation.vtk_every=10"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("test_probe"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step 31"), std::string::npos) << r.output;
  const auto t = read_h5_doubles(dir / "history.h5", "/history/t");
  EXPECT_EQ(t.size(), 31u);  // t = 0 and the 30 completed steps
  // The VTK series of the structure ends with the last good step, t = 0.3 s.
  const std::string pvd = read_text(dir / "structure_mass.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.3"), std::string::npos) << pvd;
  EXPECT_TRUE(fs::exists(dir / "vtk" / "structure_mass_000030.vtp"));
  EXPECT_TRUE(fs::exists(dir / "run.log"));
  EXPECT_NE(read_text(dir / "run.log").find("non-finite"), std::string::npos);
}

TEST(MaxIterations, CountedInTheHistoryOrAnErrorWhenAsked) {
  const auto dir = scratch_dir();
  const std::string tight = "--set coupling.max_iterations=2 --set coupling.relaxation='\"constant\"'";
  auto r = run_sloshwing(run_command("two_mass_exact.toml", dir / "warn", tight));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto converged = read_h5_doubles(dir / "warn" / "history.h5", "/history/converged");
  double not_converged = 0;
  for (double c : converged) not_converged += c == 0;
  EXPECT_GT(not_converged, 0);
  r = run_sloshwing(
      run_command("two_mass_exact.toml", dir / "error", tight + " --set coupling.on_max_iterations='\"error\"'"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("did not converge"), std::string::npos) << r.output;
}

TEST(DefaultCase, RunsAndWritesHistoryAndVtk) {
  // The case the README's run command runs (cases/slosh_box.toml: 3 s of the hinged box, 246
  // coupled steps, a VTK frame every 2): it leaves the particle, wall and tank series ParaView
  // animates and the HDF5 history. Its wall time is printed, not asserted.
  const auto out = scratch_dir();
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/slosh_box.toml") +
                               " --no-progress --out " + quote(out.string()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "default case: " << seconds << " s wall time\n";
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("done: 246 steps"), std::string::npos) << r.output;
  EXPECT_EQ(h5_dims(out / "history.h5", "/history/motion"), (std::vector<unsigned long long>{247, 9}));
  for (const char* series : {"fuel_particles.pvd", "fuel_walls.pvd", "fuel_tank.pvd"}) {
    const std::string pvd = read_text(out / series);
    EXPECT_NE(pvd.find("<Collection>"), std::string::npos) << series;
    long snapshots = 0;
    for (auto at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1)) ++snapshots;
    EXPECT_EQ(snapshots, 246 / 2 + 1) << series;
  }
}

TEST(Check, ValidatesWithoutRunning) {
  const auto r =
      run_sloshwing("check " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_free_vibration.toml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pitch_plunge"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4000 steps"), std::string::npos) << r.output;
}

// The probe sleeps 20 ms a step, so five trial steps take at least 0.02 s each and the 200-step run
// at least 4 s (0:04); check writes nothing into the output directory.
TEST(Check, TrialStepsGiveARoughRunTime) {
  const auto dir = scratch_dir();
  const auto r = run_sloshwing(
      "check " + quote(cases + "probe.toml") + " --trial-steps 5 --set simulation.steps=200" +
      " --set aerodynamics.sleep_ms=20 --set simulation.output_dir=" + quote("\"" + (dir / "out").string() + "\""));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("5 trial steps: ([0-9.e+-]+) s each"))) << r.output;
  EXPECT_GE(std::stod(m[1]), 0.02) << r.output;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("rough run time ([0-9]+):([0-9]+)"))) << r.output;
  EXPECT_GE(60 * std::stol(m[1]) + std::stol(m[2]), 4) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "history.h5"));
}

}  // namespace

// `sloshwing sweep` on cases/sweep_section.toml: the summary, its equality between local worker
// processes and MPI ranks, resuming a killed sweep, and refusing to mix two grids in one directory.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/sweep_section.toml";
const std::string grid = "--vary structure.speed_index=1.0:2.8:4";  // the last point is past flutter (2.37)

// One point of 600 steps with a restart file every 100.
const std::string one_point_with_restarts = "--vary structure.speed_index=1.5:1.5:1 --set simulation.restart_every=100";

// Leaves a finished run's directory as a kill after step 300 would have left it: not finished, its
// restart files up to step 300 (the later ones never written).
void leave_as_killed_after_step_300(const fs::path& run) {
  fs::remove(run / "finished");
  for (const char* later : {"restart_000400.h5", "restart_000500.h5", "restart_000600.h5"})
    fs::remove(run / "restart" / later);
}

TEST(Sweep, LocalSweepWritesOneRowPerPoint) {
  const auto out = scratch_dir() / "local";
  const auto r = run_sloshwing("sweep " + quote(case_file) + " " + grid + " --jobs 2 --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csv_rows(out / "summary.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][1], "structure.speed_index");
  EXPECT_EQ(rows[1][1], "1");
  EXPECT_EQ(rows[4][1], "2.8");
  for (int i = 1; i <= 4; ++i) EXPECT_TRUE(fs::exists(out / ("point_0000" + std::to_string(i - 1)) / "history.h5"));
  // Column 10 is the response: below the boundary it decays; above it grows until the section's
  // pitch limit stops the run, which the summary calls stopped, not growing.
  EXPECT_EQ(rows[1][10], "decaying");
  EXPECT_EQ(rows[4][10], "stopped");
  EXPECT_EQ(rows[4][3], "unstable");
}

TEST(Sweep, MpiRanksGiveTheSameSummaryAsLocalProcesses) {
  const auto dir = scratch_dir();
  auto r =
      run_sloshwing("sweep " + quote(case_file) + " " + grid + " --jobs 2 --out " + quote((dir / "local").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Open MPI refuses root without these and more ranks than cores without --oversubscribe.
  std::string ranks_env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
#if defined(__SANITIZE_ADDRESS__)
  // Open MPI never frees what MPI_Init allocates, and it unloads its components before
  // LeakSanitizer reports, so those leaks have no module name to suppress them by. The ranks run
  // without leak checking; address and undefined-behaviour checks stay on.
  ranks_env += "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
#endif
  r = run_shell(ranks_env + "SLOSHWING_PLUGIN_PATH=" + quote(SLOSHWING_TEST_PLUGIN_DIR) +
                " mpirun --oversubscribe -n 3 " + quote(SLOSHWING_EXE) + " sweep " + quote(case_file) + " " + grid +
                " --jobs 1 --out " + quote((dir / "mpi").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("on each of 3 MPI ranks"), std::string::npos) << r.output;
  const std::string local = read_text(dir / "local" / "summary.csv"), mpi = read_text(dir / "mpi" / "summary.csv");
  ASSERT_FALSE(local.empty());
  EXPECT_EQ(local, mpi);
}

TEST(Sweep, AKilledSweepResumesWhereItStopped) {
  const auto dir = scratch_dir();
  const std::string eight = "--vary structure.speed_index=1.0:2.0:8 --set simulation.periods=60";  // ~1 s a point
  auto r =
      run_sloshwing("sweep " + quote(case_file) + " " + eight + " --jobs 1 --out " + quote((dir / "whole").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Killed with its running point: the whole process group, as a terminal's Ctrl-C or a batch
  // system's kill would end it.
  const std::string command = "SLOSHWING_PLUGIN_PATH=" + quote(SLOSHWING_TEST_PLUGIN_DIR) + " setsid " +
                              quote(SLOSHWING_EXE) + " sweep " + quote(case_file) + " " + eight + " --jobs 1 --out " +
                              quote((dir / "killed").string());
  // Killed as soon as the first point has finished (polled every 50 ms, at most 60 s), so that
  // neither a slow start nor a fast machine moves the kill out of the sweep.
  const std::string first_finished = quote((dir / "killed" / "point_00000" / "finished").string());
  r = run_shell(
      command + " >/dev/null 2>&1 & pid=$!; for i in $(seq 1200); do [ -e " + first_finished +
      " ] && break; kill -0 $pid 2>/dev/null || break; sleep 0.05; done; kill -9 -$pid; wait $pid; echo killed");
  ASSERT_NE(r.output.find("killed"), std::string::npos);
  int finished_before = 0;
  for (int i = 0; i < 8; ++i)
    finished_before += fs::exists(dir / "killed" / ("point_0000" + std::to_string(i)) / "finished");
  ASSERT_GT(finished_before, 0) << "the sweep was killed before any point finished";
  ASSERT_LT(finished_before, 8) << "the sweep finished before it was killed";
  r = run_sloshwing("sweep " + quote(case_file) + " " + eight + " --jobs 1 --out " + quote((dir / "killed").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int skipped = 0;
  for (auto at = r.output.find("finished earlier"); at != std::string::npos;
       at = r.output.find("finished earlier", at + 1))
    ++skipped;
  EXPECT_EQ(skipped, finished_before) << r.output;
  EXPECT_EQ(read_text(dir / "killed" / "summary.csv"), read_text(dir / "whole" / "summary.csv"));
}

TEST(Sweep, AKilledPointContinuesFromItsLastRestartFile) {
  // One point of 600 steps with a restart file every 100. Two copies are left as a kill would
  // leave them, not finished: one with its restart files up to step 300 (the later ones never
  // written), one whose history was cut short mid-write as well. The first continues from step
  // 300 and ends bit for bit on the uninterrupted history; the second's restart is refused, and
  // the point runs again from nothing, to the same history.
  const auto dir = scratch_dir();
  auto sweep = [&](const fs::path& out) {
    const auto r =
        run_sloshwing("sweep " + quote(case_file) + " " + one_point_with_restarts + " --out " + quote(out.string()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r;
  };
  sweep(dir / "whole");
  const fs::path whole = dir / "whole" / "point_00000";
  ASSERT_TRUE(fs::exists(whole / "restart" / "restart_000500.h5"));
  for (const char* copy : {"killed", "cut"}) {
    fs::copy(dir / "whole", dir / copy, fs::copy_options::recursive);
    leave_as_killed_after_step_300(dir / copy / "point_00000");
  }
  write_file(dir / "cut" / "point_00000" / "history.h5", "HDF5 cut short");
  // The killed piece's length, as its files' times give it: started 100 s ago, its files last
  // written 40 s ago, so 60 s that the whole run's time in `finished` must count (and that the
  // refused one, run again from its start, must not).
  const auto now = fs::file_time_type::clock::now();
  const fs::path killed = dir / "killed" / "point_00000", cut = dir / "cut" / "point_00000";
  for (const fs::path& p : {killed, cut}) {
    fs::last_write_time(p / "piece_started", now - std::chrono::seconds(100));
    fs::last_write_time(p / "console.log", now - std::chrono::seconds(50));
    fs::last_write_time(p / "history.h5", now - std::chrono::seconds(45));
    fs::last_write_time(p / "run.log", now - std::chrono::seconds(40));
  }
  for (const char* copy : {"killed", "cut"}) {
    sweep(dir / copy);
    const fs::path p = dir / copy / "point_00000";
    EXPECT_TRUE(fs::exists(p / "finished")) << copy;
    EXPECT_EQ(read_h5_doubles(p / "history.h5", "/history/motion"),
              read_h5_doubles(whole / "history.h5", "/history/motion"))
        << copy;
  }
  const std::string killed_log = read_text(dir / "killed" / "point_00000" / "console.log");
  EXPECT_NE(killed_log.find("continuing from"), std::string::npos) << killed_log;
  EXPECT_NE(killed_log.find("at step 300"), std::string::npos) << killed_log;
  auto seconds_in_finished = [](const fs::path& p) {
    std::istringstream in(read_text(p / "finished"));
    int code = -1;
    double seconds = -1;
    in >> code >> seconds;
    return seconds;
  };
  EXPECT_GE(seconds_in_finished(killed), 60.0);
  EXPECT_LT(seconds_in_finished(killed), 90.0);
  EXPECT_LT(seconds_in_finished(cut), 60.0);  // from its start: the earlier pieces made none of it
  EXPECT_NE(read_text(cut / "console.log").find("the point runs again from its start"), std::string::npos)
      << read_text(cut / "console.log");
  // Nothing is lost: the refused run's files, with its log saying why, are kept aside.
  EXPECT_EQ(read_text(cut / "refused" / "history.h5"), "HDF5 cut short");
  const std::string refused_log = read_text(cut / "refused" / "console.log");
  EXPECT_NE(refused_log.find("is not an HDF5 file"), std::string::npos) << refused_log;
}

TEST(Sweep, APointAnotherRunStillWritesIsLeftAlone) {
  // A sweep killed while its run went on, then started again: the running point's directory is
  // not resumed or wiped under it; the sweep stops with the directory named.
  const auto dir = scratch_dir();
  const std::string sweep =
      "sweep " + quote(case_file) + " " + one_point_with_restarts + " --out " + quote(dir.string());
  ASSERT_EQ(run_sloshwing(sweep).exit_code, 0);
  const fs::path p = dir / "point_00000";
  fs::remove(p / "finished");
  // Held as a running `sloshwing run` holds it, by a shell that sleeps with the lock.
  const auto lock = quote((p / ".sloshwing.lock").string());
  const auto held =
      run_shell("flock -n " + lock + " sleep 5 & sleep 0.5; SLOSHWING_PLUGIN_PATH=" + quote(SLOSHWING_TEST_PLUGIN_DIR) +
                " " + quote(SLOSHWING_EXE) + " " + sweep + " 2>&1; echo exit $?; wait");
  EXPECT_NE(held.output.find("another sloshwing run is writing into this output directory"), std::string::npos)
      << held.output;
  EXPECT_NE(held.output.find("exit 2"), std::string::npos) << held.output;
  EXPECT_TRUE(fs::exists(p / "history.h5"));
  EXPECT_TRUE(fs::exists(p / "restart" / "restart_000600.h5"));
}

TEST(Sweep, RefusesToMixTwoGridsInOneDirectory) {
  const auto out = scratch_dir();
  auto r = run_sloshwing("sweep " + quote(case_file) + " --vary structure.speed_index=1.0:1.2:2 --out " +
                         quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_sloshwing("sweep " + quote(case_file) + " --vary structure.speed_index=1.0:1.4:3 --out " +
                    quote(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("different sweep"), std::string::npos) << r.output;
}

TEST(Sweep, BadVaryKeyIsReportedOnceBeforeAnyRun) {
  const auto out = scratch_dir();
  const auto r =
      run_sloshwing("sweep " + quote(case_file) + " --vary structure.speed_indx=1:2:3 --out " + quote(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("speed_indx"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "point_00000"));
}

TEST(Boundary, AKilledRunOfASearchContinuesFromItsLastRestartFile) {
  // A search, then a copy of it left as a kill during its second run would leave it (restart
  // files up to step 300, not finished): searched again, that run continues from step 300 and
  // the tables come out as the uninterrupted search's.
  const auto dir = scratch_dir();
  auto search = [&](const fs::path& out) {
    const auto r = run_sloshwing("boundary " + quote(case_file) + " --out " + quote(out.string()) +
                                 " --vf 1.0,2.8 --scan 3 --tolerance 0.05 --mach-key structure.frequency_ratio --mach 1"
                                 " --set simulation.restart_every=100 -q");
    EXPECT_EQ(r.exit_code, 0) << r.output;
  };
  search(dir / "whole");
  fs::copy(dir / "whole", dir / "killed", fs::copy_options::recursive);
  const fs::path run = dir / "killed" / "mach_1" / "speed_1.9";
  ASSERT_TRUE(fs::exists(run / "restart" / "restart_000600.h5"));
  leave_as_killed_after_step_300(run);
  search(dir / "killed");
  EXPECT_NE(read_text(run / "console.log").find("at step 300"), std::string::npos) << read_text(run / "console.log");
  EXPECT_EQ(read_text(dir / "killed" / "runs.csv"), read_text(dir / "whole" / "runs.csv"));
}

TEST(Boundary, SearchesAtOtherMachNumbersAddToTheTables) {
  // Two searches into one folder, each at one value of the "Mach" axis (here the frequency ratio,
  // through --mach-key, so that the section's linear aerodynamics need no Mach number): the
  // second keeps the first's rows; repeating one replaces its own.
  const auto out = scratch_dir();
  auto search = [&](const char* value) {
    const auto r = run_sloshwing(
        "boundary " + quote(case_file) + " --out " + quote(out.string()) +
        " --vf 1.0,2.8 --scan 3 --tolerance 0.05 --mach-key structure.frequency_ratio --mach " + value + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  };
  search("1");
  search("0.9");
  search("1");
  // Without -q the search says each run's verdict as it ends (the repeated one finds its runs).
  const auto r = run_sloshwing("boundary " + quote(case_file) + " --out " + quote(out.string()) +
                               " --vf 1.0,2.8 --scan 3 --tolerance 0.05 --mach-key structure.frequency_ratio --mach 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Mach 1, run 1 of at most 30: structure.speed_index = 1: decaying"), std::string::npos)
      << r.output;
  const auto rows = csv_rows(out / "boundary.csv");
  ASSERT_EQ(rows.size(), 3u);  // the header and one row per value
  EXPECT_EQ(rows[1][0], "0.9");
  EXPECT_EQ(rows[2][0], "1");
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][1], "1") << "found";
}

}  // namespace

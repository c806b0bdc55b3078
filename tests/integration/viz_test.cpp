// The plotting script in viz/ on a real history file: it must find an interpreter with h5py and
// matplotlib (re-running itself under SLOSHWING_PYTHON, Debian's /usr/bin/python3, if needed) and
// write a non-empty PNG; `--plot` runs its scripts under the Python the environment names.
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace sloshwing::test;

// Two periods of the wind-off section into `out`: a small history to plot.
void run_free_vibration(const std::filesystem::path& out) {
  const auto r = run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_free_vibration.toml") +
                               " -q --no-progress --set simulation.periods=2 --set simulation.vtk_every=0 --out " +
                               quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

TEST(Viz, PlotHistoryWritesAPng) {
  const auto out = scratch_dir();
  ASSERT_NO_FATAL_FAILURE(run_free_vibration(out));
  CommandResult r;
  const auto png = out / "plot.png";
  r = run_shell("python3 " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/viz/plot_history.py") + " " +
                quote((out / "history.h5").string()) + " -q structure/h -q structure/alpha -o " + quote(png.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string bytes = read_text(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // An unknown quantity is an error that lists the valid ones.
  r = run_shell("python3 " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/viz/plot_history.py") + " " +
                quote((out / "history.h5").string()) + " -q structure/alfa");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("structure/alpha"), std::string::npos) << r.output;
}

TEST(Viz, PlotRunsUnderThePythonTheEnvironmentNames) {
  const auto out = scratch_dir();
  ASSERT_NO_FATAL_FAILURE(run_free_vibration(out));
  CommandResult r;
  // A Python that is not there: the analysis is printed, the plot is a warning naming it.
  r = run_shell("SLOSHWING_PYTHON=/nonexistent/python3 " + quote(SLOSHWING_EXE) + " analyze " +
                quote((out / "history.h5").string()) + " --plot");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/python3 not found"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "history.png"));
}

}  // namespace

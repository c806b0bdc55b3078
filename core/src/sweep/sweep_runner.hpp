#pragma once
// Runs the points of a sweep, each a normal `sloshwing run` with --set overrides in its own
// directory, at most `jobs` at a time, and skips the points an earlier sweep finished, so that a
// killed sweep continues where it stopped. A point is finished when its run ended by itself (exit
// 0, 2 or 3: success, refused input, unstable); a crash or a kill leaves it to be run again, from
// the last restart file the run wrote (`restart_every`), which continues it bit for bit with the
// same executable and plugins, or from nothing when it wrote none or the restart is refused (the
// killed run's files then move to <point>/refused/). A point whose directory another run still
// holds is refused with InputError before anything is touched. A point's `finished` file holds its exit
// code and its run's wall time in seconds, the pieces of a killed and continued run together.
#include "sweep/sweep_grid.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sloshwing::sweep {

struct SweepOptions {
  std::filesystem::path case_path;
  std::filesystem::path out_dir;
  std::vector<SweepAxis> axes;
  std::vector<std::string> overrides;    // --set for every point
  std::vector<std::string> plugin_path;  // --plugin-path for every point
  int jobs = 1;
};

struct PointResult {
  int index = 0;
  int exit_code = -1;    // -1: not run
  bool skipped = false;  // finished by an earlier sweep
  double seconds = 0;
};

std::filesystem::path point_directory(const std::filesystem::path& out_dir, int index);

// The exit code a finished point recorded, or -1 if it has not finished.
int finished_exit_code(const std::filesystem::path& point_dir);

// Writes the sweep's definition to out_dir/sweep.txt, or checks that it equals the one there, so
// that a resumed sweep never mixes points of two different grids (InputError if it would).
void record_or_check_definition(const SweepOptions& options);

// The `sloshwing run` arguments of one point whose output goes to `dir`, continuing from
// `restart` unless it is empty.
std::vector<std::string> run_arguments(const SweepOptions& options, const SweepPoint& point,
                                       const std::filesystem::path& dir, const std::filesystem::path& restart = {});

// The newest restart file in dir/restart (restart_<step>.h5), or empty when there is none.
std::filesystem::path last_restart_file(const std::filesystem::path& dir);

// Runs one point in `dir` and waits for it, unless it finished there before; its exit code.
int run_point_in(const SweepOptions& options, const SweepPoint& point, const std::filesystem::path& dir);

using PointCallback = std::function<void(const PointResult&)>;
std::vector<PointResult> run_points(const SweepOptions& options, const std::vector<SweepPoint>& points,
                                    const PointCallback& on_done);

}  // namespace sloshwing::sweep

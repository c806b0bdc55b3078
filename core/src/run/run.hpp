#pragma once
// `sloshwing run`: a scene stepped from start (or a restart file) to its end, writing the HDF5
// history every step, VTK snapshots and restart files on their cadence. A run that goes unstable
// stops with the diagnostic (Unstable) after flushing what it has written.
#include "io/restart_file.hpp"
#include "run/scene.hpp"

#include <filesystem>
#include <map>
#include <optional>

namespace sloshwing {

struct RunOptions {
  SceneOptions scene;
  std::optional<std::filesystem::path> output_dir;  // overrides [simulation] output_dir
  std::optional<std::filesystem::path> restart;     // continue from this restart file
  bool progress = true;
};

struct RunSummary {
  std::filesystem::path output_dir;
  long steps = 0;          // steps taken by this run
  long not_converged = 0;  // steps that reached max_iterations
  double mean_iterations = 0;
  double wall_seconds = 0;
};

// Time step and number of steps from [simulation] and the structure's reference period.
struct TimeGrid {
  double dt = 0;
  long steps = 0;
};
TimeGrid resolve_time_grid(const SimulationSettings& s, const Structure& structure);

// The output directory a case writes to: --out, else [simulation] output_dir (relative to the
// working directory), else output/<name>.
std::filesystem::path resolve_output_dir(const RunOptions& options, const SimulationSettings& s);

RunSummary run_case(const RunOptions& options);

// The numbers that describe a loaded scene, "<role>.<name>": every plugin's parameters (particles,
// cells, ...), g b / c^2 and gravity, and where the fuel sits at rest. A run logs them and stores
// them in history.h5's /parameters; `check` prints them.
std::map<std::string, double> scene_parameters(const Scene& scene);

// The scheduler's committed state as a restart file holds it (step, time, motion, loads by role,
// relaxation), without the plugins' states.
io::RestartData committed_restart_data(const Scheduler& scheduler);
// Its inverse: the state Scheduler::resume takes, from a restart file's data.
CommittedState committed_state(const io::RestartData& data, const Scheduler& scheduler);

}  // namespace sloshwing

#include "run/run.hpp"

#include "coupling/run_stopped.hpp"
#include "io/history_file.hpp"
#include "io/restart_file.hpp"
#include "io/vtk_series_writer.hpp"
#include "plugins/plugin_exceptions.hpp"
#include "run/output_lock.hpp"
#include "run/progress.hpp"
#include "run/version.hpp"
#include "run/wall_clock.hpp"

#include <sloshwing/detail/suggest.hpp>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sloshwing {
namespace {

namespace fs = std::filesystem;

// Puts what a plugin hands a sink (scalars, profiles) into a row's map, by name.
template <class Sink, class Value>
class Collector : public Sink {
 public:
  explicit Collector(std::map<std::string, Value>& out) : out_(out) {}
  void add(const std::string& name, Value value) override { out_[name] = std::move(value); }

 private:
  std::map<std::string, Value>& out_;
};
using ScalarCollector = Collector<ScalarSink, double>;
using ProfileCollector = Collector<ProfileSink, std::vector<double>>;

// Everything a run writes, in one place so that an unstable stop can flush it all.
class RunOutputs {
 public:
  RunOutputs(const Scene& scene, const Scheduler& scheduler, fs::path dir, const SimulationSettings& s)
      : scene_(scene), scheduler_(scheduler), dir_(std::move(dir)), settings_(s), vtk_(dir_) {}

  // restart_note: what continues the run, for the history's "restarts" (empty for a run from the start).
  void start_history(std::optional<long> resume_rows, const std::map<std::string, double>& parameters,
                     const std::string& restart_note) {
    const fs::path file = dir_ / "history.h5";
    if (resume_rows && fs::exists(file)) {
      history_.emplace(io::HistoryFile::resume(file, *resume_rows, restart_note));
      vtk_.resume_at(scheduler_.committed().t);
      return;
    }
    if (resume_rows)
      spdlog::warn(
          "{} has no history.h5 to continue: the new history.h5 is partial, its first row is step {}, after "
          "the restart step {} (not the initial state; its /history attribute first_step = {} says so). Give "
          "--out the directory of the run the restart file comes from to continue its whole history",
          dir_.string(), *resume_rows, *resume_rows - 1, *resume_rows);
    io::RunInfo info;
    info.case_text = scene_.case_file.text;
    info.case_path = fs::absolute(scene_.case_file.path).string();
    info.case_overrides = scene_.case_file.overrides;
    info.restart_note = restart_note;
    info.sloshwing_version = sloshwing_version();
    for (const auto& p : scene_.plugins)
      info.plugins[role_name(p.role)] = p.name + " " + p.info.version + " " + p.info.path.string();
    info.parameters = parameters;
    if (resume_rows) info.first_step = *resume_rows;
    try {
      info.reference_period = scene_.structure()->reference_period();
    } catch (const NotProvided&) { info.reference_period = NAN; }
    history_.emplace(io::HistoryFile::create(file, info));
    if (resume_rows) vtk_.resume_at(scheduler_.committed().t);
  }

  void write_step(const StepReport& report) {
    const CommittedState& c = scheduler_.committed();
    io::HistoryRow row;
    row.step = c.step;
    row.t = c.t;
    row.motion = c.motion;
    const auto models = scheduler_.models();
    for (std::size_t i = 0; i < models.size(); ++i) row.loads[role_name(models[i].role)] = c.model_loads[i];
    row.loads["total"] = scheduler_.total_loads();
    row.iterations = report.iterations;
    row.residual = report.residual;
    row.converged = report.converged;
    for (const auto& p : scene_.plugins) {
      ScalarCollector sink(row.scalars[role_name(p.role)]);
      p.object->scalars(sink);
    }
    row.scalars["coupling"]["fuel_substeps"] = report.fuel_substeps;
    // Whether the step was taken again (coupling.md): 1 with every fuel pass at the iterations' cap
    // on the fuel's estimate, 2 after a refused trial, 3 both.
    row.scalars["coupling"]["taken_again"] = (report.every_pass ? 1 : 0) + (report.after_refusal ? 2 : 0);
    // How often the fuel's solver ran in the step ([coupling] fuel_in_iterations), for fuelled scenes.
    for (const auto& m : models)
      if (m.subcycled()) row.scalars["coupling"]["fuel_passes"] = report.fuel_passes;
    history_->append(row);
  }

  // The output step: the VTK snapshots and the profiles of the HDF5 history.
  void write_output_step() {
    const CommittedState& c = scheduler_.committed();
    io::ProfileRow profiles;
    profiles.step = c.step;
    profiles.t = c.t;
    for (const auto& p : scene_.plugins) {
      vtk_.begin_snapshot(role_name(p.role), c.step, c.t);
      p.object->fields(vtk_);
      ProfileCollector sink(profiles.profiles[role_name(p.role)]);
      p.object->profiles(sink);
    }
    history_->append_profiles(profiles);
  }

  void write_restart() {
    io::RestartData data = committed_restart_data(scheduler_);
    for (const auto& p : scene_.plugins) {
      try {
        p.object->save_state(data.states[role_name(p.role)]);
      } catch (const NotProvided& e) {
        throw InputError(SourceLocation{scene_.case_file.path.string(), 0}, "[simulation] restart_every",
                         p.who() + " cannot write restart files (" + e.what() + ")");
      }
      data.plugins[role_name(p.role)] = p.name;
    }
    data.case_text = scene_.case_file.text;
    fs::create_directories(dir_ / "restart");
    char name[64];
    std::snprintf(name, sizeof name, "restart_%06ld.h5", data.step);
    io::write_restart(dir_ / "restart" / name, data);
  }

  // The history says the run stopped, who stopped it and why.
  void mark_stopped(const io::StopRecord& stop) { history_->mark_stopped(stop); }

  const fs::path& dir() const { return dir_; }

 private:
  const Scene& scene_;
  const Scheduler& scheduler_;
  fs::path dir_;
  SimulationSettings settings_;
  io::VtkSeriesWriter vtk_;
  std::optional<io::HistoryFile> history_;
};

void restore(const io::RestartData& data, Scene& scene, Scheduler& scheduler, const fs::path& file) {
  std::map<std::string, std::string> current;
  for (const auto& p : scene.plugins) current[role_name(p.role)] = p.name;
  io::check_restart_plugins(data, current, file);
  for (const auto& p : scene.plugins) {
    try {
      p.object->load_state(data.states.at(role_name(p.role)));
    } catch (const NotProvided& e) {
      throw InputError(SourceLocation{file.string(), 0}, "", p.who() + " cannot restart: " + e.what());
    } catch (const std::out_of_range&) {
      throw InputError(SourceLocation{file.string(), 0}, "",
                       "has no state for role '" + std::string(role_name(p.role)) + "'");
    } catch (const std::exception& e) {
      // InputError or std::invalid_argument by the SDK's contract: a state that does not fit the
      // case (another particle count, another grid), which the plugin cannot know the file of.
      if (!dynamic_cast<const InputError*>(&e) && !dynamic_cast<const std::invalid_argument*>(&e)) throw;
      throw InputError(SourceLocation{file.string(), 0}, "", "does not fit the case's " + p.who() + ": " + e.what());
    }
  }
  scheduler.resume(committed_state(data, scheduler));
}

// Where the coupled steps' time went: each load model, the structure, the rest (prediction,
// relaxation, commits, outputs are outside step() and not counted).
void log_cost(const Scheduler& scheduler) {
  const CostBreakdown& c = scheduler.cost();
  if (!(c.total > 0)) return;
  std::string parts;
  for (std::size_t i = 0; i < c.models.size(); ++i)
    parts += fmt::format("{} {} {:.1f} %, ", role_name(scheduler.models()[i].role), scheduler.models()[i].name,
                         100 * c.models[i] / c.total);
  const double rest = c.total - c.load_models - c.structure;
  spdlog::info("time in the coupled steps ({}): {}structure {:.1f} %, coupling {:.1f} %{}", format_duration(c.total),
               parts, 100 * c.structure / c.total, 100 * rest / c.total,
               c.side_by_side
                   ? fmt::format(" (the load models side by side: {:.1f} % together)", 100 * c.load_models / c.total)
                   : std::string());
}

// " (N taken again with every fuel pass) (M taken again after a refused trial)", each only when
// non-zero, for the run's last line.
std::string steps_taken_again(const Scheduler& scheduler) {
  std::string s;
  if (const long n = scheduler.steps_with_every_pass()) s += fmt::format(" ({} taken again with every fuel pass)", n);
  if (const long n = scheduler.steps_after_refusal()) s += fmt::format(" ({} taken again after a refused trial)", n);
  return s;
}

}  // namespace

// The numbers that describe the scene, "<role>.<name>": every plugin's parameters, and the
// paper's ratio of wave speeds g b / c^2 where the reference scales give it.
std::map<std::string, double> scene_parameters(const Scene& scene) {
  std::map<std::string, double> out;
  for (const auto& p : scene.plugins) {
    std::map<std::string, double> values;
    ScalarCollector sink(values);
    p.object->parameters(sink);
    for (const auto& [name, value] : values) out[std::string(role_name(p.role)) + "." + name] = value;
  }
  const ReferenceScales& r = scene.settings.reference;
  if (std::isfinite(r.semichord) && std::isfinite(r.sound_speed))
    out["reference.gravity_number"] = r.gravity * r.semichord / (r.sound_speed * r.sound_speed);
  out["reference.gravity"] = r.gravity;
  // Where the (first) fuel's centre of mass sits at rest, in body coordinates: `analyze` follows
  // that point of the tank for its acceleration in units of g. With its mass and inertia, the
  // load the same fuel would put on the structure were it rigid follows from the motion alone
  // (toolkit/rigid_fuel_loads.hpp), the reference against which a forced tank's loads are read.
  if (!scene.fuel_at_rest.empty() && scene.fuel_at_rest.front().known()) {
    const MassProperties& f = scene.fuel_at_rest.front();
    out["fuel.rest_centre_x"] = f.x;
    out["fuel.rest_centre_y"] = f.y;
    out["fuel.rest_mass"] = f.mass;
    // Only a stated inertia (a plugin may give mass and centre alone, inertia 0).
    if (f.inertia > 0) out["fuel.rest_inertia"] = f.inertia_about_centre();
  }
  return out;
}

TimeGrid resolve_time_grid(const SimulationSettings& s, const Structure& structure) {
  TimeGrid g;
  const bool needs_period = s.steps_per_period || s.periods;
  double period = 0;
  if (needs_period) {
    try {
      period = structure.reference_period();
    } catch (const NotProvided& e) { throw InputError(s.period_where, s.period_key, e.what()); }
  }
  g.dt = s.dt ? *s.dt : period / double(*s.steps_per_period);
  if (s.steps)
    g.steps = *s.steps;
  else {
    const double end = s.end_time ? *s.end_time : *s.periods * period;
    // Round to the nearest whole step unless that is clearly short of the end time.
    g.steps = std::max(1L, static_cast<long>(std::ceil(end / g.dt - 1e-9)));
  }
  return g;
}

fs::path resolve_output_dir(const RunOptions& options, const SimulationSettings& s) {
  if (options.output_dir) return *options.output_dir;
  if (!s.output_dir.empty()) return s.output_dir;
  return fs::path("output") / s.name;
}

RunSummary run_loaded_scene(const std::unique_ptr<Scene>& scene, const RunOptions& options,
                            std::chrono::steady_clock::time_point wall_start) {
  const SimulationSettings& sim = scene->settings.simulation;
  const TimeGrid grid = resolve_time_grid(sim, *scene->structure());

  RunSummary summary;
  summary.output_dir = resolve_output_dir(options, sim);
  const OutputLock lock(summary.output_dir);  // creates the directory
  add_log_file(summary.output_dir / "run.log", options.restart.has_value());

  Scheduler scheduler(scene->structure(), scene->plugin(Role::structure)->name, scene->load_models(),
                      scene->settings.coupling, *scene->logs.front());
  RunOutputs outputs(*scene, scheduler, summary.output_dir, sim);

  std::optional<long> resume_rows;
  if (options.restart) {
    const io::RestartData data = io::read_restart(*options.restart);
    if (data.case_text != scene->case_file.text)
      spdlog::warn("the case file differs from the one the restart file was written with");
    restore(data, *scene, scheduler, *options.restart);
    resume_rows = data.step + 1;  // rows 0..step
    spdlog::info("continuing from {} at step {}, t = {} s", options.restart->string(), data.step, data.t);
  } else {
    scheduler.initialize();
  }
  scheduler.check_time_step(grid.dt, scene->settings.simulation.step_where, scene->settings.simulation.step_key);
  const auto parameters = scene_parameters(*scene);
  std::string restart_note;
  if (options.restart) {
    restart_note = "step " + std::to_string(scheduler.committed().step) + ": " +
                   fs::absolute(*options.restart).string() + ", sloshwing " + sloshwing_version();
    if (!scene->case_file.overrides.empty())
      restart_note += ", --set " + detail::join(scene->case_file.overrides, ", --set ");
  }
  outputs.start_history(resume_rows, parameters, restart_note);

  std::string roles;
  for (const auto& p : scene->plugins) roles.append(" ").append(role_name(p.role)).append("=").append(p.name);
  spdlog::info("case {}:{}; dt = {} s, {} steps, output in {}", scene->case_file.path.string(), roles, grid.dt,
               grid.steps, summary.output_dir.string());
  std::string groups;
  for (const auto& [name, value] : parameters) groups += fmt::format(" {} = {:.6g};", name, value);
  if (!groups.empty()) spdlog::info("scene:{}", groups);

  const long first = scheduler.committed().step;
  if (!options.restart) {
    outputs.write_step(StepReport{});
    if (sim.vtk_every > 0) outputs.write_output_step();
  }
  Progress progress(first, grid.steps, options.progress);
  long iterations = 0;
  try {
    while (scheduler.committed().step < grid.steps) {
      const StepReport report = scheduler.step(grid.dt);
      const long n = scheduler.committed().step;
      iterations += report.iterations;
      ++summary.steps;
      outputs.write_step(report);
      if (sim.vtk_every > 0 && (n % sim.vtk_every == 0 || n == grid.steps)) outputs.write_output_step();
      if (sim.restart_every > 0 && n % sim.restart_every == 0) outputs.write_restart();
      progress.update(n, scheduler.committed().t, report.iterations);
    }
  } catch (const Unstable& e) {
    progress.finish();
    // Keep the last good state for inspection; the history already holds every completed step.
    const CommittedState& c = scheduler.committed();
    const auto* attributed = dynamic_cast<const RunStopped*>(&e);
    try {
      outputs.mark_stopped(io::StopRecord{attributed ? attributed->by() : "coupling", e.what(), c.t + grid.dt});
    } catch (const std::exception& failed) {
      // The diagnostic of the stop is what the user needs; the history's record of it is a help.
      spdlog::error("the history could not record the stop: {}", failed.what());
    }
    if (sim.vtk_every > 0) outputs.write_output_step();
    // What the steps that did complete cost, as a finished run reports it.
    const double wall = seconds_since(wall_start);
    spdlog::info("stopped: {} steps in {}, {:.2f} coupling iterations per step{}", summary.steps, format_duration(wall),
                 summary.steps ? double(iterations) / double(summary.steps) : 0.0, steps_taken_again(scheduler));
    log_cost(scheduler);
    throw Unstable(
        fmt::format("run stopped at step {} (t = {} s): {}\nthe history up to step {} and the last good "
                    "VTK snapshot are in {}",
                    c.step + 1, c.t, e.what(), c.step, summary.output_dir.string()));
  }
  progress.finish();
  summary.not_converged = scheduler.steps_not_converged();
  summary.mean_iterations = summary.steps ? double(iterations) / double(summary.steps) : 0;
  summary.wall_seconds = seconds_since(wall_start);
  spdlog::info("done: {} steps in {}, {:.2f} coupling iterations per step, {} steps not converged{}; output in {}",
               summary.steps, format_duration(summary.wall_seconds), summary.mean_iterations, summary.not_converged,
               steps_taken_again(scheduler), summary.output_dir.string());
  log_cost(scheduler);
  return summary;
}

RunSummary run_case(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto scene = load_scene(options.scene);
  try {
    return run_loaded_scene(scene, options, wall_start);
  } catch (...) {
    rethrow_from_core();  // while the plugins' libraries are still loaded
  }
}

io::RestartData committed_restart_data(const Scheduler& scheduler) {
  const CommittedState& c = scheduler.committed();
  io::RestartData data;
  data.step = c.step;
  data.t = c.t;
  data.motion = c.motion;
  data.relaxation = c.relaxation;
  data.relaxation_columns = c.relaxation_columns;
  data.fuel_estimates = c.fuel_estimates;
  data.previous_loads = c.previous_loads;
  data.loads = scheduler.total_loads();
  const auto models = scheduler.models();
  for (std::size_t i = 0; i < models.size(); ++i) data.role_loads[role_name(models[i].role)] = c.model_loads[i];
  return data;
}

CommittedState committed_state(const io::RestartData& data, const Scheduler& scheduler) {
  CommittedState state;
  state.step = data.step;
  state.t = data.t;
  state.motion = data.motion;
  state.relaxation = data.relaxation;
  state.relaxation_columns = data.relaxation_columns;
  state.fuel_estimates = data.fuel_estimates;
  state.previous_loads = data.previous_loads;
  for (const auto& m : scheduler.models()) state.model_loads.push_back(data.role_loads.at(role_name(m.role)));
  return state;
}

}  // namespace sloshwing

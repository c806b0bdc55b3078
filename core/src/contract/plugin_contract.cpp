#include "contract/plugin_contract.hpp"

#include "contract/value_comparison.hpp"

#include "coupling/predictor.hpp"
#include "coupling/scheduler.hpp"
#include "io/restart_file.hpp"
#include "plugins/plugin_exceptions.hpp"
#include "run/run.hpp"

#include <sloshwing/errors.hpp>
#include <sloshwing/motion.hpp>
#include <sloshwing/output.hpp>
#include <sloshwing/plugin.hpp>
#include <sloshwing/state.hpp>

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace sloshwing::contract {
namespace {

namespace fs = std::filesystem;

// ---- verdicts --------------------------------------------------------------------------------

struct Verdict {
  Outcome outcome = Outcome::pass;
  std::string detail;
};
using Verdicts = std::vector<Verdict>;  // one per plugin, in the scene's order

Verdict fail(std::string detail) { return {Outcome::fail, std::move(detail)}; }
Verdict note(std::string detail) { return {Outcome::note, std::move(detail)}; }

// A failure of a run as a whole, which no one plugin can be blamed for: every plugin that still
// passes fails with it.
void fail_passing(Verdicts& verdicts, const std::string& detail) {
  for (auto& v : verdicts)
    if (v.outcome == Outcome::pass) v = fail(detail);
}

// ---- runs ------------------------------------------------------------------------------------

// How the checks share out the N steps of a run.
struct Plan {
  long steps = 0;         // N, every run's length
  long trial_step = 0;    // committed steps before the repeated trials: 2 (1 when N is 2), so that
                          // the plugins have a history (BDF2's previous level, lag states, ...)
  long restart_step = 0;  // k = N / 2: the restored run takes the N - k steps after
};

Plan plan_for(long steps) {
  Plan p;
  p.steps = steps;
  p.trial_step = std::min(2L, steps - 1);
  p.restart_step = std::max(1L, steps / 2);
  return p;
}

// One scene stepped by a scheduler. The members go in reverse order: the scheduler first (it holds
// the plugins and the structure's log), then the scene (its plugins before their libraries' logs).
struct Run {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Scheduler> scheduler;
  double dt = 0;
};

// The case's coupling as the contract runs it: the case's own (restart files carry the IQN-ILS
// columns kept from earlier steps, so a restarted coupling iterates as the uninterrupted one).
CouplingSettings contract_coupling(const Scene& scene) { return scene.settings.coupling; }

// What a run does once its plugins hold their state at the start (after initialize, or after
// load_state and resume): refuse a time step a plugin rules out, ask for the scene's parameters.
void finish_start(const Run& run) {
  const SimulationSettings& sim = run.scene->settings.simulation;
  run.scheduler->check_time_step(run.dt, sim.step_where, sim.step_key);
  (void)scene_parameters(*run.scene);
}

// The case's scene loaded afresh and its scheduler built as `sloshwing run` builds them; with
// `initialise`, every plugin initialised at t = 0 too (otherwise the caller restores them).
Run load_run(const SceneOptions& options, bool initialise) {
  Run run;
  run.scene = load_scene(options);
  try {
    const Scene& s = *run.scene;
    run.dt = resolve_time_grid(s.settings.simulation, *s.structure()).dt;
    run.scheduler = std::make_unique<Scheduler>(s.structure(), s.plugin(Role::structure)->name, s.load_models(),
                                                contract_coupling(s), *s.logs.front());
    if (initialise) {
      run.scheduler->initialize();
      finish_start(run);
    }
  } catch (...) {
    rethrow_from_core();  // while the plugins' libraries are still loaded
  }
  return run;
}

void step_to(Run& run, long step) {
  while (run.scheduler->committed().step < step) run.scheduler->step(run.dt);
}

// Where plugin `role` sits in the scene (roles are unique: one table each).
std::size_t plugin_index(const Scene& scene, Role role) {
  for (std::size_t i = 0; i < scene.plugins.size(); ++i)
    if (scene.plugins[i].role == role) return i;
  throw std::logic_error(std::string("the scene has no ") + role_name(role) + " plugin");
}

// Every plugin's values at the run's committed step, in the scene's order; the names of the
// scalars reported as work counts go to `work`, when given.
std::vector<Values> snapshot(const Run& run, std::set<std::string>* work = nullptr) {
  const CommittedState& c = run.scheduler->committed();
  std::vector<Values> out;
  for (const auto& p : run.scene->plugins) {
    Values v = p.role == Role::structure ? motion_values(c.motion) : Values{};
    ValueCollector sink(v, work);
    p.object->scalars(sink);
    out.push_back(std::move(v));
  }
  const auto& models = run.scheduler->models();
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Values loads = load_values(c.model_loads[i]);
    out[plugin_index(*run.scene, models[i].role)].insert(loads.begin(), loads.end());
  }
  return out;
}

// ---- the uninterrupted run -------------------------------------------------------------------

struct PluginName {
  std::string role, name;
};

// The run every other one is compared with: every plugin's values after each step, and at step k
// every plugin's restart state.
struct Reference {
  std::vector<PluginName> plugins;
  double dt = 0;
  std::vector<std::vector<Values>> values;  // [step][plugin], step 0 being the initial state
  io::RestartData restart;                  // at plan.restart_step, of the plugins that gave one
  Verdicts saved;                           // per plugin: its save_state worked, was not provided or threw
  std::vector<std::string> notes;           // what the contract changed in the case's coupling
};

// Every plugin's committed state and the scheduler's, as a restart file holds them (see
// RunOutputs::write_restart in run.cpp). A plugin whose save_state is not provided gets a note, one
// whose save_state throws a failure, and neither has a state in the result.
io::RestartData save_states(const Run& run, Verdicts& verdicts) {
  const Scene& scene = *run.scene;
  const Scheduler& scheduler = *run.scheduler;
  io::RestartData data = committed_restart_data(scheduler);
  data.case_text = scene.case_file.text;
  for (std::size_t i = 0; i < scene.plugins.size(); ++i) {
    const LoadedPlugin& p = scene.plugins[i];
    StateStore state;
    try {
      p.object->save_state(state);
    } catch (const NotProvided&) {
      verdicts[i] = note("not provided");
      continue;
    } catch (const std::exception& e) {
      verdicts[i] = fail(std::string("save_state threw: ") + e.what());
      continue;
    } catch (...) {
      verdicts[i] = fail("save_state threw an exception that is not a std::exception");
      continue;
    }
    data.states[role_name(p.role)] = std::move(state);
    data.plugins[role_name(p.role)] = p.name;
  }
  return data;
}

Reference run_reference(const ContractOptions& options, const Plan& plan) {
  Run run = load_run(options.scene, true);
  try {
    Reference r;
    for (const auto& p : run.scene->plugins) r.plugins.push_back({role_name(p.role), p.name});
    r.dt = run.dt;
    r.saved.assign(r.plugins.size(), Verdict{});
    r.values.push_back(snapshot(run));
    for (long s = 1; s <= plan.steps; ++s) {
      run.scheduler->step(run.dt);
      r.values.push_back(snapshot(run));
      if (s == plan.restart_step) r.restart = save_states(run, r.saved);
    }
    return r;
  } catch (...) { rethrow_from_core(); }
}

// ---- repeated trial --------------------------------------------------------------------------

// The end motion the trials are tried against: the committed motion carried on at its rates and
// accelerations (any motion near the step's would do).
Motion extrapolate(const Motion& c, double dt) { return extrapolate_motion(c, dt, Predictor::quadratic); }

Verdict compare_trials(const Values& first, const Values& second) {
  const std::string d = first_difference(first, second, same_trial, "first trial", "second trial");
  return d.empty() ? Verdict{} : fail("advance twice from the same committed state with the same input differs: " + d);
}

// Each load model's advance twice with one Step, then the structure's twice under the sum of their
// loads, all from the run's committed state; nothing is committed.
Verdicts repeat_trials(const Run& run) {
  const Scene& scene = *run.scene;
  const Scheduler& scheduler = *run.scheduler;
  const CommittedState& c = scheduler.committed();
  const double dt = run.dt;
  const Motion guess = extrapolate(c.motion, dt);
  Verdicts verdicts(scene.plugins.size());
  Loads total;
  for (const auto& m : scheduler.models()) {
    const std::size_t i = plugin_index(scene, m.role);
    const Step step{c.t, dt, c.motion, guess, m.subcycled() ? scheduler.fuel_substeps(dt) : 1};
    try {
      const Loads first = m.model->advance(step);
      const Loads second = m.model->advance(step);
      verdicts[i] = m.model->warm_retrials()
                        ? note(
                              "not checked bit for bit: the plugin declares warm_retrials() (a retrial starts from its "
                              "last trial, so its loads agree to its own tolerance)")
                        : compare_trials(load_values(first), load_values(second));
      total += first;
    } catch (const std::exception& e) { verdicts[i] = fail(std::string("advance threw: ") + e.what()); }
  }
  const std::size_t s = plugin_index(scene, Role::structure);
  try {
    const Motion first = scene.structure()->advance(c.t, dt, total);
    const Motion second = scene.structure()->advance(c.t, dt, total);
    verdicts[s] = compare_trials(motion_values(first), motion_values(second));
  } catch (const std::exception& e) { verdicts[s] = fail(std::string("advance threw: ") + e.what()); }
  return verdicts;
}

Verdicts check_repeated_trials(const ContractOptions& options, const Plan& plan, const Reference& reference) {
  Run run = load_run(options.scene, true);
  try {
    step_to(run, plan.trial_step);
    Verdicts verdicts = repeat_trials(run);
    // Then on as usual. The trials were never committed, so the committed run must be the
    // uninterrupted one: nothing a trial does before commit() may leak into the next (plugin.hpp).
    try {
      step_to(run, plan.steps);
    } catch (const std::exception& e) {
      fail_passing(verdicts, "after the repeated trials the run failed at step " +
                                 std::to_string(run.scheduler->committed().step + 1) + ": " + e.what());
      return verdicts;
    }
    // The work counts of the step (ScalarSink::add_work) include the trials' work by design.
    std::set<std::string> work;
    const auto now = snapshot(run, &work);
    const auto& then = reference.values[static_cast<std::size_t>(plan.steps)];
    // A load model that starts its retrials warm carries the extra trials into the run after them,
    // so that run agrees with the uninterrupted one only to that model's tolerance, for every plugin.
    std::string warm;
    for (const auto& m : run.scheduler->models())
      if (m.model->warm_retrials()) warm = m.who();
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (verdicts[i].outcome != Outcome::pass) continue;
      if (!warm.empty()) {
        verdicts[i] = note("trace of the trials not checked: " + warm + " declares warm_retrials()");
        continue;
      }
      const std::string d = first_difference(without(then[i], work), without(now[i], work), same_run, "uninterrupted",
                                             "after the trials");
      if (!d.empty())
        verdicts[i] = fail("the uncommitted trials after step " + std::to_string(plan.trial_step) +
                           " left a trace: at step " + std::to_string(plan.steps) + " " + d);
    }
    return verdicts;
  } catch (...) { rethrow_from_core(); }
}

// ---- restart ---------------------------------------------------------------------------------

// The states through a restart file and back, as `sloshwing run` writes and `run --restart` reads
// them: a state the file cannot hold (an array named with a '/') fails here as it would there.
io::RestartData through_restart_file(const io::RestartData& data) {
  const fs::path file = fs::temp_directory_path() / ("sloshwing-contract-" + std::to_string(::getpid()) + ".h5");
  struct Cleanup {  // the file goes however this ends
    fs::path written;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove(written, ignored);
    }
  } cleanup{file};
  io::write_restart(file, data);
  return io::read_restart(file);
}

// Every plugin's state from `data` into the fresh run's plugins, as `run --restart` restores them;
// false when a plugin refused its state (its verdict says how).
bool load_states(Run& run, const io::RestartData& data, Verdicts& verdicts) {
  bool loaded = true;
  for (std::size_t i = 0; i < run.scene->plugins.size(); ++i) {
    const LoadedPlugin& p = run.scene->plugins[i];
    try {
      p.object->load_state(data.states.at(role_name(p.role)));
    } catch (const NotProvided& e) {
      verdicts[i] = fail(std::string("save_state is provided but load_state is not (") + e.what() +
                         "); a case with restart files needs both");
      loaded = false;
    } catch (const std::exception& e) {
      verdicts[i] = fail(std::string("load_state refused the state its save_state wrote: ") + e.what());
      loaded = false;
    }
  }
  return loaded;
}

// The scheduler's committed state from the restart data, as run.cpp's restore() builds it.
void resume(Run& run, const io::RestartData& data) {
  run.scheduler->resume(committed_state(data, *run.scheduler));
  finish_start(run);
}

// The restored run's steps k+1..N against the uninterrupted run's.
void compare_restored_steps(Run& run, const Plan& plan, const Reference& reference, Verdicts& verdicts) {
  for (long s = plan.restart_step + 1; s <= plan.steps; ++s) {
    try {
      run.scheduler->step(run.dt);
    } catch (const std::exception& e) {
      fail_passing(verdicts, "the restored run failed at step " + std::to_string(s) + ": " + e.what());
      return;
    }
    const auto now = snapshot(run);
    const auto& then = reference.values[static_cast<std::size_t>(s)];
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (verdicts[i].outcome != Outcome::pass) continue;
      const std::string d = first_difference(then[i], now[i], same_run, "uninterrupted", "restored");
      if (!d.empty())
        verdicts[i] = fail("at step " + std::to_string(s) + " after a restart from step " +
                           std::to_string(plan.restart_step) + ", " + d);
    }
  }
}

// Why the scene cannot restart when a plugin gave no state, or empty when every plugin gave one.
std::string missing_state(const Reference& reference) {
  for (std::size_t i = 0; i < reference.saved.size(); ++i) {
    const PluginName& p = reference.plugins[i];
    const std::string who = p.role + " plugin '" + p.name + "'";
    if (reference.saved[i].outcome == Outcome::note) return who + " gives no restart state";
    if (reference.saved[i].outcome == Outcome::fail) return "the save_state of " + who + " failed";
  }
  return {};
}

Verdicts check_restart(const ContractOptions& options, const Plan& plan, const Reference& reference) {
  Verdicts verdicts = reference.saved;
  // A scene restarts whole or not at all: with one plugin's state missing, the others' cannot be tried.
  if (const std::string missing = missing_state(reference); !missing.empty()) {
    for (auto& v : verdicts)
      if (v.outcome == Outcome::pass) v = note("not checked: " + missing);
    return verdicts;
  }
  io::RestartData data;
  try {
    data = through_restart_file(reference.restart);
  } catch (const std::exception& e) {
    fail_passing(verdicts, std::string("the states do not go through a restart file: ") + e.what());
    return verdicts;
  }
  Run run = load_run(options.scene, false);
  try {
    if (!load_states(run, data, verdicts)) {
      for (auto& v : verdicts)
        if (v.outcome == Outcome::pass) v = note("not checked: another plugin refused its state");
      return verdicts;
    }
    try {
      resume(run, data);
    } catch (const std::exception& e) {
      fail_passing(verdicts, std::string("the restored run could not resume: ") + e.what());
      return verdicts;
    }
    compare_restored_steps(run, plan, reference, verdicts);
    return verdicts;
  } catch (...) { rethrow_from_core(); }
}

// ---- thread count ----------------------------------------------------------------------------

// The process's OpenMP thread count again when the thread check ends, however it ends.
class ThreadCountGuard {
 public:
  ThreadCountGuard() : previous_(omp_get_max_threads()) {}
  ~ThreadCountGuard() { omp_set_num_threads(previous_); }
  ThreadCountGuard(const ThreadCountGuard&) = delete;
  ThreadCountGuard& operator=(const ThreadCountGuard&) = delete;

 private:
  int previous_;
};

// Every plugin's values after N steps of a run on `threads` OpenMP threads.
std::vector<Values> run_on_threads(const ContractOptions& options, const Plan& plan, int threads) {
  // Before the scene loads: a plugin may size per-thread buffers when it is configured. The plugins
  // share the process's OpenMP runtime, so this sets their parallel regions' thread count too.
  omp_set_num_threads(threads);
  Run run = load_run(options.scene, true);
  try {
    step_to(run, plan.steps);
    return snapshot(run);
  } catch (...) { rethrow_from_core(); }
}

// A run on `threads` threads, or nothing with every passing verdict failed by what stopped it. The
// exception here is the core's copy (rethrow_from_core), so it may outlive the run's plugins.
std::optional<std::vector<Values>> values_on_threads(const ContractOptions& options, const Plan& plan, int threads,
                                                     Verdicts& verdicts) {
  try {
    return run_on_threads(options, plan, threads);
  } catch (const std::exception& e) {
    fail_passing(verdicts, "the run on " + std::to_string(threads) + (threads == 1 ? " thread" : " threads") +
                               " failed: " + e.what());
    return std::nullopt;
  }
}

// omp_set_num_threads(2) works on any machine (two threads share one core if need be), so the check
// always runs.
Verdicts check_thread_count(const ContractOptions& options, const Plan& plan, std::size_t plugins) {
  const ThreadCountGuard restore;
  Verdicts verdicts(plugins);
  const auto one = values_on_threads(options, plan, 1, verdicts);
  if (!one) return verdicts;
  const auto two = values_on_threads(options, plan, 2, verdicts);
  if (!two) return verdicts;
  for (std::size_t i = 0; i < plugins; ++i) {
    const std::string d = first_difference((*one)[i], (*two)[i], other_threads, "1 thread", "2 threads");
    if (!d.empty()) verdicts[i] = fail("after " + std::to_string(plan.steps) + " steps " + d);
  }
  return verdicts;
}

// ---- the report ------------------------------------------------------------------------------

void add_check(ContractReport& report, const std::string& check, const Verdicts& verdicts) {
  for (std::size_t i = 0; i < verdicts.size(); ++i)
    report.plugins[i].checks.push_back({check, verdicts[i].outcome, verdicts[i].detail});
}

std::string outcome_text(const CheckResult& c) {
  switch (c.outcome) {
    case Outcome::pass: return "pass";
    case Outcome::note: return c.detail;
    case Outcome::fail: return "FAIL: " + c.detail;
  }
  return c.detail;
}

}  // namespace

bool ContractReport::passed() const {
  for (const auto& p : plugins)
    for (const auto& c : p.checks)
      if (c.outcome == Outcome::fail) return false;
  return true;
}

ContractReport check_plugin_contract(const ContractOptions& options) {
  if (options.steps < 2)
    throw InputError(SourceLocation{"--steps " + std::to_string(options.steps), 0}, "",
                     "the contract needs at least 2 steps (one before the restart, one after)");
  const Plan plan = plan_for(options.steps);
  const Reference reference = run_reference(options, plan);

  ContractReport report;
  report.case_path = options.scene.case_path.string();
  report.dt = reference.dt;
  report.steps = plan.steps;
  report.trial_step = plan.trial_step;
  report.restart_step = plan.restart_step;
  report.notes = reference.notes;
  for (const auto& p : reference.plugins) report.plugins.push_back({p.role, p.name, {}});
  add_check(report, "repeated trial", check_repeated_trials(options, plan, reference));
  add_check(report, "restart", check_restart(options, plan, reference));
  add_check(report, "thread count", check_thread_count(options, plan, reference.plugins.size()));
  return report;
}

void print_report(const ContractReport& report) {
  std::printf(
      "contract of %s: runs of %ld steps of %g s; repeated trials after step %ld, restart from step %ld, "
      "1 thread against 2\n",
      report.case_path.c_str(), report.steps, report.dt, report.trial_step, report.restart_step);
  for (const auto& n : report.notes) std::printf("  note: %s\n", n.c_str());
  std::size_t checks = 0, failed = 0, notes = 0;
  for (const auto& p : report.plugins) {
    for (const auto& c : p.checks) {
      ++checks;
      failed += c.outcome == Outcome::fail ? 1 : 0;
      notes += c.outcome == Outcome::note ? 1 : 0;
      std::printf("  %-13s %-20s %-16s %s\n", p.role.c_str(), p.name.c_str(), (c.check + ":").c_str(),
                  outcome_text(c).c_str());
    }
  }
  if (failed == 0)
    std::printf("contract: pass (%zu checks, %zu of them notes)\n", checks, notes);
  else
    std::printf("contract: FAIL (%zu of %zu checks failed)\n", failed, checks);
  std::fflush(stdout);
}

}  // namespace sloshwing::contract

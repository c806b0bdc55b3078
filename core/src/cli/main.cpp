// sloshwing's command line: run, check, contract, plugins, flutter, analyze, sweep and boundary. Exit codes:
//   0  success
//   1  internal error
//   2  bad input (case file, command line, plugin)
//   3  the run went unstable
//   4  `contract`: a plugin failed a check of the plugin contract
#include "cli/analysis_commands.hpp"
#include "cli/plugin_keys_command.hpp"
#include "contract/plugin_contract.hpp"
#include "coupling/scheduler.hpp"
#include "flutter/flutter_command.hpp"
#include "plugins/plugin_exceptions.hpp"
#include "plugins/plugin_loader.hpp"
#include "run/progress.hpp"
#include "run/run.hpp"
#include "run/version.hpp"
#include "run/wait_policy.hpp"
#include "run/wall_clock.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <sys/resource.h>
#include <iostream>

namespace {

using namespace sloshwing;

enum Exit { ok = 0, internal = 1, bad_input = 2, unstable = 3, contract_failed = 4 };

struct CommonOptions {
  bool verbose = false, quiet = false;
  std::vector<std::string> overrides;
  std::vector<std::string> plugin_path;
  double memory_limit_gb = 0;
};

void add_common(CLI::App& cmd, CommonOptions& o, bool with_overrides) {
  cmd.add_flag("-v,--verbose", o.verbose, "log every coupling iteration");
  cmd.add_flag("-q,--quiet", o.quiet, "log warnings and errors only");
  // One value per occurrence, so that `--set a.b=1 case.toml` does not take the case as a value.
  cmd.add_option("--plugin-path", o.plugin_path, "directory searched for plugins before all others (repeatable)")
      ->expected(1)
      ->take_all();
  if (with_overrides) {
    cmd.add_option("--set", o.overrides, "override a case value: table.key=value in TOML syntax (repeatable)")
        ->expected(1)
        ->take_all();
    // Handed to the plugins in their Context (toolkit/memory_limit.hpp).
    cmd.add_option(
           "--memory-limit", o.memory_limit_gb,
           "memory the plugins may plan to take [GB] (default: [simulation] memory_limit_gb, else the machine's)")
        ->check(CLI::PositiveNumber);
  }
}

SceneOptions scene_options(const std::string& case_path, const CommonOptions& o) {
  SceneOptions s;
  s.case_path = case_path;
  s.overrides = o.overrides;
  for (const auto& p : o.plugin_path) s.plugin_path.push_back(std::filesystem::absolute(p));
  s.memory_limit_gb = o.memory_limit_gb;
  return s;
}

int list_plugins(const CommonOptions& o) {
  std::vector<std::filesystem::path> first;
  for (const auto& p : o.plugin_path) first.push_back(std::filesystem::absolute(p));
  PluginLoader loader(PluginLoader::standard_search_path(first));
  const auto found = loader.discover();
  std::printf("%-22s %-13s %-9s %s\n", "name", "role", "version", "path");
  for (const auto& p : found) {
    if (p.problem.empty())
      std::printf("%-22s %-13s %-9s %s\n", p.name.c_str(), role_name(p.role), p.version.c_str(), p.path.c_str());
    else
      std::printf("%-22s %-13s %-9s %s  (unusable: %s)\n", p.name.c_str(), "-", "-", p.path.c_str(), p.problem.c_str());
  }
  std::printf("\nsearch path:\n");
  for (const auto& d : loader.search_path()) std::printf("  %s\n", d.c_str());
  return found.empty() ? bad_input : ok;
}

int list_keys(const CommonOptions& o, const std::string& name, bool markdown) {
  std::vector<std::filesystem::path> first;
  for (const auto& p : o.plugin_path) first.push_back(std::filesystem::absolute(p));
  return cli::print_plugin_keys(PluginLoader(PluginLoader::standard_search_path(first)), name, markdown);
}

// `check --trial-steps N`: N coupled steps after initialisation, timed, and the whole run's wall
// time extrapolated from them. Only the plugins know their cost, and it depends on the machine,
// the threads and the coupling iterations, so it is measured rather than modelled.
void print_trial_steps(Scheduler& scheduler, const TimeGrid& grid, long trial_steps, double initialisation) {
  const long n = std::min(trial_steps, grid.steps);
  if (n < 1) return;  // a case of no steps has no run time to estimate
  const auto start = std::chrono::steady_clock::now();
  long iterations = 0, fuel_passes = 0;
  for (long k = 0; k < n; ++k) {
    const StepReport r = scheduler.step(grid.dt);
    iterations += r.iterations;
    fuel_passes += r.fuel_passes;
  }
  const double each = seconds_since(start) / double(n);
  std::printf("  %ld trial steps: %.3g s each, %.2f coupling iterations per step", n, each,
              double(iterations) / double(n));
  if (fuel_passes > 0) std::printf(", %.2f fuel passes per step", double(fuel_passes) / double(n));
  std::printf("\n");
  std::printf(
      "  rough run time %s (initialisation %s and %ld steps at that rate; the coupling iterations per step "
      "change as the motion grows, outputs not counted)\n",
      format_duration(initialisation + each * double(grid.steps)).c_str(), format_duration(initialisation).c_str(),
      grid.steps);
}

int check_case(const std::string& case_path, const CommonOptions& o, long trial_steps) {
  const auto load_start = std::chrono::steady_clock::now();
  auto scene = load_scene(scene_options(case_path, o));
  try {
    const TimeGrid grid = resolve_time_grid(scene->settings.simulation, *scene->structure());
    // Initialising the plugins is cheap next to a run and is where a step that cannot be stable
    // is found, so `check` refuses the same cases `run` would.
    Scheduler scheduler(scene->structure(), scene->plugin(Role::structure)->name, scene->load_models(),
                        scene->settings.coupling, *scene->logs.front());
    scheduler.initialize();
    scheduler.check_time_step(grid.dt, scene->settings.simulation.step_where, scene->settings.simulation.step_key);
    std::printf("%s: valid\n", case_path.c_str());
    for (const auto& p : scene->plugins)
      std::printf("  %-13s %s %s (%s)\n", role_name(p.role), p.name.c_str(), p.info.version.c_str(),
                  p.info.path.c_str());
    std::printf("  time step %g s, %ld steps\n", grid.dt, grid.steps);
    for (const auto& p : scene->plugins)
      if (p.role == Role::fuel) std::printf("  fuel substeps per step %d\n", scheduler.fuel_substeps(grid.dt));
    // What the scene holds (particles, cells, ...) and what loading and initialising it took: the
    // memory a run starts from; its outputs and histories grow from there.
    std::string sizes;
    for (const auto& [name, value] : scene_parameters(*scene)) sizes += fmt::format(" {} = {:.6g};", name, value);
    if (!sizes.empty()) std::printf("  scene:%s\n", sizes.c_str());
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("  peak memory after initialisation %.1f MiB\n", double(usage.ru_maxrss) / 1024.0);
    const double initialisation = seconds_since(load_start);
    if (trial_steps > 0)
      print_trial_steps(scheduler, grid, trial_steps, initialisation);
    else
      std::printf("  initialisation %s; --trial-steps N times N coupled steps for a rough run time\n",
                  format_duration(initialisation).c_str());
    return ok;
  } catch (...) {
    rethrow_from_core();  // while the plugins' libraries are still loaded
  }
}

// `contract`: the case's scene run several times to check every plugin against the contract of
// sloshwing/plugin.hpp (contract/plugin_contract.hpp); a failed check is exit 4, so that a test can
// tell it from a case that cannot be loaded (2) or a run that goes unstable (3).
int check_contract(const std::string& case_path, const CommonOptions& o, long steps) {
  contract::ContractOptions options;
  options.scene = scene_options(case_path, o);
  options.steps = steps;
  const contract::ContractReport report = contract::check_plugin_contract(options);
  contract::print_report(report);
  return report.passed() ? ok : contract_failed;
}

}  // namespace

int main(int argc, char** argv) {
  // Before anything else: it may start the process again (run/wait_policy.hpp).
  if (argc > 1 && std::string(argv[1]) == "run") choose_wait_policy(argv);
  CLI::App app{"sloshwing: strongly coupled fuel slosh, structure and aerodynamics of a wing section"};
  app.set_version_flag("--version", sloshwing_version());
  app.require_subcommand(1);

  CommonOptions common;
  std::string case_path, out_dir, restart;
  bool no_progress = false;

  auto* run = app.add_subcommand("run", "run a case file");
  run->add_option("CASE", case_path, "case file (TOML)")->required();
  run->add_option("--out", out_dir, "output directory (default: [simulation] output_dir, else output/<case name>)");
  run->add_option("--restart", restart, "continue from this restart file");
  run->add_flag("--no-progress", no_progress, "no progress bar or progress lines");
  add_common(*run, common, true);

  long trial_steps = 0;
  auto* check =
      app.add_subcommand("check", "validate a case file and load its plugins; run nothing (unless --trial-steps)");
  check->add_option("CASE", case_path, "case file (TOML)")->required();
  check->add_option("--trial-steps", trial_steps, "run and time this many coupled steps, for a rough run time")
      ->check(CLI::PositiveNumber);
  add_common(*check, common, true);

  long contract_steps = 6;
  auto* contract_command = app.add_subcommand(
      "contract",
      "check every plugin of a case against the plugin contract: repeated trials, restart, 1 and 2 threads "
      "(exit 4 when a check fails)");
  contract_command->add_option("CASE", case_path, "case file (TOML) whose scene uses the plugins to check")->required();
  contract_command->add_option("--steps", contract_steps, "coupled steps of each run (default 6)")
      ->check(CLI::Range(2L, 1000000L));
  add_common(*contract_command, common, true);

  auto* plugins = app.add_subcommand("plugins", "list the plugins found on the search path, or one plugin's keys");
  add_common(*plugins, common, false);
  std::string keys_of;
  bool keys_markdown = false;
  plugins
      ->add_option("--keys", keys_of, "print the keys plugin NAME declares: name, type, default, range, unit, meaning")
      ->type_name("NAME");
  plugins->add_flag("--markdown", keys_markdown, "with --keys: as the Markdown table of docs/case-files.md");

  flutter::FlutterOptions flutter_options;
  auto* flutter =
      app.add_subcommand("flutter", "p-k flutter speed of a linear pitch-plunge section on Theodorsen's function");
  flutter->add_option("CASE", flutter_options.case_path,
                      "case file: its structure plugin (one that states a linear section, such as pitch_plunge) and "
                      "[reference] give the section");
  flutter->add_option("--mass-ratio", flutter_options.mass_ratio, "mu (overrides the case's)");
  flutter->add_option("--xa", flutter_options.static_imbalance, "x_alpha (overrides the case's)");
  flutter->add_option("--ra2", flutter_options.radius_of_gyration_sq, "r_alpha^2 (overrides the case's)");
  flutter->add_option("--sigma", flutter_options.frequency_ratio, "w_h/w_alpha (overrides the case's)");
  flutter->add_option("--a", flutter_options.elastic_axis,
                      "elastic axis, semichords aft of mid-chord (overrides the case's)");
  flutter->add_option("--mach", flutter_options.mach, "Mach number (overrides [reference] mach)");
  flutter->add_option("--v-min", flutter_options.v_min, "lowest speed index V = U/(b w_alpha) (default 0)");
  flutter->add_option("--v-max", flutter_options.v_max, "highest speed index V (default 3 sqrt(mu))");
  flutter->add_option("--points", flutter_options.points, "speeds in the sweep (default 201)");
  flutter
      ->add_option("--theodorsen", flutter_options.theodorsen,
                   "Theodorsen's function: exact or jones (R.T. Jones's approximation)")
      ->check(CLI::IsMember({"exact", "jones"}));
  flutter
      ->add_option("--compressibility", flutter_options.compressibility,
                   "none or prandtl_glauert (default when Mach > 0)")
      ->check(CLI::IsMember({"none", "prandtl_glauert"}));
  flutter->add_option("--csv", flutter_options.csv, "CSV of the sweep (default: flutter.csv in the output directory)");
  flutter->add_option("--out", flutter_options.out_dir,
                      "output directory (default output/<case name>, or output/flutter)");
  flutter->add_flag("--plot", flutter_options.plot, "plot damping and frequency against V with viz/plot_flutter.py");
  flutter
      ->add_option("--set", flutter_options.overrides,
                   "override a case value: table.key=value in TOML syntax (repeatable)")
      ->expected(1)
      ->take_all();
  flutter->add_flag("-q,--quiet", common.quiet, "log warnings and errors only");
  flutter
      ->add_option("--plugin-path", flutter_options.plugin_path,
                   "directory searched for plugins before all others (repeatable)")
      ->expected(1)
      ->take_all();

  cli::AnalysisCommands analysis_commands(app, common.quiet, common.verbose);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ok : bad_input;
  }

  setup_console_logging(common.quiet ? Verbosity::quiet : common.verbose ? Verbosity::verbose : Verbosity::normal);
  if (const std::string note = wait_policy_note(); !note.empty()) spdlog::info("{}", note);
  try {
    if (plugins->parsed()) return keys_of.empty() ? list_plugins(common) : list_keys(common, keys_of, keys_markdown);
    if (check->parsed()) return check_case(case_path, common, trial_steps);
    if (contract_command->parsed()) return check_contract(case_path, common, contract_steps);
    if (flutter->parsed()) {
      flutter::run_flutter(flutter_options);
      return ok;
    }
    if (const auto code = analysis_commands.run_if_parsed(&argc, &argv)) return *code;
    RunOptions options;
    options.scene = scene_options(case_path, common);
    if (!out_dir.empty()) options.output_dir = out_dir;
    if (!restart.empty()) options.restart = restart;
    options.progress = !no_progress && !common.quiet;
    run_case(options);
    return ok;
  } catch (const InputError& e) {
    spdlog::error("{}", e.what());
    return bad_input;
  } catch (const PluginError& e) {
    spdlog::error("{}", e.what());
    return bad_input;
  } catch (const Unstable& e) {
    spdlog::error("unstable: {}", e.what());
    return unstable;
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return internal;
  }
}

#pragma once
// `sloshwing contract`: every plugin of a case checked against the contract of sloshwing/plugin.hpp,
// by running the case's scene for a few coupled steps several times, each run in a scene loaded
// afresh and stepped by the scheduler as `sloshwing run` steps it:
//   repeated trial  advance() called twice from the same committed state with the same input gives
//                   the same loads (a load model) or motion (the structure), and trials that are not
//                   committed leave no trace: the run then goes on exactly as one without them;
//   restart         save_state() at step k, through a restart file, load_state() into a fresh scene
//                   and the scheduler resumed: the next steps give what the uninterrupted run gave;
//   thread count    the same run on 1 and on 2 OpenMP threads ends in the same state.
// What is compared per plugin: its history scalars (Plugin::scalars) and what it hands the coupling
// (the structure its committed motion, a load model its committed loads).
// A plugin author runs it on a small case that uses the plugin (sloshwing_add_plugin_test in
// SloshwingPlugin.cmake makes it a CTest test).
#include "run/scene.hpp"

#include <string>
#include <vector>

namespace sloshwing::contract {

struct ContractOptions {
  SceneOptions scene;
  long steps = 6;  // coupled steps of each run (at least 2)
};

enum class Outcome { pass, note, fail };

struct CheckResult {
  std::string check;  // "repeated trial", "restart", "thread count"
  Outcome outcome = Outcome::pass;
  std::string detail;  // why it failed, or the note ("not provided"); empty when it passed
};

struct PluginResults {
  std::string role, name;
  std::vector<CheckResult> checks;
};

struct ContractReport {
  std::string case_path;
  double dt = 0;
  long steps = 0;                      // of each run
  long trial_step = 0;                 // committed steps before the repeated trials
  long restart_step = 0;               // the step whose state the restart check saves
  std::vector<std::string> notes;      // what the contract changed in the case's coupling, and why
  std::vector<PluginResults> plugins;  // in the scene's order, structure first

  // No check failed (notes do not count).
  bool passed() const;
};

// Runs the checks. Throws InputError or PluginError when the case or a plugin cannot be loaded (bad
// input, as for `run`), and Unstable when the uninterrupted run itself goes unstable; what goes
// wrong in the other runs is a failed check.
ContractReport check_plugin_contract(const ContractOptions& options);

// One line per plugin and check ("pass", "FAIL: ..." or the note), then a summary line, on stdout.
void print_report(const ContractReport& report);

}  // namespace sloshwing::contract

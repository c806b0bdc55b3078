#pragma once
// The core's own tables of a case file: [simulation], [coupling], [reference], and which plugin
// each role table names. Read once, validated, every unknown key refused.
#include "case/case_file.hpp"

#include <sloshwing/context.hpp>
#include <sloshwing/plugin.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing {

// How long a run is and how often it writes. Times are either seconds or, with steps_per_period
// and periods, counted in the structure's reference period (the pitch period of a wing section).
struct SimulationSettings {
  std::optional<double> dt;  // [s]
  std::optional<std::int64_t> steps_per_period;
  std::optional<double> end_time;  // [s]
  std::optional<double> periods;
  std::optional<std::int64_t> steps;
  std::filesystem::path output_dir;  // empty: output/<case name>
  std::int64_t vtk_every = 10;       // steps between VTK snapshots; 0 = none
  std::int64_t restart_every = 0;    // steps between restart files; 0 = none
  std::string name;                  // the run's name (default: case file stem)
  // What the plugins may plan to allocate [GB]; 0: the machine's memory (toolkit/memory_limit.hpp).
  // --memory-limit on the command line takes precedence.
  double memory_limit_gb = 0;
  // Where steps_per_period or periods was given, for the error when the structure has no period.
  SourceLocation period_where;
  std::string period_key;
  SourceLocation step_where;  // the key that sets the time step (dt or steps_per_period)
  std::string step_key;
};

enum class RelaxationKind { none, constant, aitken, iqn_ils };
enum class Predictor { constant, linear, quadratic, structure };
// What the convergence measure compares besides the motion: each load model's own quantities
// (the paper's measure: the SPH densities), or its loads (the interface alone, which is what the
// structure sees; a model's internal state may still be moving where its loads have settled), or
// nothing (motion: the step's fixed point alone, the structure's answer against the guess the
// loads were computed at; a load whose change moves the structure by less than the tolerance
// does not hold the step).
enum class ConvergenceMeasureKind { paper, interface, motion };
// What the tolerance is a fraction of (coupling/convergence.hpp): each quantity's change over the
// step (from the committed state to the first iteration's answer), or its change in the step's
// first iteration (from the first guess), which a good predictor makes small.
enum class ToleranceScale { step, first_iteration };
// What a fuel's load is in the coupling iterations after a step's first (coupling/fuel_between_passes.hpp):
// its solver's pass every time, or held from its last pass and moved by the rigid fuel's change,
// with a pass again to confirm once the iterations converge.
enum class FuelInIterations { full, rigid_inertia };

struct CouplingSettings {
  std::int64_t max_iterations = 50;
  double tolerance = 1e-3;  // change relative to the quantity's change over the step (the paper's 1e-3)
  ToleranceScale tolerance_scale = ToleranceScale::step;
  double absolute_tolerance = 1e-12;  // a change below this counts as converged (no-motion steps)
  RelaxationKind relaxation = RelaxationKind::aitken;
  double relaxation_factor = 0.5;  // the constant factor, or Aitken's first factor in a step
  // Aitken: start each step after the first from the factor the previous step ended with (limited
  // to (0, 1]) instead of relaxation_factor. The coupling changes little from one step to the
  // next, so the last factor is already near the best one and one iteration per step is saved.
  bool aitken_carry_over = true;
  // Aitken's and IQN-ILS's dot products over residuals scaled per group by the step's first ones.
  bool group_scaling = true;
  std::int64_t iqn_reuse_steps = 0;  // IQN-ILS: earlier steps whose columns are kept
  // Advance the aerodynamics and the fuel at the same time, each on its own thread (they see the
  // same motion guess and nothing of each other within an iteration), instead of in turn.
  bool load_models_side_by_side = false;
  std::optional<std::int64_t> fuel_substeps;  // empty: automatic from the fuel plugin's stable_dt
  double fuel_dt_safety = 0.9;                // automatic substeps keep dt_sub <= safety * stable_dt
  bool fail_on_max_iterations = false;
  Predictor predictor = Predictor::quadratic;  // coupling/predictor.hpp says which to choose
  ConvergenceMeasureKind measure = ConvergenceMeasureKind::paper;
  FuelInIterations fuel_in_iterations = FuelInIterations::full;
  SourceLocation fuel_in_iterations_where;  // the key's line, for a fuel that cannot do without passes
};

struct RoleSelection {
  Role role;
  std::string plugin;   // the plugin's name
  const Params* table;  // the whole role table (the plugin sees it minus "plugin")
};

struct RunSettings {
  SimulationSettings simulation;
  CouplingSettings coupling;
  ReferenceScales reference;
  std::vector<RoleSelection> roles;                // structure first, then aerodynamics, then fuel
  std::vector<std::filesystem::path> plugin_path;  // from the case, made absolute
};

// Reads and validates the core's tables. Throws InputError naming file, line and key.
RunSettings read_run_settings(const CaseFile& case_file);

// The parts of it, for tools that need no [simulation] (`sloshwing flutter`): the [reference]
// table (or the defaults when `table` is null), the role tables in the scene's order (a structure
// is required), and the case's plugin_path made absolute.
ReferenceScales read_reference(const Params* table, const CaseFile& case_file);
std::vector<RoleSelection> read_roles(const CaseFile& case_file);
std::vector<std::filesystem::path> read_plugin_path(const CaseFile& case_file);

}  // namespace sloshwing

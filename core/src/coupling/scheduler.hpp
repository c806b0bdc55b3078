#pragma once
// The strongly coupled time step. Per step: predict the end motion from the committed one, then
// iterate — advance every load model (the fuel subcycled, with the body's motion interpolated
// linearly in time) under the current guess, sum their loads, advance the structure under them,
// measure the change, relax — until the change has converged; then commit every plugin.
#include "case/run_settings.hpp"
#include "coupling/convergence.hpp"
#include "coupling/fuel_between_passes.hpp"
#include "coupling/relaxation.hpp"

#include <sloshwing/plugin.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing {

struct CoupledLoadModel {
  Role role;         // aerodynamics or fuel
  std::string name;  // the plugin's name
  std::shared_ptr<LoadModel> model;
  // A fuel's fuel at rest (Fuel::mass_at_rest; NaN mass when not reported) and gravity, for its
  // load between passes ([coupling] fuel_in_iterations = "rigid_inertia").
  MassProperties at_rest{NAN, 0, 0, 0, 0};
  double gravity = 0;
  // A Fuel takes substeps ([coupling] fuel_substeps or from its stable_dt); other load models one.
  bool subcycled() const { return role == Role::fuel; }
  // "fuel plugin 'fuel_sph'", for messages.
  std::string who() const { return std::string(role_name(role)) + " plugin '" + name + "'"; }
};

struct StepReport {
  int iterations = 0;
  double residual = 0;
  bool converged = true;
  int fuel_substeps = 1;
  int fuel_passes = 0;  // advance calls of the fuel (the first fuel's) in this step
  // The iterations on a fuel's estimate reached their cap and the step was taken again with every
  // fuel pass (fuel_in_iterations = "rigid_inertia").
  bool every_pass = false;
  // A plugin refused a trial of the step, and the step was taken again from its first guess.
  bool after_refusal = false;
};

// Wall time spent in each part of the coupled steps so far [s].
struct CostBreakdown {
  std::vector<double> models;  // in each load model's advance, in the order of models()
  double load_models = 0;      // the load models' phase of the iterations (less than their sum when side by side)
  double structure = 0;        // in the structure's advance
  double total = 0;            // in step() altogether (prediction, relaxation, commits included)
  bool side_by_side = false;   // the load models advanced at once, one thread each
};

// What the scheduler commits; also what a restart file restores.
struct CommittedState {
  long step = 0;
  double t = 0;
  Motion motion;
  std::vector<Loads> model_loads;  // one per load model, in order
  std::vector<std::vector<double>> model_quantities;
  double relaxation = 0;                   // Aitken factor the next step starts from (0: the case's)
  std::vector<double> relaxation_columns;  // IQN-ILS columns kept for the next steps (Relaxation::saved_columns)
  // What each fuel's estimate between passes carries (FuelBetweenPasses::state, concatenated in
  // the models' order; empty without fuel_in_iterations = "rigid_inertia").
  std::vector<double> fuel_estimates;
  // The total loads of the step before the committed one, for the structure predictor (none at
  // the first step, nor after a restart from a file that lacks them).
  std::optional<Loads> previous_loads;
};

class Scheduler {
 public:
  Scheduler(std::shared_ptr<Structure> structure, std::string structure_name, std::vector<CoupledLoadModel> models,
            CouplingSettings settings, const Log& log);

  // Build every plugin's initial state at t = 0.
  void initialize();
  // Continue from a restart: the plugins' states are loaded by the caller.
  void resume(const CommittedState& state);

  // Refuses (InputError at `where`, naming `key`) a time step that a plugin's stable_dt rules out,
  // with the numbers.
  void check_time_step(double dt, const SourceLocation& where, const std::string& key) const;

  // One coupled step of size dt from the committed state; commits it. Throws Unstable when a
  // plugin produces non-finite loads or motion or refuses a trial (its own Unstable) where taking
  // the step again does not help, or when the iterations do not converge and the case makes that
  // an error.
  StepReport step(double dt);

  const CommittedState& committed() const { return committed_; }
  Loads total_loads() const;
  const std::vector<CoupledLoadModel>& models() const { return models_; }
  const Structure& structure() const { return *structure_; }
  // What the convergence measure compares of load model i besides the motion ([coupling] measure):
  // its own quantities, or its loads (always its loads when it is estimated between passes).
  std::vector<double> measured_quantities(std::size_t i, const Loads& loads) const;
  long steps_not_converged() const { return not_converged_; }
  // Steps whose iterations on a fuel's estimate reached their cap and were taken again with every
  // fuel pass.
  long steps_with_every_pass() const { return steps_with_every_pass_; }
  // Steps taken again from their first guess after a plugin refused one of their trials (see
  // step()).
  long steps_after_refusal() const { return steps_after_refusal_; }
  const CostBreakdown& cost() const { return cost_; }
  // Substeps a subcycled (fuel) model takes per step of size dt: [coupling] fuel_substeps, or
  // enough for its stable_dt at the committed state.
  int fuel_substeps(double dt) const;

 private:
  Motion predict(double dt);
  // Whether some fuel's load is estimated between its passes.
  bool has_estimates() const;
  // Every load model's trial step under `guess`, in turn or side by side; loads[i] and the time
  // each took. Models with passes[i] false are not advanced (their load is estimated instead).
  void advance_load_models(const std::vector<Step>& steps, std::vector<Loads>& loads, const std::vector<bool>& passes);
  // What a step carries from one coupling iteration to the next.
  struct StepInProgress {
    double t = 0, dt = 0;      // the step's start and size
    std::vector<Loads> loads;  // each load model's loads at the last trial
    // What the convergence measure compares, per model, at the last trial (the committed step's
    // before the first).
    std::vector<std::vector<double>> previous_quantities;
    StepReport report;
  };
  // One coupling iteration: what each load model is asked, and what the models' loads sum to.
  struct Iteration {
    std::vector<Step> steps;
    std::vector<bool> passes;  // false: the model's load is estimated (fuel_between_passes.hpp)
    Loads total;
    std::vector<QuantityChange> quantity_changes;  // for the convergence measure
  };
  // One coupling iteration's trial at `guess` (the end of every model's step): each load model's
  // loads (a fuel that does not pass gives its estimate) and their sum, the changes of what the
  // convergence measure compares (step.previous_quantities moves on to this iteration's), then the
  // structure's answer. Throws RunStopped when a plugin refuses the trial or gives non-finite values.
  Motion trial(const Motion& guess, Iteration& iteration, StepInProgress& step);
  // Commits every plugin's last trial and the step's state: its end time, the structure's answer,
  // each load model's loads and measured quantities.
  void commit_step(double t_end, const Motion& result, const std::vector<Loads>& loads,
                   std::vector<std::vector<double>> quantities);

  std::shared_ptr<Structure> structure_;
  std::string structure_name_;
  std::vector<CoupledLoadModel> models_;
  CouplingSettings settings_;
  const Log& log_;
  Relaxation relaxation_;
  ConvergenceMeasure convergence_;
  CommittedState committed_;
  long not_converged_ = 0;
  long steps_with_every_pass_ = 0;
  long steps_after_refusal_ = 0;
  CostBreakdown cost_;
  // Per load model: how its load is estimated between its passes, for the fuels when [coupling]
  // fuel_in_iterations = "rigid_inertia" (empty: it passes in every iteration).
  std::vector<std::optional<FuelBetweenPasses>> between_passes_;
};

}  // namespace sloshwing

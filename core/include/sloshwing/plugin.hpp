#pragma once
// The fixed coupling interface. Three roles share one life cycle:
//   configure(params, context)  read and validate the plugin's table of the case file
//   initialize(...)             build state at the initial pose
//   advance(...)                a *trial* step from the last committed state; called again in the
//                               same step with a better guess, it starts from the same committed
//                               state (nothing it does before commit() may leak into the next try),
//                               except in a load model that declares warm_retrials()
//   commit()                    accept the last trial step
// plus optional hooks. Their defaults: stable_dt infinity (no limit); fields, scalars, profiles,
// parameters and convergence_quantities report nothing; carry_fuel ignores the fuel; prescribed
// false. Only save_state/load_state, Structure::reference_period, Structure::linear_section and
// Fuel::mass_at_rest throw NotProvided, which fails a case only when it needs them.
//
// When the core calls what in `sloshwing run` (one plugin per role, in the scene's order structure,
// aerodynamics, fuel; all on one thread except LoadModel::advance side by side):
//   1. configure, once each; then every Fuel::mass_at_rest and Structure::carry_fuel, once each.
//   2. Structure::reference_period, when [simulation] counts time in periods.
//   3. Structure::initial_motion, then the initial rounds of initialize (Structure::initialize);
//      a restart calls load_state on every plugin instead (Plugin::load_state).
//   4. stable_dt (to refuse the time step), parameters, then reference_period for a new history.
//   5. Step 0 (not at a restart): scalars; fields and profiles when [simulation] vtk_every > 0.
//   6. Each step: advance per coupling iteration, commit, scalars; fields and profiles at the
//      output steps; save_state every [simulation] restart_every steps.
//   7. After an Unstable stop: fields and profiles once more, from the last committed state.
// `sloshwing check` makes the calls of 1 to 4 except the history's reference_period (with
// --trial-steps N then N steps, without outputs); `sloshwing flutter` calls only configure and
// Structure::linear_section.
#include <sloshwing/context.hpp>
#include <sloshwing/errors.hpp>
#include <sloshwing/linear_section.hpp>
#include <sloshwing/mass.hpp>
#include <sloshwing/motion.hpp>
#include <sloshwing/output.hpp>
#include <sloshwing/params.hpp>
#include <sloshwing/state.hpp>

#include <limits>
#include <string>
#include <vector>

namespace sloshwing {

enum class Role { structure = 0, aerodynamics = 1, fuel = 2 };

inline const char* role_name(Role r) {
  switch (r) {
    case Role::structure: return "structure";
    case Role::aerodynamics: return "aerodynamics";
    case Role::fuel: return "fuel";
  }
  return "?";
}

class SLOSHWING_VISIBLE Plugin {
 public:
  virtual ~Plugin() = default;

  // Read this plugin's table. Every key the plugin does not ask for is rejected by the core
  // afterwards, so read each key the plugin understands (the getters with a fallback give defaults).
  // Called once, first, in every command that loads the case (also at a restart, and by `sweep` to
  // check a point's case); an InputError reaches the user as it is, any other exception names the
  // plugin and its file.
  virtual void configure(const Params& params, const Context& context) = 0;

  // Accept the last trial step as the new committed state. Once per step, load models first, after
  // the last coupling iteration: the converged one, or the one that reached [coupling]
  // max_iterations with on_max_iterations = "warn". Not after initialize or load_state, and not
  // for a step that throws.
  virtual void commit() = 0;

  // The largest time step [s] the plugin's own stability allows at the committed state. Default
  // infinity. A structure's and an aerodynamics plugin's are checked once, after initialisation
  // (or load_state), against the time step; a fuel's is checked there too against dt / substeps,
  // and asked before every step when [coupling] fuel_substeps is "auto" (the default), which
  // sizes the substeps to dt / substeps <= fuel_dt_safety * stable_dt.
  virtual double stable_dt() const { return std::numeric_limits<double>::infinity(); }

  // Datasets for VTK at an output step, from the committed state (never from an aborted trial).
  // Called when [simulation] vtk_every > 0: at step 0, every vtk_every-th step and the last, and
  // once after an Unstable stop; never at the restart step. Coordinates are inertial metres. No
  // motion is passed: a load model keeps the motion of its last committed step itself (Step::end
  // of the trial it commits; motion0 after initialize); a structure has its own committed state.
  virtual void fields(FieldSink&) const {}
  // Scalars for the HDF5 history, from the committed state: at step 0 and after every step's
  // commit (not at the restart step). The same names every time: the first row fixes the columns.
  virtual void scalars(ScalarSink&) const {}
  // Profiles for the HDF5 history at an output step, from the committed state: called when fields
  // is (the steps of the VTK output, and after an Unstable stop), the same names and lengths.
  virtual void profiles(ProfileSink&) const {}
  // The numbers that describe the scene and stay constant through the run (a section's speed
  // index, a tank's fill), by name. Called once after initialisation (at a restart after
  // load_state); the core logs them and writes them as attributes "<role>.<name>" of the group
  // /parameters in the HDF5 history when it creates one (a restart that continues a history only
  // logs them). `sloshwing check` prints them.
  virtual void parameters(ScalarSink&) const {}

  // Committed state for restart files. A case with restart output needs both. save_state is
  // called after the commit and the outputs of every step n with n % [simulation] restart_every
  // == 0 (a plugin without it fails the run there). load_state throws InputError (or
  // std::invalid_argument) when the state does not fit the case, e.g. another particle count; the
  // core adds the restart file's name.
  virtual void save_state(StateStore&) const { throw NotProvided("this plugin does not write restart state"); }
  // A restart (`sloshwing run --restart FILE`): configure, mass_at_rest and carry_fuel as in any
  // run, then load_state once for every plugin, then the scheduler resumes from the file's step,
  // time, motion and loads (asking convergence_quantities) and steps on from the next step.
  // initialize and initial_motion are never called and no motion is passed, so a plugin saves
  // everything it needs to go on, its pose included.
  virtual void load_state(const StateStore&) { throw NotProvided("this plugin does not read restart state"); }
};

// Turns loads into motion over a step.
class SLOSHWING_VISIBLE Structure : public Plugin {
 public:
  // Pose and rates at t = 0 (accelerations are not yet known: they need the initial loads).
  // Called once, after carry_fuel, in a run that does not restart; it is the first round's motion0.
  virtual Motion initial_motion() const = 0;
  // Complete the initial state under the loads at t = 0; returns the motion with accelerations.
  // `loads0` is the sum of all load models' loads at t = 0 (zero without load models). Each
  // initial round calls every LoadModel::initialize, then this; the next round's motion0 is its
  // result, since loads that depend on acceleration (added mass, fuel inertia) then differ. Up to
  // 20 rounds (one if prescribed() or without load models), ending early once the change from a
  // round's motion0 to its result, |d ax| + |d ay| + |d alpha|, is <= 1e-12 (|ax| + |ay| + |alpha|);
  // else the 20th round stands. Each call starts afresh. No commit() follows: the state the last
  // call leaves is the committed state that step 0's output reads and step 1 starts from.
  virtual Motion initialize(const Loads& loads0) = 0;
  // Trial step from the committed state at t to t + dt under `loads_end`, the sum of all load
  // models' loads at t + dt. Returns the motion at t + dt (inertial, SI). Called once per coupling
  // iteration; without load models (and not prescribed) once per step, with zero loads. A
  // prescribed structure's is called twice per step: first with zero loads (the motion the load
  // models see), then under their loads (the motion committed). A non-finite motion stops the run
  // (Unstable).
  virtual Motion advance(double t, double dt, const Loads& loads_end) = 0;

  // The fuel each fuel plugin carries, at rest with the body at its reference pose (one entry per
  // fuel plugin, from Fuel::mass_at_rest; an entry whose mass is NaN stands for a fuel plugin that
  // does not report it). Called once, after every plugin is configured and before initial_motion()
  // (at a restart too, before load_state), so that a structure can hold the totals of structure
  // plus fuel fixed or balance the fuel's weight. The default ignores it: a structure whose
  // definition does not depend on the fuel.
  virtual void carry_fuel(const std::vector<MassProperties>& fuel) { (void)fuel; }

  // True when the motion does not depend on the loads (prescribed motion): the scheduler then
  // needs no coupling iterations and one initial round. Asked at initialisation and every step.
  // Default false.
  virtual bool prescribed() const { return false; }
  // The period [s] that "steps_per_period" and "periods" in [simulation] refer to. Called once
  // before initialisation when the case counts time in periods (NotProvided is then an error at
  // that key), and whenever the core creates a history.h5 (every run but a restart that continues
  // one), for its attribute reference_period (omitted on NotProvided).
  virtual double reference_period() const {
    throw NotProvided("this structure plugin has no reference period; give [simulation] dt and end_time in seconds");
  }
  // The structure's own linear equations of motion as a pitch-plunge section (linear_section.hpp),
  // at the state configure() leaves, for `sloshwing flutter`: it configures the [structure] table of
  // a case and asks for this once, without initialising anything or loading other plugins. A
  // structure that is not such a section leaves the default, and the flutter command refuses it.
  virtual LinearSection linear_section() const {
    throw NotProvided("this structure plugin does not state its equations as a linear pitch-plunge section");
  }
};

// One coupled step as a load model sees it: from t to t + dt, the body moving from `begin`
// (committed) to `end` (the current guess: the [coupling] predictor's, then relaxed ones; for a
// prescribed structure its motion), split into `substeps` equal substeps (a fuel's; 1 for
// aerodynamics). Motions inertial, SI.
struct Step {
  double t = 0, dt = 0;
  Motion begin, end;
  int substeps = 1;

  double substep_dt() const { return dt / substeps; }
  // The body's motion at the end of substep k (1..substeps), interpolated linearly in time.
  Motion motion_after_substep(int k) const { return interpolate(begin, end, double(k) / substeps); }
};

// Turns a motion history over a step into loads at its end. Aerodynamics and fuel share this.
class SLOSHWING_VISIBLE LoadModel : public Plugin {
 public:
  // Build the state at the initial motion; returns the loads at t = 0 (inertial, per unit span).
  // Called in every initial round (see Structure::initialize: up to 20, until the accelerations
  // settle), motion0 being initial_motion() first, then the structure's last initialize result;
  // each call starts afresh. No commit() follows: the last call's state is the committed state
  // that step 0's output reads and step 1 starts from.
  virtual Loads initialize(const Motion& motion0) = 0;
  // Trial step (see the life cycle above). Returns the loads at step.t + step.dt (a subcycling
  // model's last substep's, or its own estimate of them from its substeps: fuel_sph's loads key).
  // Called once per coupling iteration, before the structure's advance; once per step when the
  // structure is prescribed. With [coupling] load_models = "side_by_side" and both
  // load models present, their advance calls run concurrently on two threads (the plugin's own
  // OpenMP regions on that thread alone), so plugins must share no mutable state.
  virtual Loads advance(const Step& step) = 0;
  // Quantities besides the motion (for SPH, the density field) whose change from one coupling
  // iteration to the next must also fall below the tolerance: the norm of that change at most
  // [coupling] tolerance times its norm in the step's first iteration (measured from the committed
  // values), or at most absolute_tolerance. From the last trial step; asked after every advance,
  // every initialize and the restart's load_state, with the same length every time. Default none
  // (the motion alone decides).
  virtual std::vector<double> convergence_quantities() const { return {}; }
  // True when a retrial of a step starts its own iterations from the last trial's solution instead
  // of the committed state (aero_euler's retrial_start = "last_trial": the flow of the last guess
  // is next to the answer, so the inner iterations are fewer). What it returns then depends on the
  // trials before it, to within the plugin's own convergence tolerance: the run is the same on
  // every repetition, but a trial repeated, or a run after extra trials, agrees with it to that
  // tolerance rather than bit for bit, and `sloshwing contract` says so instead of checking it.
  // Default false: every trial starts from the committed state.
  virtual bool warm_retrials() const { return false; }
  // The step is taken again from its start, because a trial of it was refused (some plugin's
  // Unstable at a guess the coupling iterations made, whose solution may be far from the step's):
  // a plugin with warm_retrials() starts its next trial from the committed state. Default nothing
  // (every trial starts from the committed state anyway).
  virtual void discard_trials() {}
};

// The external flow around the section.
class SLOSHWING_VISIBLE Aerodynamics : public LoadModel {};
// Fuel in tanks carried by the section. The scheduler sizes `substeps` from stable_dt() or from
// [coupling] fuel_substeps.
class SLOSHWING_VISIBLE Fuel : public LoadModel {
 public:
  // The fuel at rest with the body at its reference pose, as configured: its mass, centre of mass
  // and moment of inertia about the reference point (see Structure::carry_fuel). A structure that
  // needs it refuses a fuel plugin that does not provide it. Called once, after every plugin's
  // configure and before carry_fuel, in every run (at a restart too); the first fuel's centre,
  // when known, goes to /parameters as fuel.rest_centre_x/_y.
  virtual MassProperties mass_at_rest() const {
    throw NotProvided("this fuel plugin does not report its mass at rest");
  }
};

}  // namespace sloshwing

#pragma once
// The fixed coupling interface. Three roles share one life cycle:
//   configure(params, context)  read and validate the plugin's table of the case file
//   initialize(...)             build state at the initial pose
//   advance(...)                a *trial* step from the last committed state; called again in the
//                               same step with a better guess, it starts from the same committed
//                               state (nothing it does before commit() may leak into the next try)
//   commit()                    accept the last trial step
// plus optional hooks: stable_dt, output (fields, scalars, profiles) and restart state. An optional
// hook that a plugin does not provide fails loudly (NotProvided) when the case needs it.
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
  virtual void configure(const Params& params, const Context& context) = 0;

  // Accept the last trial step as the new committed state.
  virtual void commit() = 0;

  // The largest time step [s] the plugin's own stability allows at the committed state.
  virtual double stable_dt() const { return std::numeric_limits<double>::infinity(); }

  // Datasets for VTK at an output step, from the committed state.
  virtual void fields(FieldSink&) const {}
  // Scalars for the HDF5 history at every step, from the committed state.
  virtual void scalars(ScalarSink&) const {}
  // Profiles for the HDF5 history at an output step (the steps of the VTK output), from the
  // committed state.
  virtual void profiles(ProfileSink&) const {}
  // The numbers that describe the scene and stay constant through the run (a section's speed
  // index, a tank's fill), by name. Called once after initialisation; the core logs them and
  // writes them as attributes "<role>.<name>" of the group /parameters in the HDF5 history.
  virtual void parameters(ScalarSink&) const {}

  // Committed state for restart files. A case with restart output needs both. load_state throws
  // InputError (or std::invalid_argument) when the state does not fit the case, e.g. another
  // particle count; the core adds the restart file's name.
  virtual void save_state(StateStore&) const { throw NotProvided("this plugin does not write restart state"); }
  virtual void load_state(const StateStore&) { throw NotProvided("this plugin does not read restart state"); }
};

// Turns loads into motion over a step.
class SLOSHWING_VISIBLE Structure : public Plugin {
 public:
  // Pose and rates at t = 0 (accelerations are not yet known: they need the initial loads).
  virtual Motion initial_motion() const = 0;
  // Complete the initial state under the loads at t = 0; returns the motion with accelerations.
  // May be called a few times at t = 0 (see LoadModel::initialize); each call starts afresh.
  virtual Motion initialize(const Loads& loads0) = 0;
  // Trial step from the committed state at t to t + dt under `loads_end`, the sum of all load
  // models' loads at t + dt. Returns the motion at t + dt.
  virtual Motion advance(double t, double dt, const Loads& loads_end) = 0;

  // The fuel each fuel plugin carries, at rest with the body at its reference pose (one entry per
  // fuel plugin, from Fuel::mass_at_rest; an entry whose mass is NaN stands for a fuel plugin that
  // does not report it). Called once, after every plugin is configured and
  // before initial_motion(), so that a structure can hold the totals of structure plus fuel fixed
  // or balance the fuel's weight. The default ignores it: a structure whose definition does not
  // depend on the fuel.
  virtual void carry_fuel(const std::vector<MassProperties>& fuel) { (void)fuel; }

  // True when the motion does not depend on the loads (prescribed motion): the scheduler then
  // needs no coupling iterations.
  virtual bool prescribed() const { return false; }
  // The period [s] that "steps_per_period" and "periods" in [simulation] refer to.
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
// (committed) to `end` (the current guess), split into `substeps` equal substeps.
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
  // Build the state at the initial motion; returns the loads at t = 0. The core may call it a few
  // times, each with better initial accelerations from the structure (loads that depend on them,
  // such as added mass, change the accelerations in turn); each call starts afresh.
  virtual Loads initialize(const Motion& motion0) = 0;
  // Trial step (see the life cycle above). Returns the loads at step.t + step.dt, taken at the
  // last substep.
  virtual Loads advance(const Step& step) = 0;
  // Quantities besides the motion (for SPH, the density field) whose change from one coupling
  // iteration to the next must also fall below the tolerance. From the last trial step.
  virtual std::vector<double> convergence_quantities() const { return {}; }
};

// The external flow around the section.
class SLOSHWING_VISIBLE Aerodynamics : public LoadModel {};
// Fuel in tanks carried by the section. The scheduler sizes `substeps` from stable_dt() or from
// [coupling] fuel_substeps.
class SLOSHWING_VISIBLE Fuel : public LoadModel {
 public:
  // The fuel at rest with the body at its reference pose, as configured: its mass, centre of mass
  // and moment of inertia about the reference point (see Structure::carry_fuel). A structure that
  // needs it refuses a fuel plugin that does not provide it.
  virtual MassProperties mass_at_rest() const { throw NotProvided("this fuel plugin does not report its mass at rest"); }
};

}  // namespace sloshwing

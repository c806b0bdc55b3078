// Aerodynamics plugin "aero_linear": thin-aerofoil unsteady aerodynamics in the time domain,
// Wagner's function through R.T. Jones's two-state approximation plus the added-mass terms (see
// indicial_lift.hpp). It returns the same SDK loads as a CFD plugin, so a case swaps one for the
// other by changing `plugin`; it is the cheap end of the speed-accuracy trade and the time-domain
// counterpart of `sloshwing flutter`.
//
// Keys (compressibility, initial_wake; both optional) in aero_linear_keys.hpp. The flow comes from
// [reference]: semichord, density, speed (or mach), elastic_axis.
#include "aero_linear_keys.hpp"
#include "indicial_lift.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <string>

namespace sloshwing::aero_linear {
namespace {

// The section's kinematics from the motion of its elastic axis (the body reference point):
// plunge is positive down, so it is minus the upward displacement.
SectionKinematics kinematics(const Motion& m) {
  SectionKinematics k;
  k.h_dot = -m.vy;
  k.h_ddot = -m.ay;
  k.alpha = m.theta;
  k.alpha_dot = m.omega;
  k.alpha_ddot = m.alpha;
  return k;
}

class AeroLinear final : public Aerodynamics {
 public:
  static KeyList keys() { return keys::declared.list(); }

  void configure(const Params& p, const Context& ctx) override {
    const std::string who = "aerodynamics plugin 'aero_linear'";
    const ReferenceScales& r = ctx.reference;
    FlowScales f;
    f.semichord = r.require(r.semichord, "semichord", who);
    f.density = r.require(r.density, "density", who);
    f.speed = r.require(r.speed, "speed", who);
    if (!(f.speed > 0)) throw InputError(who + " needs a free-stream [reference] speed > 0");
    f.elastic_axis = r.require(r.elastic_axis, "elastic_axis", who);
    const bool compressible = keys::compressibility.read(p);
    if (compressible) {
      mach_ = f.speed / r.require(r.sound_speed, "sound_speed", who + " with compressibility");
      if (!(mach_ < 0.95))
        throw keys::compressibility.error(
            p, "Prandtl-Glauert needs a subsonic Mach number well below 1, the case has M = " + std::to_string(mach_));
      f.beta = std::sqrt(1 - mach_ * mach_);
    }
    steady_start_ = keys::initial_wake.read(p);
    model_ = IndicialLift(f, WagnerApproximation{});
    ctx.log->info("U = " + std::to_string(f.speed) + " m/s, M = " + std::to_string(mach_) +
                  (compressible ? " (Prandtl-Glauert)" : " (incompressible)"));
  }

  Loads initialize(const Motion& m0) override {
    committed_motion_ = m0;
    committed_ = steady_start_ ? model_.steady(model_.downwash(kinematics(m0))) : IndicialLift::Lag{0, 0};
    trial_ = committed_;
    return to_loads(model_.loads(kinematics(m0), committed_));
  }

  Loads advance(const Step& step) override {
    const double q0 = model_.downwash(kinematics(step.begin)), q1 = model_.downwash(kinematics(step.end));
    trial_ = model_.advance(committed_, q0, q1, step.dt);
    trial_motion_ = step.end;
    return to_loads(model_.loads(kinematics(step.end), trial_));
  }

  void commit() override {
    committed_ = trial_;
    committed_motion_ = trial_motion_;
  }

  void scalars(ScalarSink& out) const override {
    const SectionLoads l = model_.loads(kinematics(committed_motion_), committed_);
    const FlowScales& f = model_.flow();
    const double q = 0.5 * f.density * f.speed * f.speed, chord = 2 * f.semichord;
    out.add("cl", l.lift / (q * chord));
    out.add("cm", l.moment / (q * chord * chord));  // about the elastic axis, on the chord
  }

  void save_state(StateStore& s) const override { s.put("lag", {committed_[0], committed_[1]}); }
  void load_state(const StateStore& s) override {
    const auto& z = s.get("lag", 2);
    committed_ = trial_ = {z[0], z[1]};
  }

 private:
  static Loads to_loads(const SectionLoads& l) {
    Loads out;
    out.fy = l.lift;
    out.mz = l.moment;
    return out;
  }

  IndicialLift model_;
  IndicialLift::Lag committed_{0, 0}, trial_{0, 0};
  Motion committed_motion_, trial_motion_;
  bool steady_start_ = *keys::initial_wake.fallback;
  double mach_ = 0;
};

}  // namespace
}  // namespace sloshwing::aero_linear

SLOSHWING_PLUGIN(sloshwing::aero_linear::AeroLinear, "aero_linear", "1.0")

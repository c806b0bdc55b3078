// pitch_damper.cpp: a linear viscous damper, fy = -c_h vy, mz = -c_alpha omega.
#include <sloshwing/sloshwing.hpp>

namespace {
// The plugin's keys in [aerodynamics], declared once: each joins `declared` as it is declared,
// configure reads it through its constant and keys() lists them (`sloshwing plugins --keys pitch_damper`).
sloshwing::KeyDeclarations declared;
const sloshwing::NumberKey pitch_damping_key =
    declared.add(sloshwing::NumberKey{.name = "pitch_damping",
                                      .unit = "N m s/rad",
                                      .doc = "pitch damping c_alpha: mz = -c_alpha omega",
                                      .bounds = sloshwing::Bounds::non_negative()});
const sloshwing::NumberKey plunge_damping_key =
    declared.add(sloshwing::NumberKey{.name = "plunge_damping",
                                      .unit = "N s/m",
                                      .doc = "plunge damping c_h: fy = -c_h vy",
                                      .bounds = sloshwing::Bounds::non_negative(),
                                      .fallback = 0.0});

class PitchDamper final : public sloshwing::Aerodynamics {
 public:
  static sloshwing::KeyList keys() { return declared.list(); }

  void configure(const sloshwing::Params& p, const sloshwing::Context&) override {
    pitch_damping_ = pitch_damping_key.read(p);    // required: no fallback
    plunge_damping_ = plunge_damping_key.read(p);  // 0 when absent
  }
  sloshwing::Loads initialize(const sloshwing::Motion& m0) override { return loads_for(m0); }
  // A trial from the committed state, once per coupling iteration: it must not change that state.
  sloshwing::Loads advance(const sloshwing::Step& step) override {
    trial_work_ = -pitch_damping_ * step.end.omega * step.end.omega * step.dt;
    return loads_for(step.end);
  }
  void commit() override { dissipated_ -= trial_work_; }  // the coupling converged: keep the last trial
  void scalars(sloshwing::ScalarSink& out) const override { out.add("dissipated", dissipated_); }
  void save_state(sloshwing::StateStore& s) const override { s.put("dissipated", {dissipated_}); }
  void load_state(const sloshwing::StateStore& s) override { dissipated_ = s.get("dissipated", 1)[0]; }

 private:
  sloshwing::Loads loads_for(const sloshwing::Motion& m) const {
    sloshwing::Loads l;
    l.fy = -plunge_damping_ * m.vy;
    l.mz = -pitch_damping_ * m.omega;
    return l;
  }
  double pitch_damping_ = 0, plunge_damping_ = 0, trial_work_ = 0, dissipated_ = 0;
};
}  // namespace

SLOSHWING_PLUGIN(PitchDamper, "pitch_damper", "1.0")

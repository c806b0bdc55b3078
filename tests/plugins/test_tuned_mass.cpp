// Test fuel "test_tuned_mass": a mass m2 joined to the body by a spring k2 (a one-mode
// equivalent-mechanical fuel model). It subcycles: each substep sees the body's position
// interpolated linearly within the coupled step, and the load is the spring force at the end.
#include <sloshwing/sloshwing.hpp>
#include <sloshwing/toolkit/newmark.hpp>

#include <cmath>
#include <limits>

namespace {
using namespace sloshwing;
using Integrator = NewmarkLinear<1>;

class TunedMass final : public Fuel {
 public:
  void configure(const Params& p, const Context&) override {
    const double m = p.get_number("mass", Bounds::positive());
    k_ = p.get_number("stiffness", Bounds::positive());
    integrator_ = Integrator(Integrator::Matrix(m), Integrator::Matrix(0.0), Integrator::Matrix(k_));
    initial_offset_ = p.get_number("initial_offset", 0.0, Bounds::any());
    stable_dt_ = p.get_number("stable_dt", std::numeric_limits<double>::infinity(), Bounds::positive());
    // A plugin that breaks the contract on purpose, for the test of `sloshwing contract`: each
    // trial starts from the last trial instead of the committed state.
    leaky_trial_ = p.get_bool_or("leaky_trial", false);
  }
  Loads initialize(const Motion& m0) override {
    committed_.q(0) = m0.y + initial_offset_;
    committed_.v(0) = m0.vy;
    committed_.a(0) = integrator_.acceleration(committed_.q, committed_.v, Integrator::Vector(k_ * m0.y))(0);
    trial_ = committed_;
    return load(committed_, m0);
  }
  Loads advance(const Step& step) override {
    if (!leaky_trial_) trial_ = committed_;
    for (int k = 1; k <= step.substeps; ++k) {
      const Motion body = step.motion_after_substep(k);
      trial_ = integrator_.step(trial_, step.substep_dt(), Integrator::Vector(k_ * body.y));
    }
    return load(trial_, step.end);
  }
  void commit() override { committed_ = trial_; }
  double stable_dt() const override { return stable_dt_; }
  std::vector<double> convergence_quantities() const override { return {trial_.q(0)}; }
  void scalars(ScalarSink& out) const override { out.add("y2", committed_.q(0)); }
  void save_state(StateStore& s) const override { Integrator::save(s, committed_); }
  void load_state(const StateStore& s) override { committed_ = trial_ = Integrator::load(s); }

 private:
  Loads load(const Integrator::State& s, const Motion& body) const {
    Loads l;
    l.fy = k_ * (s.q(0) - body.y);
    return l;
  }
  Integrator integrator_;
  Integrator::State committed_, trial_;
  double k_ = 1, initial_offset_ = 0, stable_dt_ = 0;
  bool leaky_trial_ = false;
};
}  // namespace

SLOSHWING_PLUGIN(TunedMass, "test_tuned_mass", "1.0")

// Test structure "test_spring_mass": a mass m on a spring k moving in y only, integrated with the
// SDK's Newmark-beta. With test_tuned_mass as its load model the pair is a 2-DOF linear system
// with an exact solution, so the coupled, iterated, subcycled answer can be checked.
#include <sloshwing/sloshwing.hpp>
#include <sloshwing/toolkit/newmark.hpp>

#include <cmath>
#include <numbers>

namespace {
using namespace sloshwing;
using Integrator = NewmarkLinear<1>;

const NumberKey mass_key{.name = "mass", .unit = "kg", .doc = "the mass", .bounds = Bounds::positive()};
const NumberKey stiffness_key{.name = "stiffness", .unit = "N/m", .doc = "the spring", .bounds = Bounds::positive()};
const NumberKey initial_y_key{.name = "initial_y", .unit = "m", .doc = "displacement at t = 0", .fallback = 0.0};
const NumberKey initial_vy_key{.name = "initial_vy", .unit = "m/s", .doc = "speed at t = 0", .fallback = 0.0};

class SpringMass final : public Structure {
 public:
  static KeyList keys() { return {mass_key.info(), stiffness_key.info(), initial_y_key.info(), initial_vy_key.info()}; }

  void configure(const Params& p, const Context&) override {
    const double m = mass_key.read(p);
    const double k = stiffness_key.read(p);
    integrator_ = Integrator(Integrator::Matrix(m), Integrator::Matrix(0.0), Integrator::Matrix(k));
    period_ = 2 * std::numbers::pi * std::sqrt(m / k);
    initial_.q(0) = initial_y_key.read(p);
    initial_.v(0) = initial_vy_key.read(p);
    // A key it reads but does not declare, for the test of the core's check of declared keys: read
    // only when the case gives it (entries() does not count as reading).
    if (p.entries().count("undeclared_key")) (void)p.has("undeclared_key");
  }
  Motion initial_motion() const override { return motion(initial_); }
  Motion initialize(const Loads& l) override {
    committed_ = initial_;
    committed_.a = integrator_.acceleration(initial_.q, initial_.v, Integrator::Vector(l.fy));
    trial_ = committed_;
    return motion(committed_);
  }
  Motion advance(double, double dt, const Loads& l) override {
    trial_ = integrator_.step(committed_, dt, Integrator::Vector(l.fy));
    return motion(trial_);
  }
  void commit() override { committed_ = trial_; }
  double reference_period() const override { return period_; }
  void scalars(ScalarSink& out) const override { out.add("energy", integrator_.energy(committed_)); }
  void fields(FieldSink& out) const override {  // the mass as one point
    Dataset d;
    d.add_point(0, committed_.q(0));
    d.add_cell(CellShape::vertex, {0});
    out.add("mass", std::move(d));
  }
  void save_state(StateStore& s) const override { Integrator::save(s, committed_); }
  void load_state(const StateStore& s) override { committed_ = trial_ = Integrator::load(s); }

 private:
  static Motion motion(const Integrator::State& s) {
    Motion m;
    m.y = s.q(0);
    m.vy = s.v(0);
    m.ay = s.a(0);
    return m;
  }
  Integrator integrator_;
  Integrator::State initial_, committed_, trial_;
  double period_ = 1;
};
}  // namespace

SLOSHWING_PLUGIN(SpringMass, "test_spring_mass", "1.0")

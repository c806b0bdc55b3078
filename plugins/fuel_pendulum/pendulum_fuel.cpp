// Fuel plugin "fuel_pendulum": the sloshing liquid in a rectangular tank as its equivalent
// mechanical model (rectangular_tank_modes.hpp for the formulas, sloshing_tank.hpp for the
// dynamics): one spring-mass oscillator per lateral slosh mode, equivalent for small motions to a
// pendulum of length g / omega_n^2, plus the liquid that moves with the tank.
//
// Keys: the tank and its fill as every fuel plugin reads them (sloshwing/toolkit/fuel_tank.hpp),
// and this model's own in [fuel.fuel_pendulum] (fuel_pendulum_keys.hpp).
// A tank that is not a rectangle is modelled by its equivalent rectangle (same liquid area, the
// free surface's width and height), which the log states; a full tank or a dam-break column has
// no linear slosh modes and is refused.
#include "fuel_pendulum_keys.hpp"
#include "rectangular_tank_modes.hpp"
#include "sloshing_tank.hpp"

#include <sloshwing/sloshwing.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace sloshwing::fuel_pendulum {
namespace {

// Newmark-beta's relative period error is (omega dt)^2 / 12 (trapezoidal rule; Hughes, The Finite
// Element Method, 2000, ch. 9): 20 substeps per period of a mode keep it under 1 %.
constexpr double substeps_per_period_wanted = 20;

class PendulumFuel final : public Fuel {
 public:
  static KeyList keys() { return joined(fuel_tank::keys::declared.list(), keys::declared.list()); }

  void configure(const Params& p, const Context& ctx) override {
    log_ = ctx.log;
    fuel_tank_ = read_fuel_tank(p, ctx);
    if (fuel_tank_.column)
      throw fuel_tank::keys::column.error(
          p, "a dam-break column is not a small slosh about rest: fuel_pendulum models level fills only");
    if (fuel_tank_.full())
      throw p.error(fuel_tank::keys::fill.given(p) ? fuel_tank::keys::fill.name : fuel_tank::keys::fill_volume.name,
                    "a full tank has no free surface to slosh; fuel_frozen is exact for it");
    const RectangularTank tank = fuel_tank_.equivalent_rectangle();
    const Params& model = p.model_table(keys::model);
    if (fuel_tank_.kind != TankShape::rectangle) {
      std::ostringstream s;
      s << "the " << fuel_tank::keys::kind.name_of(fuel_tank_.kind)
        << " tank is modelled by its equivalent rectangle: " << tank.width << " m wide (the "
        << "free surface), " << tank.depth << " m deep, centred at x = " << tank.center_x << " m";
      ctx.log->info(s.str());
    }
    const double density = fuel_tank_.density;
    const int modes = static_cast<int>(keys::modes.read(model));
    const double damping = keys::damping_ratio.read(model);
    const double gravity = ctx.reference.gravity;
    if (!(gravity > 0))
      throw InputError(SourceLocation{ctx.reference.source, 0}, "[reference] gravity",
                       "fuel plugin 'fuel_pendulum' needs gravity > 0: the slosh frequencies come from it "
                       "(use fuel_frozen for fuel without gravity)");
    tank_ = SloshingTank(tank, equivalent_model(tank.width, tank.depth, density, gravity, modes), damping, gravity);

    // The linear model holds while the surface stays off the floor and the lid: mode 1 displaced
    // by u raises the wall by 4 tanh(pi h / L) u / pi.
    initial_displacement_ = keys::initial_displacement.read(model);
    const double wall_rise =
        4 * std::tanh(std::numbers::pi * tank.depth / tank.width) / std::numbers::pi * std::abs(initial_displacement_);
    if (wall_rise >= std::min(tank.depth, tank.height - tank.depth)) {
      std::ostringstream s;
      s << "value " << initial_displacement_ << " m moves the free surface by " << wall_rise
        << " m at the walls, which reaches the tank's floor or lid; the linear model needs less";
      throw keys::initial_displacement.error(model, s.str());
    }
    log_model();
  }

  // The equivalent model's masses at rest: the fixed mass with its inertia, each mode's mass at
  // its rest point, all on the tank's centre line.
  MassProperties mass_at_rest() const override {
    const EquivalentModel& e = tank_.model();
    const double x = tank_.tank().center_x;
    MassProperties m;
    auto add = [&](double mass, double y, double own_inertia) {
      m.mass += mass;
      m.y += mass * y;
      m.inertia += own_inertia + mass * (x * x + y * y);
    };
    add(e.fixed_mass, tank_.fixed_height(), e.fixed_inertia);
    for (std::size_t i = 0; i < e.modes.size(); ++i) add(e.modes[i].mass, tank_.mode_height(i), 0.0);
    m.x = x;
    m.y /= m.mass;
    m.density = fuel_tank_.density;
    return m;
  }

  void parameters(ScalarSink& out) const override {
    out.add("fill", fuel_tank_.fill);
    out.add("fuel_density", fuel_tank_.density);
    out.add("fuel_mass", tank_.model().liquid_mass);
    out.add("mode1_frequency", tank_.model().modes.front().omega);
  }

  Loads initialize(const Motion& m0) override {
    committed_ = trial_ = tank_.at_rest(m0, initial_displacement_);
    pose_ = trial_pose_ = m0;
    return tank_.loads(committed_, m0);
  }

  Loads advance(const Step& step) override {
    warn_if_coarse(step.substep_dt());
    trial_ = tank_.advance(committed_, step);
    trial_pose_ = step.end;
    return tank_.loads(trial_, step.end);
  }

  void commit() override {
    committed_ = trial_;
    pose_ = trial_pose_;
  }

  // Newmark-beta is unconditionally stable, so no step is too large for stability; accuracy is
  // the user's choice of [coupling] fuel_substeps (a warning says when a mode is under-resolved).
  double stable_dt() const override { return std::numeric_limits<double>::infinity(); }

  std::vector<double> convergence_quantities() const override {
    std::vector<double> u;
    for (const auto& mode : trial_) u.push_back(mode.q(0));
    return u;
  }

  void scalars(ScalarSink& out) const override {
    for (std::size_t i = 0; i < committed_.size(); ++i)
      out.add("mode" + std::to_string(i + 1) + "_displacement", committed_[i].q(0));
    out.add("slosh_energy", tank_.slosh_energy(committed_));
  }

  // "tank": the walls and the free surface (from the retained modes) at the committed pose;
  // "masses": the fixed mass (mode 0) and each mode's mass, with their masses [kg/m].
  void fields(FieldSink& out) const override {
    const RectangularTank& t = tank_.tank();
    Dataset walls;
    add_tank_outline(walls, pose_, fuel_tank_.geometry);
    std::vector<std::int64_t> surface;
    constexpr int samples = 41;
    for (int j = 0; j < samples; ++j) {
      const double x = t.width * (double(j) / (samples - 1) - 0.5);
      const auto q = body_point(pose_, t.center_x + x, t.surface() + tank_.surface_elevation(committed_, x));
      surface.push_back(walls.add_point(q.x, q.y));
    }
    walls.add_cell(CellShape::polyline, surface);
    out.add("tank", std::move(walls));

    Dataset masses;
    FieldArray mass{"mass", 1, {}}, mode{"mode", 1, {}};
    auto add = [&](double bx, double by, double m, int n) {
      const auto q = body_point(pose_, bx, by);
      masses.add_cell(CellShape::vertex, {masses.add_point(q.x, q.y)});
      mass.values.push_back(m);
      mode.values.push_back(n);
    };
    add(t.center_x, tank_.fixed_height(), tank_.model().fixed_mass, 0);
    for (std::size_t i = 0; i < committed_.size(); ++i)
      add(t.center_x + committed_[i].q(0), tank_.mode_height(i), tank_.model().modes[i].mass, int(i + 1));
    masses.point_data = {std::move(mass), std::move(mode)};
    out.add("masses", std::move(masses));
  }

  void save_state(StateStore& s) const override {
    std::vector<double> u, v, a;
    for (const auto& mode : committed_) {
      u.push_back(mode.q(0));
      v.push_back(mode.v(0));
      a.push_back(mode.a(0));
    }
    s.put("displacement", u);
    s.put("velocity", v);
    s.put("acceleration", a);
    const auto pose = pose_.as_array();
    s.put("pose", std::vector<double>(pose.begin(), pose.end()));
  }
  void load_state(const StateStore& s) override {
    const std::size_t n = tank_.mode_count();
    const auto &u = s.get("displacement", n), &v = s.get("velocity", n), &a = s.get("acceleration", n);
    committed_.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
      committed_[i].q(0) = u[i];
      committed_[i].v(0) = v[i];
      committed_[i].a(0) = a[i];
    }
    trial_ = committed_;
    const auto& pose = s.get("pose", Motion::size);
    std::array<double, Motion::size> m;
    std::copy(pose.begin(), pose.end(), m.begin());
    pose_ = trial_pose_ = Motion::from_array(m);
  }

 private:
  void log_model() const {
    const EquivalentModel& e = tank_.model();
    std::ostringstream s;
    s << "sloshing fuel: mass " << e.liquid_mass << " kg/m; fixed part " << e.fixed_mass << " kg/m at "
      << e.fixed_height << " m from the free surface, inertia " << e.fixed_inertia << " kg m^2/m";
    for (const auto& m : e.modes)
      s << "; mode " << m.n << ": " << m.omega / (2 * std::numbers::pi) << " Hz, " << m.mass << " kg/m ("
        << 100 * m.mass / e.liquid_mass << " %) at " << m.height << " m";
    log_->info(s.str());
  }

  void warn_if_coarse(double substep_dt) {
    if (warned_) return;
    const double omega = tank_.model().modes.back().omega;
    const double per_period = 2 * std::numbers::pi / (omega * substep_dt);
    if (per_period >= substeps_per_period_wanted) return;
    warned_ = true;
    std::ostringstream s;
    s << "slosh mode " << tank_.model().modes.back().n << " gets " << per_period
      << " substeps per period; its period error is about " << 100 * std::pow(omega * substep_dt, 2) / 12
      << " %: raise [coupling] fuel_substeps or lower [simulation] dt";
    log_->warn(s.str());
  }

  const Log* log_ = nullptr;
  FuelTank fuel_tank_;
  SloshingTank tank_;
  double initial_displacement_ = 0;
  SloshingTank::State committed_, trial_;
  Motion pose_, trial_pose_;  // the body's committed pose, for the drawings
  bool warned_ = false;
};

}  // namespace
}  // namespace sloshwing::fuel_pendulum

SLOSHWING_PLUGIN(sloshwing::fuel_pendulum::PendulumFuel, "fuel_pendulum", "1.0")

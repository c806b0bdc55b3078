// Fuel plugin "fuel_frozen": the fuel at rest in its tank (any shape the tank reader knows: the
// liquid below the level, or a column), moving rigidly with the body (toolkit/rigid_fuel_loads.hpp).
// It has no state of its own: its load follows from the body's motion, including the
// acceleration, so in a coupled run it acts as added mass, static imbalance and inertia of the
// section, plus the fuel's weight.
//
// Keys: the tank and its fill as every fuel plugin reads them (sloshwing/toolkit/fuel_tank.hpp).
#include <sloshwing/toolkit/rigid_fuel_loads.hpp>

#include <sloshwing/sloshwing.hpp>
#include <sloshwing/toolkit/fuel_tank.hpp>

#include <algorithm>
#include <array>
#include <sstream>
#include <utility>
#include <vector>

namespace sloshwing::fuel_frozen {
namespace {

class FrozenFuel final : public Fuel {
 public:
  // The tank, its fill and density only (toolkit/fuel_tank.hpp): a rigid liquid has no settings.
  static KeyList keys() { return fuel_tank::keys::declared.list(); }

  void configure(const Params& p, const Context& ctx) override {
    tank_ = read_fuel_tank(p, ctx);
    fuel_ = tank_.liquid_mass();
    fuel_.density = tank_.density;
    gravity_ = ctx.reference.gravity;
    std::ostringstream s;
    s << "frozen fuel: mass = " << fuel_.mass << " kg/m, cg_x = " << fuel_.x << " m, cg_y = " << fuel_.y
      << " m, inertia = " << fuel_.inertia_about_centre() << " kg m^2/m about its centre of mass";
    ctx.log->info(s.str());
  }

  MassProperties mass_at_rest() const override { return fuel_; }

  void parameters(ScalarSink& out) const override {
    out.add("fill", tank_.fill);
    out.add("fuel_density", tank_.density);
    out.add("fuel_mass", fuel_.mass);
  }

  Loads initialize(const Motion& m0) override {
    committed_ = trial_ = m0;
    return rigid_fuel_loads(fuel_, m0, gravity_);
  }

  Loads advance(const Step& step) override {
    trial_ = step.end;
    return rigid_fuel_loads(fuel_, step.end, gravity_);
  }

  void commit() override { committed_ = trial_; }

  // The tank and the frozen liquid in it, at the committed pose.
  void fields(FieldSink& out) const override {
    Dataset d;
    add_tank_outline(d, committed_, tank_.geometry);
    std::vector<std::int64_t> ids;
    for (const Point& p : tank_.liquid()) {
      const auto q = body_point(committed_, p.x, p.y);
      ids.push_back(d.add_point(q.x, q.y));
    }
    d.add_cell(CellShape::polygon, ids);
    out.add("tank", std::move(d));
  }

  // The loads need no state; the pose is kept only to draw the tank after a restart.
  void save_state(StateStore& s) const override {
    const auto a = committed_.as_array();
    s.put("motion", std::vector<double>(a.begin(), a.end()));
  }
  void load_state(const StateStore& s) override {
    const auto& v = s.get("motion", Motion::size);
    std::array<double, Motion::size> a;
    std::copy(v.begin(), v.end(), a.begin());
    committed_ = trial_ = Motion::from_array(a);
  }

 private:
  FuelTank tank_;
  MassProperties fuel_;
  double gravity_ = 0;
  Motion committed_, trial_;
};

}  // namespace
}  // namespace sloshwing::fuel_frozen

SLOSHWING_PLUGIN(sloshwing::fuel_frozen::FrozenFuel, "fuel_frozen", "1.0")

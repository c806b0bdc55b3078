// Structure plugin "hinged_box": a rigid box swinging about a fixed hinge, the rig of Hall et al.
// (2015), section 5.3.2. The equations and their time integration are in hinged_box_model.hpp.
//
// Its keys (SI per unit span; body coordinates from the hinge, which is the reference point) are
// in hinged_box_keys.hpp. Gravity is [reference] gravity. The hinge does not move: x = y = 0.
#include "hinged_box_keys.hpp"
#include "hinged_box_model.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace sloshwing::hinged_box {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

class HingedBoxPlugin final : public Structure {
 public:
  static sloshwing::KeyList keys() { return hinged_box::keys::declared.list(); }

  void configure(const Params& p, const Context& ctx) override {
    BoxParameters b;
    b.dry_mass = keys::dry_mass.read(p);
    const std::vector<double> cg = keys::cg.read(p);
    if (cg.size() != 2) throw keys::cg.error(p, "expected [x, y] in metres from the hinge (body coordinates)");
    b.cg_x = cg[0];
    b.cg_y = cg[1];
    const double cg_sq = b.cg_x * b.cg_x + b.cg_y * b.cg_y;
    if (keys::inertia.given(p) == keys::inertia_about_hinge.given(p))
      throw keys::inertia.error(p, "give exactly one of inertia (about the CG) and inertia_about_hinge [kg m^2/m]");
    if (keys::inertia.given(p)) {
      b.inertia_about_hinge = keys::inertia.read(p) + b.dry_mass * cg_sq;
    } else {
      b.inertia_about_hinge = keys::inertia_about_hinge.read(p);
      if (b.inertia_about_hinge < b.dry_mass * cg_sq)
        throw keys::inertia_about_hinge.error(p, "is below dry_mass |cg|^2 = " + std::to_string(b.dry_mass * cg_sq) +
                                                     " kg m^2/m: the inertia about the CG would be negative");
    }
    if (!(b.inertia_about_hinge > 0)) throw keys::inertia.error(p, "the box has no inertia about the hinge");
    b.gravity = ctx.reference.gravity;
    b.viscous_damping = keys::bearing_damping.read(p);
    b.friction_moment = keys::bearing_friction.read(p);
    box_ = HingedBox(b);
    initial_angle_ = keys::initial_angle_deg.read(p) * degree;
    initial_rate_ = keys::initial_rate.read(p);

    std::ostringstream m;
    m << "inertia about the hinge " << b.inertia_about_hinge << " kg m^2/m, CG " << box_.cg_distance()
      << " m from the hinge, hanging at " << box_.equilibrium_angle() / degree << " deg";
    if (box_.weight_moment_scale() > 0)
      m << ", dry small-oscillation period " << box_.small_oscillation_period() << " s";
    ctx.log->info(m.str());
  }

  Motion initial_motion() const override { return to_motion(BoxState{initial_angle_, initial_rate_, 0, 0}); }

  Motion initialize(const Loads& loads0) override {
    committed_ = trial_ = box_.with_consistent_acceleration(initial_angle_, initial_rate_, loads0.mz);
    committed_mz_ = trial_mz_ = loads0.mz;
    friction_work_ = viscous_work_ = load_work_ = 0;
    return to_motion(committed_);
  }

  Motion advance(double t, double dt, const Loads& loads_end) override {
    if (!(dt < box_.largest_step())) {
      std::ostringstream s;
      s << "[simulation] dt = " << dt
        << " s is too long for structure plugin 'hinged_box': it needs dt < T_dry / pi = " << box_.largest_step()
        << " s";
      throw InputError(s.str());
    }
    trial_ = box_.step(committed_, dt, loads_end.mz);
    trial_mz_ = loads_end.mz;
    if (!std::isfinite(trial_.theta) || !std::isfinite(trial_.omega)) {
      std::ostringstream s;
      s << "hinged_box: non-finite motion at t = " << t + dt << " s under mz = " << loads_end.mz << " N m/m";
      throw Unstable(s.str());
    }
    return to_motion(trial_);
  }

  void commit() override {
    const StepWork w = box_.dissipation(committed_, trial_);
    friction_work_ += w.friction;
    viscous_work_ += w.viscous;
    load_work_ += 0.5 * (committed_mz_ + trial_mz_) * (trial_.theta - committed_.theta);
    committed_ = trial_;
    committed_mz_ = trial_mz_;
  }

  // The Newmark iteration of the friction hinge needs dt < T_dry / pi (hinged_box_model.hpp): the
  // core refuses a longer step at the case's own key before any step is taken.
  double stable_dt() const override { return std::nextafter(box_.largest_step(), 0.0); }

  double reference_period() const override {
    if (!(box_.weight_moment_scale() > 0))
      throw NotProvided(
          "hinged_box: with the CG on the hinge (or no gravity) the box has no period; give [simulation] dt and "
          "end_time");
    return box_.small_oscillation_period();
  }

  void scalars(ScalarSink& out) const override {
    out.add("angle_deg", committed_.theta / degree);
    out.add("rate", committed_.omega);
    out.add("energy", box_.energy(committed_));       // dry box: kinetic + weight, 0 hanging at rest [J/m]
    out.add("friction_work", friction_work_);         // dissipated by Coulomb friction since t = 0 [J/m]
    out.add("viscous_work", viscous_work_);           // dissipated by viscous bearing damping [J/m]
    out.add("load_work", load_work_);                 // done on the box by the other models' moment [J/m]
    out.add("friction_moment", committed_.friction);  // Coulomb moment now, nose-up [N m/m]
  }

  // The arm from the hinge to the dry CG, with the hinge as a vertex.
  void fields(FieldSink& out) const override {
    const Motion m = to_motion(committed_);
    const auto cg = body_point(m, box_.parameters().cg_x, box_.parameters().cg_y);
    Dataset d;
    d.add_point(0, 0);
    d.add_point(cg.x, cg.y);
    d.add_cell(CellShape::polyline, {0, 1});
    d.add_cell(CellShape::vertex, {0});
    out.add("arm", std::move(d));
  }

  void save_state(StateStore& s) const override {
    s.put("state", {committed_.theta, committed_.omega, committed_.alpha, committed_.friction});
    s.put("work", {friction_work_, viscous_work_, load_work_, committed_mz_});
  }
  void load_state(const StateStore& s) override {
    const auto& st = s.get("state", 4);
    committed_ = trial_ = BoxState{st[0], st[1], st[2], st[3]};
    const auto& w = s.get("work", 4);
    friction_work_ = w[0];
    viscous_work_ = w[1];
    load_work_ = w[2];
    committed_mz_ = trial_mz_ = w[3];
  }

 private:
  static Motion to_motion(const BoxState& s) {
    Motion m;
    m.theta = s.theta;
    m.omega = s.omega;
    m.alpha = s.alpha;
    return m;
  }

  HingedBox box_;
  BoxState committed_, trial_;
  double initial_angle_ = 0, initial_rate_ = 0;
  double committed_mz_ = 0, trial_mz_ = 0;  // the load moment at the committed and trial ends, for load_work
  double friction_work_ = 0, viscous_work_ = 0, load_work_ = 0;
};

}  // namespace
}  // namespace sloshwing::hinged_box

SLOSHWING_PLUGIN(sloshwing::hinged_box::HingedBoxPlugin, "hinged_box", "1.0")

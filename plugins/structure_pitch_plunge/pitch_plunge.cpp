// Structure plugin "pitch_plunge": the Isogai typical section (see pitch_plunge_model.hpp for the
// equations and conventions), integrated with Newmark-beta (gamma = 1/2, beta = 1/4). Its keys
// are in pitch_plunge_keys.hpp.
#include "pitch_plunge_keys.hpp"
#include "pitch_plunge_model.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

namespace sloshwing::pitch_plunge {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class PitchPlunge final : public Structure {
 public:
  static sloshwing::KeyList keys() {
    return joined(typical_section::keys::declared.list(), pitch_plunge::keys::declared.list());
  }

  void configure(const Params& p, const Context& ctx) override {
    params_ = read_section_parameters(p);
    log_ = ctx.log;

    const std::string who = "structure plugin 'pitch_plunge'";
    b_ = ctx.reference.require(ctx.reference.semichord, "semichord", who);
    rho_ = ctx.reference.require(ctx.reference.density, "density", who);
    gravity_ = ctx.reference.gravity;
    // "dry": x_alpha and r_alpha^2 are the structure's own and f_s is given by hand; "with_fuel":
    // mu, x_alpha and r_alpha^2 are those of structure plus fuel at rest, the paper's choice
    // (section 5.3.1), and the dry section and f_s follow from the fuel the fuel plugins report.
    with_fuel_ = keys::section_properties.read(p);
    if (with_fuel_ && typical_section::keys::fuel_mass_factor.given(p))
      throw typical_section::keys::fuel_mass_factor.error(
          p, "is derived from the fuel's mass with section_properties = \"with_fuel\"; leave it out");
    // "loaded": the springs are measured from the equilibrium under the fuel's weight at rest, so
    // a fuelled section at rest stays at rest; "unloaded": the springs are relaxed at the reference
    // pose and the fuel's weight deflects the section.
    loaded_ = keys::equilibrium.read(p);

    const Bounds& omega_alpha_range = keys::omega_alpha.bounds;
    const bool has_speed_index = keys::speed_index.given(p), has_omega = keys::omega_alpha.given(p);
    if (has_speed_index == has_omega)
      throw keys::speed_index.error(
          p, "give exactly one of speed_index (V_f, with [reference] speed) and omega_alpha [rad/s]");
    if (has_speed_index) {
      speed_index_ = keys::speed_index.read(p);
      const double U = ctx.reference.require(ctx.reference.speed, "speed", who + " with speed_index");
      if (!(U > 0)) throw keys::speed_index.error(p, "needs a free-stream [reference] speed > 0");
      omega_alpha_ = U / (b_ * speed_index_ * std::sqrt(params_.mass_ratio));
      // The same range as a given omega_alpha: a derived one outside it (a speed of 1e-300 m/s)
      // would make every time scale of the run degenerate.
      if (!(omega_alpha_ >= omega_alpha_range.lo && omega_alpha_ <= omega_alpha_range.hi))
        throw keys::speed_index.error(p, "with [reference] speed = " + str(U) + " m/s and semichord " + str(b_) +
                                             " m gives omega_alpha = " + str(omega_alpha_) + " rad/s, outside [" +
                                             str(omega_alpha_range.lo) + ", " + str(omega_alpha_range.hi) + "]");
    } else {
      omega_alpha_ = keys::omega_alpha.read(p);
      const double U = std::isnan(ctx.reference.speed) ? 0.0 : ctx.reference.speed;
      speed_index_ = U / (b_ * omega_alpha_ * std::sqrt(params_.mass_ratio));
    }
    total_mass_ = params_.mass_ratio * std::numbers::pi * rho_ * b_ * b_;
    if (!with_fuel_)
      section_ = Section(params_, SectionScales{b_, omega_alpha_, total_mass_ / params_.fuel_mass_factor});
    fuel_mass_factor_ = params_.fuel_mass_factor;

    initial_.q = Section::Vector(keys::initial_h.read(p), keys::initial_alpha_deg.read(p) * degree);
    initial_.v = Section::Vector(keys::initial_h_rate.read(p), keys::initial_alpha_rate.read(p));
    limit_alpha_ = keys::limit_alpha_deg.read(p) * degree;
    limit_h_ = keys::limit_h.read(p);
    elastic_axis_ = std::isnan(ctx.reference.elastic_axis) ? 0.0 : ctx.reference.elastic_axis;
    if (const std::optional<double> density = keys::fuel_density.read_optional(p)) fuel_density_ = *density;
    section_where_ = p.where(keys::section_properties.name);
    ctx.log->info("omega_alpha = " + str(omega_alpha_) + " rad/s, V_f = " + str(speed_index_) +
                  (with_fuel_ ? std::string(", mu, x_alpha, r_alpha^2 of structure plus fuel at rest")
                              : ", dry mass = " + str(section_.scales().dry_mass) + " kg/m"));
  }

  // The fuel at rest: with section_properties = "with_fuel" it fixes the dry section; with the
  // loaded equilibrium its weight is balanced by the springs' preload.
  void carry_fuel(const std::vector<MassProperties>& fuel) override {
    double mass = 0, moment_x = 0, inertia = 0;
    for (const MassProperties& f : fuel) {
      const bool needed = with_fuel_ || (loaded_ && gravity_ != 0);
      if (!f.known()) {
        if (needed)
          throw InputError(
              section_where_, std::string("[structure] ") + pitch_plunge::keys::section_properties.name,
              "a fuel plugin of this case does not report its mass at rest (Fuel::mass_at_rest), which " +
                  std::string(with_fuel_ ? "section_properties = \"with_fuel\"" : "equilibrium = \"loaded\"") +
                  " needs");
        continue;
      }
      mass += f.mass;
      moment_x += f.mass * f.x;
      inertia += f.inertia;
      if (f.density > 0 && std::isnan(fuel_density_)) fuel_density_ = f.density;
    }
    fuel_mass_ = mass;
    // The preload that balances the fuel's weight at rest: its weight acts at the fuel's centre of
    // mass (moment_about of (0, -m g) at arm x is m g x, nose-up).
    if (loaded_) preload_ = Loads{0, mass * gravity_, -moment_x * gravity_};
    if (!with_fuel_) return;
    if (!(mass < total_mass_)) {
      std::ostringstream s;
      s << "the fuel's mass " << mass << " kg/m is not less than the total mass mu pi rho b^2 = " << total_mass_
        << " kg/m that section_properties = \"with_fuel\" makes mass_ratio";
      throw InputError(section_where_, std::string("[structure] ") + typical_section::keys::mass_ratio.name, s.str());
    }
    const FuelledSection f = fuelled_matrices(params_, total_mass_, b_, mass, moment_x, inertia);
    if (!(f.matrices.r_alpha_sq > f.matrices.x_alpha * f.matrices.x_alpha)) {
      std::ostringstream s;
      s << "the dry section left after taking out the fuel (" << mass << " kg/m at x = " << moment_x / mass
        << " m) has r_alpha^2 = " << f.matrices.r_alpha_sq
        << " <= x_alpha^2 = " << f.matrices.x_alpha * f.matrices.x_alpha
        << ": no positive-definite mass matrix; less fuel, or a tank nearer the elastic axis";
      throw InputError(section_where_, std::string("[structure] ") + typical_section::keys::radius_of_gyration_sq.name,
                       s.str());
    }
    section_ = Section(f.matrices, SectionScales{b_, omega_alpha_, f.dry_mass});
    fuel_mass_factor_ = f.fuel_mass_factor;
    dry_ = f.matrices;
    std::ostringstream s;
    s << "totals with fuel at rest: mu = " << params_.mass_ratio << ", x_alpha = " << params_.static_imbalance
      << ", r_alpha^2 = " << params_.radius_of_gyration_sq << "; fuel " << mass << " kg/m (" << 100 * mass / total_mass_
      << " % of the total); dry section: x_alpha = " << dry_.x_alpha << ", r_alpha^2 = " << dry_.r_alpha_sq
      << " (of the dry mass " << f.dry_mass << " kg/m), f_s = " << fuel_mass_factor_;
    log_->info(s.str());
  }

  void parameters(ScalarSink& out) const override {
    out.add("speed_index", speed_index_);
    out.add("omega_alpha", omega_alpha_);
    out.add("mass_ratio", params_.mass_ratio);
    out.add("fuel_mass_factor", fuel_mass_factor_);
    out.add("dry_mass", section_.scales().dry_mass);
    out.add("dry_static_imbalance", with_fuel_ ? dry_.x_alpha : params_.static_imbalance);
    out.add("dry_radius_of_gyration_sq", with_fuel_ ? dry_.r_alpha_sq : params_.radius_of_gyration_sq);
    if (fuel_mass_ > 0) out.add("fuel_mass_fraction", fuel_mass_ / total_mass_);
    // The paper's fuel groups (section 4): k_sl = sqrt(w_a^2 b / g), mu_f = (m_d + m_f)/(pi rho_f b^2),
    // slosh index S_f = 1 / (k_sl sqrt(mu_f)).
    if (gravity_ > 0) {
      const double k_sl = std::sqrt(omega_alpha_ * omega_alpha_ * b_ / gravity_);
      out.add("slosh_frequency", k_sl);
      if (!std::isnan(fuel_density_)) {
        const double mu_f = total_mass_ / (std::numbers::pi * fuel_density_ * b_ * b_);
        out.add("fuel_mass_ratio", mu_f);
        out.add("slosh_index", 1.0 / (k_sl * std::sqrt(mu_f)));
      }
    }
  }

  Motion initial_motion() const override { return section_.to_motion(initial_); }

  Motion initialize(const Loads& loads0) override {
    committed_ = trial_ = section_.with_consistent_acceleration(initial_, loads0 + preload_);
    return section_.to_motion(committed_);
  }

  Motion advance(double t, double dt, const Loads& loads_end) override {
    trial_ = section_.step(committed_, dt, loads_end + preload_);
    // A linear section pitched past the limit is no longer a model of anything (a flutter run
    // above the boundary grows without bound): stop with a diagnostic rather than write garbage.
    if (!(std::abs(trial_.q(1)) <= limit_alpha_) || !(std::abs(trial_.q(0)) <= limit_h_)) {
      std::ostringstream s;
      s << "the section left the range of the linear model at t = " << t + dt << " s: alpha = " << trial_.q(1) / degree
        << " deg, h = " << trial_.q(0) << " semichords (limits " << pitch_plunge::keys::limit_alpha_deg.name << " = "
        << limit_alpha_ / degree << ", " << pitch_plunge::keys::limit_h.name << " = " << limit_h_ << ")";
      throw Unstable(s.str());
    }
    return section_.to_motion(trial_);
  }

  void commit() override { committed_ = trial_; }

  double reference_period() const override { return 2 * std::numbers::pi / omega_alpha_; }

  // As configured: the dry section with f_s by hand, or, with section_properties = "with_fuel",
  // the section whose fuel carry_fuel has taken out. Before carry_fuel (sloshwing flutter loads no
  // fuel plugin) a "with_fuel" section is the total system with its fuel frozen, f_s = 1.
  LinearSection linear_section() const override {
    return (with_fuel_ && fuel_mass_ > 0) ? dry_.linear(params_.mass_ratio, fuel_mass_factor_)
                                          : SectionMatrices::of(params_).linear(params_.mass_ratio, fuel_mass_factor_);
  }

  void scalars(ScalarSink& out) const override {
    out.add("h", committed_.q(0));
    out.add("alpha", committed_.q(1));
    out.add("h_rate", committed_.v(0));              // dh/dtau
    out.add("alpha_rate", committed_.v(1));          // dalpha/dtau
    out.add("energy", section_.energy(committed_));  // non-dimensional, in units of m_d b^2 w_a^2
  }

  // The chord line and the elastic axis, moving with the section.
  void fields(FieldSink& out) const override {
    const Motion m = section_.to_motion(committed_);
    const double b = section_.scales().semichord;
    Dataset d;
    const auto le = body_point(m, -b * (1 + elastic_axis_), 0), te = body_point(m, b * (1 - elastic_axis_), 0);
    d.add_point(le.x, le.y);
    d.add_point(te.x, te.y);
    d.add_point(m.x, m.y);
    d.add_cell(CellShape::polyline, {0, 1});
    d.add_cell(CellShape::vertex, {2});
    out.add("section", std::move(d));
  }

  void save_state(StateStore& s) const override { Section::Integrator::save(s, committed_); }
  void load_state(const StateStore& s) override { committed_ = trial_ = Section::Integrator::load(s); }

 private:
  SectionParameters params_;  // as the case gives them
  const Log* log_ = nullptr;
  SourceLocation section_where_;
  bool with_fuel_ = *keys::section_properties.fallback, loaded_ = *keys::equilibrium.fallback;
  double b_ = 0, rho_ = 0, gravity_ = 0, omega_alpha_ = 0, total_mass_ = 0;
  double fuel_mass_ = 0, fuel_mass_factor_ = SectionParameters{}.fuel_mass_factor;
  double fuel_density_ = std::numeric_limits<double>::quiet_NaN();  // for S_f: the fuel's, or fuel_density
  SectionMatrices dry_;  // with_fuel: the dry section derived from the totals
  Loads preload_;        // the springs' preload that balances the fuel's weight at rest
  Section section_;
  Section::State initial_, committed_, trial_;
  double speed_index_ = 0, elastic_axis_ = 0;
  double limit_alpha_ = 0, limit_h_ = 0;  // [rad], [semichords]
};

}  // namespace
}  // namespace sloshwing::pitch_plunge

SLOSHWING_PLUGIN(sloshwing::pitch_plunge::PitchPlunge, "pitch_plunge", "1.0")

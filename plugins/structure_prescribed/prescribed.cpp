// Structure plugin "prescribed": the body moves as a given function of time, whatever the loads
// (forced-motion scenes: a tank swayed harmonically, an aerofoil pitched about a point).
//   kind = "fixed"     the body stays at rest in its reference position
//   kind = "harmonic"  pitch theta(t) = mean + amplitude sin(w t), plunge and sway of the pivot
//                      y_p(t) = A_y sin(w t + phase_y), x_p(t) = A_x sin(w t + phase_x)
// The pivot is a point fixed in the body (body coordinates [m] from the reference point); the
// reference point's motion follows from it: T = p + s(t) - R(theta) p. Its keys are in
// prescribed_keys.hpp.
#include "prescribed_keys.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing::prescribed {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

class Prescribed final : public Structure {
 public:
  static sloshwing::KeyList keys() { return prescribed::keys::declared.list(); }

  void configure(const Params& p, const Context& ctx) override {
    harmonic_ = keys::kind.read(p);
    if (!harmonic_) return;
    const bool has_f = keys::frequency.given(p), has_k = keys::reduced_frequency.given(p);
    if (has_f == has_k)
      throw keys::frequency.error(p, "give exactly one of frequency [Hz] and reduced_frequency (k = w b / U)");
    if (has_f) {
      omega_ = 2 * std::numbers::pi * keys::frequency.read(p);
    } else {
      const std::string who = "structure plugin 'prescribed' with reduced_frequency";
      const double k = keys::reduced_frequency.read(p);
      const double U = ctx.reference.require(ctx.reference.speed, "speed", who);
      const double b = ctx.reference.require(ctx.reference.semichord, "semichord", who);
      if (!(U > 0)) throw keys::reduced_frequency.error(p, "needs a free-stream [reference] speed > 0");
      omega_ = k * U / b;
    }
    pitch_mean_ = keys::pitch_mean_deg.read(p) * degree;
    pitch_amplitude_ = keys::pitch_amplitude_deg.read(p) * degree;
    plunge_amplitude_ = keys::plunge_amplitude.read(p);
    sway_amplitude_ = keys::sway_amplitude.read(p);
    plunge_phase_ = keys::plunge_phase_deg.read(p) * degree;
    sway_phase_ = keys::sway_phase_deg.read(p) * degree;
    if (const std::optional<std::vector<double>> pivot = keys::pivot.read_optional(p)) {
      if (pivot->size() != 2) throw keys::pivot.error(p, "expected [x, y] in metres");
      px_ = (*pivot)[0];
      py_ = (*pivot)[1];
    }
  }

  Motion initial_motion() const override { return at(0); }
  Motion initialize(const Loads&) override { return at(0); }
  Motion advance(double t, double dt, const Loads&) override { return at(t + dt); }
  void commit() override {}
  bool prescribed() const override { return true; }
  double reference_period() const override {
    if (!harmonic_) throw NotProvided("kind = \"fixed\" has no period; give [simulation] dt and end_time");
    return 2 * std::numbers::pi / omega_;
  }
  // Stateless: the motion is a function of time, and time is the core's.
  void save_state(StateStore&) const override {}
  void load_state(const StateStore&) override {}

 private:
  Motion at(double t) const {
    Motion m;
    if (!harmonic_) return m;
    const double w = omega_, s = std::sin(w * t), c = std::cos(w * t);
    m.theta = pitch_mean_ + pitch_amplitude_ * s;
    m.omega = pitch_amplitude_ * w * c;
    m.alpha = -pitch_amplitude_ * w * w * s;
    // Pivot translation s(t) and its derivatives.
    const double sy = plunge_amplitude_ * std::sin(w * t + plunge_phase_),
                 sx = sway_amplitude_ * std::sin(w * t + sway_phase_);
    const double vy = plunge_amplitude_ * w * std::cos(w * t + plunge_phase_),
                 vx = sway_amplitude_ * w * std::cos(w * t + sway_phase_);
    // The pivot, at p + s(t), is the reference point plus the rotated arm r = R(theta) p; its
    // velocity and acceleration are those of a body point (see body_point), which fixes the
    // reference point's.
    const Arm r = rotate_nose_up(m.theta, px_, py_);
    m.x = px_ + sx - r.x;
    m.y = py_ + sy - r.y;
    m.vx = vx - m.omega * r.y;
    m.vy = vy + m.omega * r.x;
    m.ax = -w * w * sx - m.alpha * r.y + m.omega * m.omega * r.x;
    m.ay = -w * w * sy + m.alpha * r.x + m.omega * m.omega * r.y;
    return m;
  }

  bool harmonic_ = false;
  double omega_ = 0, pitch_mean_ = 0, pitch_amplitude_ = 0, plunge_amplitude_ = 0, sway_amplitude_ = 0;
  double plunge_phase_ = 0, sway_phase_ = 0, px_ = 0, py_ = 0;
};

}  // namespace
}  // namespace sloshwing::prescribed

SLOSHWING_PLUGIN(sloshwing::prescribed::Prescribed, "prescribed", "1.0")

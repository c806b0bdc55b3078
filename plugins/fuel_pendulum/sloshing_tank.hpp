#pragma once
// The equivalent mechanical model (rectangular_tank_modes.hpp) of the liquid in a tank carried by
// the body, in motion: each retained mode's mass slides along the tank floor direction on a
// spring, driven by the tank's motion; the rest of the liquid rides rigidly with the tank.
//
// Mode n's displacement u_n (from its rest point P_n, along the tank's x axis t) obeys
//   u_n'' + 2 zeta omega_n u_n' + omega_n^2 u_n = (g_vec - a_P) . t,
// where a_P is the inertial acceleration of P_n: the tank's acceleration and the component of
// gravity along its floor, which a tilted tank has (this is how the modes respond to pitch). The
// modes are independent, each integrated with Newmark-beta (gamma = 1/2, beta = 1/4): second
// order, unconditionally stable and, undamped, energy-conserving.
//
// Loads: each mass's F = m (g_vec - a), M = r x F; a mode mass accelerates at a_P + u_n'' t, so
// the force it passes along t is exactly its spring and damper force; the fixed mass also has its
// inertia I_0. Linear in the slosh (products of u_n with the body's rates are left out, as in the
// theory the model comes from); exact in the body's motion.
#include <sloshwing/toolkit/fuel_tank.hpp>
#include <sloshwing/toolkit/newmark.hpp>
#include "mass_loads.hpp"
#include "rectangular_tank_modes.hpp"

#include <sloshwing/sloshwing.hpp>

#include <cmath>
#include <vector>

namespace sloshwing::fuel_pendulum {

class SloshingTank {
 public:
  using Integrator = NewmarkLinear<1>;  // one mode, per unit of its mass
  using ModeState = Integrator::State;
  using State = std::vector<ModeState>;

  SloshingTank() = default;
  SloshingTank(const RectangularTank& tank, const EquivalentModel& model, double damping_ratio, double gravity)
      : tank_(tank), model_(model), gravity_(gravity) {
    for (const auto& mode : model_.modes)
      modes_.emplace_back(Integrator::Matrix(1.0), Integrator::Matrix(2 * damping_ratio * mode.omega),
                          Integrator::Matrix(mode.omega * mode.omega));
  }

  // Body coordinates of mode i's rest point and of the fixed mass.
  double mode_height(std::size_t i) const { return tank_.surface() + model_.modes[i].height; }
  double fixed_height() const { return tank_.surface() + model_.fixed_height; }

  // (g_vec - a_P) . t per unit mass, for mode i at body motion m.
  double modal_forcing(std::size_t i, const Motion& m) const {
    const Vector2 a = point_acceleration(m, tank_.center_x, mode_height(i));
    const Vector2 t = rotated(m.theta, 1, 0);  // the tank's x axis, along which the modes move
    return -gravity_ * t.y - (a.x * t.x + a.y * t.y);
  }

  // Liquid at rest relative to the tank with a level free surface (each mode in equilibrium under
  // its forcing), plus an initial displacement of mode 1 [m].
  State at_rest(const Motion& m, double mode1_displacement) const {
    State s(modes_.size());
    for (std::size_t i = 0; i < modes_.size(); ++i) {
      const double f = modal_forcing(i, m);
      s[i].q(0) = f / modes_[i].stiffness()(0, 0) + (i == 0 ? mode1_displacement : 0.0);
      s[i].a = modes_[i].acceleration(s[i].q, s[i].v, Integrator::Vector(f));
    }
    return s;
  }

  // From state s over the coupled step, substep by substep, each seeing the body's pose
  // interpolated within the step.
  State advance(State s, const Step& step) const {
    for (int k = 1; k <= step.substeps; ++k) {
      const Motion body = step.motion_after_substep(k);
      for (std::size_t i = 0; i < modes_.size(); ++i)
        s[i] = modes_[i].step(s[i], step.substep_dt(), Integrator::Vector(modal_forcing(i, body)));
    }
    return s;
  }

  Loads loads(const State& s, const Motion& m) const {
    const double cx = tank_.center_x;
    Loads total = mass_load(model_.fixed_mass, model_.fixed_inertia, rotated(m.theta, cx, fixed_height()),
                            point_acceleration(m, cx, fixed_height()), gravity_, m.alpha);
    const Vector2 t = rotated(m.theta, 1, 0);  // the tank's x axis
    for (std::size_t i = 0; i < modes_.size(); ++i) {
      const double u = s[i].q(0), u_acc = s[i].a(0);
      Vector2 a = point_acceleration(m, cx, mode_height(i));
      a.x += u_acc * t.x;
      a.y += u_acc * t.y;
      total += mass_load(model_.modes[i].mass, 0.0, rotated(m.theta, cx + u, mode_height(i)), a, gravity_, m.alpha);
    }
    return total;
  }

  // Kinetic energy of the mode masses relative to the tank plus their spring energy [J/m].
  double slosh_energy(const State& s) const {
    double e = 0;
    for (std::size_t i = 0; i < modes_.size(); ++i) e += model_.modes[i].mass * modes_[i].energy(s[i]);
    return e;
  }

  // Free-surface height above the undisturbed level at x from the tank's centre [m], in the tank's
  // frame, from the retained modes: eta = sum_n 4 (-1)^(n+1) tanh(k_n h) / (L k_n) u_n sin(k_n x).
  // (Mode n displaced by u_n moves the liquid's centre of mass as m_n u_n / m_f.)
  double surface_elevation(const State& s, double x) const {
    double eta = 0;
    for (std::size_t i = 0; i < modes_.size(); ++i) {
      const auto& mode = model_.modes[i];
      const double sign = mode.n % 2 == 1 ? 1.0 : -1.0;
      eta += sign * 4 * std::tanh(mode.wavenumber * tank_.depth) / (tank_.width * mode.wavenumber) * s[i].q(0) *
             std::sin(mode.wavenumber * x);
    }
    return eta;
  }

  const RectangularTank& tank() const { return tank_; }
  const EquivalentModel& model() const { return model_; }
  std::size_t mode_count() const { return modes_.size(); }

 private:
  RectangularTank tank_;
  EquivalentModel model_;
  double gravity_ = 0;
  std::vector<Integrator> modes_;
};

}  // namespace sloshwing::fuel_pendulum

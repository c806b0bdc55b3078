#pragma once
// A rigid box swinging about a fixed hinge (the hinged sloshing box of Hall et al. 2015, section
// 5.3.2): one rotation theta, nose-up positive (clockwise, see sloshwing/motion.hpp), about the
// hinge, which is the body's reference point. Per unit span, SI:
//
//   I_h theta'' = M_z + G(theta) - c theta' + F
//
//   I_h       inertia of the dry box about the hinge [kg m^2/m]
//   M_z       moment of the other models' loads about the hinge (the fuel's) [N m/m]
//   G(theta)  moment of the dry box's weight about the hinge: m g at the rotated CG arm
//   c         viscous bearing damping [N m s/rad per m]
//   F         Coulomb bearing friction, set-valued: F = -M_c sign(theta') while the box slides,
//             any |F| <= M_c while it sticks
//
// Time integration: Newmark-beta with gamma = 1/2, beta = 1/4 (average acceleration), the
// equation taken at the end of the step. Gravity makes it nonlinear, and friction makes it
// set-valued; both are solved exactly per step rather than linearised:
//   - The residual f(a) = I_h a + c w(a) - G(theta(a)) - M_z, with theta(a) and w(a) the Newmark
//     updates, increases with the new acceleration a whenever dt < T_dry / pi (checked), so the
//     step has exactly one solution of 0 in f(a) + M_c Sign(w(a)).
//   - Stick: if the acceleration a0 that brings the rate to zero at the end of the step satisfies
//     |f(a0)| <= M_c, friction can hold the box, and it ends the step at rest. A stuck box has no
//     acceleration, so the state's acceleration is then set to zero (the integrator restarts from
//     rest, as after an event) instead of Newmark's a0, which would otherwise flip sign at every
//     step while stuck.
//   - Slip: otherwise the rate at the end has the sign opposite to f(a0), F = sign(f(a0)) M_c is
//     constant over the step, and f(a) = F is solved by Newton's method kept inside a bracket that
//     bounds the weight's moment (bisection when a Newton step leaves it).
// Without friction and damping the discrete energy is not conserved exactly (the weight's moment
// is nonlinear), but its error is bounded and of order (omega dt)^2; there is no drift.
#include <sloshwing/context.hpp>
#include <sloshwing/motion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sloshwing::hinged_box {

struct BoxParameters {
  double dry_mass = 1;                         // m [kg/m]
  double cg_x = 0, cg_y = -1;                  // CG of the dry box from the hinge, body coordinates [m]
  double inertia_about_hinge = 1;              // I_h = I_cg + m |cg|^2 [kg m^2/m]
  double gravity = ReferenceScales{}.gravity;  // [m/s^2], acting in -y: the case's [reference] gravity
  double viscous_damping = 0;                  // c [N m s/rad per m]
  double friction_moment = 0;                  // M_c [N m/m]
};

struct BoxState {
  double theta = 0, omega = 0, alpha = 0;  // [rad, rad/s, rad/s^2], nose-up
  double friction = 0;                     // Coulomb moment on the box at this instant [N m/m], nose-up
};

// Energy dissipated in the bearing over one step (positive when dissipated) [J/m].
struct StepWork {
  double friction = 0, viscous = 0;
};

class HingedBox {
 public:
  static constexpr double gamma = 0.5, beta = 0.25;

  HingedBox() = default;
  explicit HingedBox(const BoxParameters& p) : p_(p) {
    if (!(p.dry_mass > 0) || !(p.inertia_about_hinge > 0))
      throw std::invalid_argument("the dry mass and the inertia about the hinge must be positive");
    if (p.inertia_about_hinge < p.dry_mass * cg_distance_sq() * (1 - 1e-12))
      throw std::invalid_argument("the inertia about the hinge is below m |cg|^2 (a negative inertia about the CG)");
  }

  const BoxParameters& parameters() const { return p_; }
  double cg_distance() const { return std::sqrt(cg_distance_sq()); }
  // m g |cg|: the largest moment the weight can exert, and the small-oscillation stiffness [N m/rad per m].
  double weight_moment_scale() const { return p_.dry_mass * p_.gravity * cg_distance(); }

  // Nose-up moment of the dry weight (0, -m g) at the CG about the hinge, at pitch theta.
  double gravity_moment(double theta) const {
    const Arm r = rotate_nose_up(theta, p_.cg_x, p_.cg_y);
    return moment_about(r.x, r.y, 0.0, -p_.dry_mass * p_.gravity);
  }
  // dG/dtheta: the arm's x turns into its y as the box pitches (d r_x / d theta = r_y).
  double gravity_moment_slope(double theta) const {
    return p_.dry_mass * p_.gravity * rotate_nose_up(theta, p_.cg_x, p_.cg_y).y;
  }

  // The angle at which the CG hangs straight below the hinge.
  double equilibrium_angle() const { return std::atan2(p_.cg_x, -p_.cg_y); }
  // Period of small oscillations of the dry box about that equilibrium, 2 pi sqrt(I_h / (m g d)).
  double small_oscillation_period() const {
    const double k = weight_moment_scale();
    if (!(k > 0)) throw std::domain_error("no gravity restoring moment (CG on the hinge, or no gravity)");
    return 2 * std::numbers::pi * std::sqrt(p_.inertia_about_hinge / k);
  }
  // Newmark's residual f(a) increases with a (one solution per step) for dt below this.
  double largest_step() const {
    const double k = weight_moment_scale();
    return k > 0 ? std::sqrt(p_.inertia_about_hinge / (beta * k)) : INFINITY;
  }

  // Kinetic energy about the hinge plus the weight's potential energy, zero at rest hanging.
  double energy(const BoxState& s) const {
    const double cg_height = rotate_nose_up(s.theta, p_.cg_x, p_.cg_y).y;
    return 0.5 * p_.inertia_about_hinge * s.omega * s.omega + p_.dry_mass * p_.gravity * (cg_height + cg_distance());
  }

  // The state at (theta, omega) under the moment mz with the acceleration the equation gives. At
  // rest, friction holds the box if it can; otherwise it opposes the way the box starts to move.
  BoxState with_consistent_acceleration(double theta, double omega, double mz) const {
    BoxState s{theta, omega, 0, 0};
    const double drive = mz + gravity_moment(theta) - p_.viscous_damping * omega;
    if (omega != 0) {
      s.friction = -std::copysign(p_.friction_moment, omega);
    } else if (std::abs(drive) <= p_.friction_moment) {
      s.friction = -drive;
    } else {
      s.friction = -std::copysign(p_.friction_moment, drive);
    }
    s.alpha = (drive + s.friction) / p_.inertia_about_hinge;
    return s;
  }

  // One step of dt from s under the moment mz_end at the end of the step.
  BoxState step(const BoxState& s, double dt, double mz_end) const {
    if (!(dt > 0) || !(dt < largest_step()))
      throw std::domain_error("time step outside (0, T_dry / pi): the Newmark residual is then not monotonic");
    const Predictor pr{s.theta + dt * s.omega + (0.5 - beta) * dt * dt * s.alpha, s.omega + (1 - gamma) * dt * s.alpha,
                       dt};
    const double mc = p_.friction_moment;
    if (mc > 0) {
      const double a0 = -pr.omega / (gamma * dt);
      const double f0 = residual(pr, a0, mz_end);
      if (std::abs(f0) <= mc) {
        BoxState stuck{pr.theta + beta * dt * dt * a0, 0.0, 0.0, 0.0};
        stuck.friction = std::clamp(-(mz_end + gravity_moment(stuck.theta)), -mc, mc);
        return stuck;
      }
      return slide(pr, mz_end, std::copysign(mc, f0), s.alpha);
    }
    return slide(pr, mz_end, 0.0, s.alpha);
  }

  // Energy the bearing dissipates from a to b: the trapezoidal averages of its moments times the
  // rotation, which is what Newmark-beta's energy balance charges them.
  StepWork dissipation(const BoxState& a, const BoxState& b) const {
    const double turn = b.theta - a.theta;
    return {-0.5 * (a.friction + b.friction) * turn, 0.5 * p_.viscous_damping * (a.omega + b.omega) * turn};
  }

 private:
  // The parts of the new angle and rate that do not depend on the new acceleration.
  struct Predictor {
    double theta, omega, dt;
  };

  double cg_distance_sq() const { return p_.cg_x * p_.cg_x + p_.cg_y * p_.cg_y; }

  double residual(const Predictor& pr, double a, double mz) const {
    const double theta = pr.theta + beta * pr.dt * pr.dt * a, omega = pr.omega + gamma * pr.dt * a;
    return p_.inertia_about_hinge * a + p_.viscous_damping * omega - gravity_moment(theta) - mz;
  }
  double residual_slope(const Predictor& pr, double a) const {
    const double theta = pr.theta + beta * pr.dt * pr.dt * a;
    return p_.inertia_about_hinge + gamma * pr.dt * p_.viscous_damping -
           beta * pr.dt * pr.dt * gravity_moment_slope(theta);
  }

  // Solves f(a) = friction for a, the friction moment constant over the step.
  BoxState slide(const Predictor& pr, double mz, double friction, double guess) const {
    // |G| <= m g |cg| bounds the root: (I_h + gamma dt c) a = friction + mz - c w_p + G.
    const double lead = p_.inertia_about_hinge + gamma * pr.dt * p_.viscous_damping;
    const double centre = (friction + mz - p_.viscous_damping * pr.omega) / lead, spread = weight_moment_scale() / lead;
    double lo = centre - spread, hi = centre + spread;
    double a = std::clamp(guess, lo, hi);
    const double scale =
        std::abs(mz) + std::abs(friction) + weight_moment_scale() + p_.inertia_about_hinge * std::abs(a);
    for (int k = 0; k < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++k) {
      const double r = residual(pr, a, mz) - friction;
      if (std::abs(r) <= 1e-15 * scale) break;
      (r > 0 ? hi : lo) = a;
      const double newton = a - r / residual_slope(pr, a);
      a = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
    }
    return {pr.theta + beta * pr.dt * pr.dt * a, pr.omega + gamma * pr.dt * a, a, friction};
  }

  BoxParameters p_;
};

}  // namespace sloshwing::hinged_box

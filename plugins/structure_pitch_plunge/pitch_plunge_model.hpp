#pragma once
// The 2-DOF pitch-plunge typical section of Isogai (1979) integrated in time; its parameters and
// matrices are the toolkit's (sloshwing/toolkit/typical_section.hpp), in the form of Hall et al.
// (2015), Eqs. 21-22:
//
//   [1  x_a ] {h}''   + f_s [(w_h/w_a)^2  0   ] {h}   = {F_h}
//   [x_a r_a^2] {a}''        [0          r_a^2] {a}     {F_a}
//
// tau = w_a t, h = plunge / b, POSITIVE DOWN; alpha nose-up. The mass matrix is normalised by the
// dry mass m_d; with fuel, f_s = (m_d + m_f) / m_d scales the stiffness, because the mass ratio
// mu and the speed index V_f = U / (b w_a sqrt(mu)) refer to the total mass m_d + m_f.
// The forcing comes from the SI loads at the coupling interface (lift Fy up, moment Mz nose-up
// about the elastic axis):  F_h = -Fy / (m_d b w_a^2),  F_a = Mz / (m_d b^2 w_a^2).
// For aerodynamic loads this is exactly f_s (V_f^2/pi) {-C_l, 2 C_m} with C_m on the chord 2b.
#include <sloshwing/motion.hpp>
#include <sloshwing/toolkit/newmark.hpp>
#include <sloshwing/toolkit/typical_section.hpp>

#include <array>
#include <cmath>

namespace sloshwing::pitch_plunge {

// The section's parameters and matrices are the toolkit's (sloshwing/toolkit/typical_section.hpp),
// shared with the p-k flutter solver through Structure::linear_section.
using sloshwing::FuelledSection;
using sloshwing::SectionMatrices;
using sloshwing::SectionParameters;

// Dimensional scales of the section.
struct SectionScales {
  double semichord;    // b [m]
  double omega_alpha;  // w_a [rad/s]
  double dry_mass;     // m_d [kg/m]
};

class Section {
 public:
  using Integrator = NewmarkLinear<2>;
  using Vector = Integrator::Vector;
  using State = Integrator::State;  // q = (h, alpha), derivatives with respect to tau

  Section() = default;
  Section(const SectionParameters& p, const SectionScales& s) : Section(SectionMatrices::of(p), s) {}
  Section(const SectionMatrices& p, const SectionScales& s) : scales_(s) {
    // The matrices as the toolkit states them (mass ratio and f_s do not enter the equations).
    const LinearSection q = p.linear(0, 1);
    const auto matrix = [](const std::array<double, 4>& a) {
      Integrator::Matrix m;
      m << a[0], a[1], a[2], a[3];
      return m;
    };
    integrator_ = Integrator(matrix(q.mass), matrix(q.damping), matrix(q.stiffness));
  }

  Vector forcing(const Loads& l) const {
    const double b = scales_.semichord, w = scales_.omega_alpha, m = scales_.dry_mass;
    return Vector(-l.fy / (m * b * w * w), l.mz / (m * b * b * w * w));
  }

  Motion to_motion(const State& s) const {
    const double b = scales_.semichord, w = scales_.omega_alpha;
    Motion m;
    m.y = -b * s.q(0);
    m.theta = s.q(1);
    m.vy = -b * w * s.v(0);
    m.omega = w * s.v(1);
    m.ay = -b * w * w * s.a(0);
    m.alpha = w * w * s.a(1);
    return m;
  }

  State with_consistent_acceleration(State s, const Loads& loads) const {
    s.a = integrator_.acceleration(s.q, s.v, forcing(loads));
    return s;
  }

  State step(const State& s, double dt_seconds, const Loads& loads_end) const {
    return integrator_.step(s, dt_seconds * scales_.omega_alpha, forcing(loads_end));
  }

  double energy(const State& s) const { return integrator_.energy(s); }
  const Integrator& integrator() const { return integrator_; }
  const SectionScales& scales() const { return scales_; }

 private:
  SectionScales scales_{1, 1, 1};
  Integrator integrator_;
};

}  // namespace sloshwing::pitch_plunge

#pragma once
// Where the section is and what its loads are, in the SDK's terms. The sign conventions of the
// plugin live here and nowhere else.
//
// Solver units: lengths in chords c = 2b, velocities in free-stream speeds of sound a, time in c/a,
// density in free-stream densities rho, pressure and stress in rho a^2 (see gas.hpp).
//
// Body frame (the SDK's section frame): origin at the elastic axis, chord along x, leading edge at
// x = -b(1 + a), trailing edge at x = b(1 - a), free stream in +x. In chords the grid's chordwise
// coordinate xi (0 at the leading edge, 1 at the trailing edge) sits at x = xi - (1 + a)/2.
//
// Pitch: the SDK's theta is nose-up, and so is the alpha of the structure plugins and of aero_linear.
// With the leading edge at -x, lifting the nose is a CLOCKWISE turn in the (x right, y up) plane,
// so the grid turns by -theta and spins at -omega; the translation of the elastic axis is the
// Motion's (x, y).
//
// Loads: fx along +x (drag), fy up (lift: the free stream is along x), mz nose-up about the
// elastic axis, i.e. clockwise, minus the counter-clockwise moment.
#include "gas.hpp"

#include <sloshwing/motion.hpp>

#include <cmath>

namespace sloshwing::aero_euler {

struct ReferenceFlow {
  double density = 1.225;    // [kg/m^3]
  double sound_speed = 340;  // [m/s]
  double semichord = 1;      // b [m]
  double mach = 0.5;         // U / a
  double elastic_axis = 0;   // a [semichords aft of mid-chord]

  double chord() const { return 2 * semichord; }
  // Chordwise position of the elastic axis, from the leading edge, in chords.
  double axis_chord_position() const { return 0.5 * (1 + elastic_axis); }
  double to_solver_time(double t) const { return t * sound_speed / chord(); }
};

// The rigid placement of the grid: body point r_b goes to (x, y) + Rot(turn) r_b, and moves with
// (vx, vy) + spin k x (Rot(turn) r_b). All in solver units; turn is counter-clockwise.
struct SectionPose {
  double cos_turn = 1, sin_turn = 0;
  double x = 0, y = 0, vx = 0, vy = 0, spin = 0;

  void rotate(double bx, double by, double& rx, double& ry) const {
    rx = cos_turn * bx - sin_turn * by;
    ry = sin_turn * bx + cos_turn * by;
  }
  // Grid velocity of the point whose rotated arm from the elastic axis is (rx, ry).
  double velocity_x(double, double ry) const { return vx - spin * ry; }
  double velocity_y(double rx, double) const { return vy + spin * rx; }
};

// The pose of the grid for the SDK motion m; `moving = false` drops the rates (steady solutions).
inline SectionPose section_pose(const Motion& m, const ReferenceFlow& f, bool moving) {
  const double c = f.chord(), a = f.sound_speed;
  SectionPose p;
  const double turn = -m.theta;  // nose-up = clockwise (see above)
  p.cos_turn = std::cos(turn);
  p.sin_turn = std::sin(turn);
  p.x = m.x / c;
  p.y = m.y / c;
  if (moving) {
    p.vx = m.vx / a;
    p.vy = m.vy / a;
    p.spin = -m.omega * c / a;
  }
  return p;
}

struct ForceCoefficients {
  double cl = 0, cd = 0, cm = 0;  // on the chord and the free-stream dynamic pressure; cm nose-up about the axis
};

// From the force on the body (inertial x, y) and its counter-clockwise moment about the elastic axis,
// both in solver units per unit span.
inline ForceCoefficients force_coefficients(double force_x, double force_y, double moment_ccw, double mach) {
  const double q = 0.5 * mach * mach;  // dynamic pressure over rho a^2, chord = 1
  return {force_y / q, force_x / q, -moment_ccw / q};
}

// The SDK loads (SI per unit span) of the coefficients: this is the one mapping of the plugin.
inline Loads section_loads(const ForceCoefficients& k, const ReferenceFlow& f) {
  const double speed = f.mach * f.sound_speed, c = f.chord();
  const double q = 0.5 * f.density * speed * speed;
  Loads l;
  l.fx = k.cd * q * c;      // drag, downstream
  l.fy = k.cl * q * c;      // lift, up
  l.mz = k.cm * q * c * c;  // nose-up about the elastic axis
  return l;
}

}  // namespace sloshwing::aero_euler

#pragma once
// The exchange vocabulary of the coupling interface: the motion of a planar rigid body and the
// loads on it. One unit system crosses the interface: SI per unit span, in one inertial frame with
// x downstream (the free stream flows towards +x, so a wing's nose points to -x) and y up.
// Rotations are positive NOSE-UP, which in this frame is CLOCKWISE (seen with x to the right and
// y up): theta, omega, alpha and the moment mz all follow it. body_point() and moment_about()
// below apply the convention; plugins use them instead of writing rotations themselves.
#include <array>
#include <cmath>

namespace sloshwing {

// Pose of the body and its first and second time derivatives at one instant.
// (x, y): displacement of the reference point from its reference position, where the body frame
// and the inertial frame coincide [m];
// theta: rotation about the reference point [rad].
struct Motion {
  double x = 0, y = 0, theta = 0;    // pose
  double vx = 0, vy = 0, omega = 0;  // rates [m/s, rad/s]
  double ax = 0, ay = 0, alpha = 0;  // accelerations [m/s^2, rad/s^2]

  static constexpr int size = 9;
  std::array<double, size> as_array() const { return {x, y, theta, vx, vy, omega, ax, ay, alpha}; }
  static Motion from_array(const std::array<double, size>& a) {
    return {a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]};
  }
  bool finite() const {
    for (double v : as_array())
      if (!std::isfinite(v)) return false;
    return true;
  }
};

// Force on the body per unit span [N/m] and moment about its reference point [N m/m], in the
// inertial frame. Loads from several models add.
struct Loads {
  double fx = 0, fy = 0, mz = 0;

  Loads& operator+=(const Loads& o) {
    fx += o.fx;
    fy += o.fy;
    mz += o.mz;
    return *this;
  }
  friend Loads operator+(Loads a, const Loads& b) { return a += b; }
  bool finite() const { return std::isfinite(fx) && std::isfinite(fy) && std::isfinite(mz); }
};

// Every component interpolated linearly between two instants: s = 0 gives a, s = 1 gives b.
// This is how a subcycling plugin sees the body between two structural states (the tank pose at a
// substep is the linear interpolation of the poses at the ends of the coupled step).
inline Motion interpolate(const Motion& a, const Motion& b, double s) {
  auto x = a.as_array();
  const auto y = b.as_array();
  for (int i = 0; i < Motion::size; ++i) x[i] += s * (y[i] - x[i]);
  return Motion::from_array(x);
}

// The arm of a body-fixed point after the body has pitched nose-up by theta: (bx, by) in body
// coordinates rotated CLOCKWISE by theta (see the convention at the top).
struct Arm {
  double x, y;
};
// The same turn for many points: the cosine and sine of theta taken once.
struct NoseUpRotation {
  explicit NoseUpRotation(double theta) : c(std::cos(theta)), s(std::sin(theta)) {}
  Arm operator()(double bx, double by) const { return {c * bx + s * by, -s * bx + c * by}; }
  double c, s;
};
inline Arm rotate_nose_up(double theta, double bx, double by) { return NoseUpRotation(theta)(bx, by); }

// Where a point fixed in the body is in the inertial frame, its velocity and acceleration. (bx, by)
// are its body-frame coordinates: measured from the reference point, equal to inertial coordinates
// when the motion is zero. For a clockwise rate omega the velocity of the arm r is omega (r_y, -r_x).
struct PointKinematics {
  double x, y, vx, vy, ax, ay;
};
// The same for many points of one body: the cosine and sine of its pitch are taken once (a tank's
// thousands of wall particles are placed at every fuel substep).
class BodyFrame {
 public:
  explicit BodyFrame(const Motion& m) : m_(m), c_(std::cos(m.theta)), s_(std::sin(m.theta)) {}
  Arm arm(double bx, double by) const { return {c_ * bx + s_ * by, -s_ * bx + c_ * by}; }
  PointKinematics point(double bx, double by) const {
    const Arm r = arm(bx, by);
    return {m_.x + r.x,
            m_.y + r.y,
            m_.vx + m_.omega * r.y,
            m_.vy - m_.omega * r.x,
            m_.ax + m_.alpha * r.y - m_.omega * m_.omega * r.x,
            m_.ay - m_.alpha * r.x - m_.omega * m_.omega * r.y};
  }

 private:
  Motion m_;
  double c_, s_;
};
inline PointKinematics body_point(const Motion& m, double bx, double by) { return BodyFrame(m).point(bx, by); }

// Nose-up moment about the reference point of a force (fx, fy) acting at inertial arm (rx, ry):
// a lift ahead of the reference point (rx < 0, fy > 0) pitches the nose up.
inline double moment_about(double rx, double ry, double fx, double fy) { return ry * fx - rx * fy; }

}  // namespace sloshwing

#pragma once
// Toolkit (not part of the versioned interface): the body's motion within a coupled step on a path
// without kinks at the step's ends, for a subcycling load model that wants it instead of
// Step::motion_after_substep's linear interpolation.
//
// Why. Interpolating the pose linearly between the step's ends moves the body at the chord's
// constant speed within each step, so its path turns by a finite amount at every step end: a
// tank's walls jerk once a step. SPH fuel between dynamic wall particles rings acoustically after
// each jerk, and the ringing, summed over the steps and sampled at each step's end, puts a part
// proportional to the tank's jerk into the fuel's load: a damping. Forced to pitch 0.1 deg about
// Isogai's axis at 6.7 rad/s (cases/isogai_tank_forced_pitch.toml, dx 5.7 cm), the fuel's moment at
// the last substep lags the rigid fuel's by a fifth of it, at 40 and at 80 steps a period alike;
// on this path it lags by a thousandth (tests/bench/tank_response.py, docs/study/attractor.md).
// In a coupled scene the path matters far less: there the sampled load's ringing drives the
// structure itself, whose motion then turns at every step's end on either path, and what helps
// is a load that does not sample the ringing (fuel_sph's loads = "step_centred").
//
// The path. Pose (x, y, theta) is the cubic Hermite interpolant of the two ends' poses and rates,
// so pose and rate match both ends and the rate is the pose's own derivative; the acceleration is
// interpolated linearly, as the step gives it. On motion that is cubic in time it is exact.
#include <sloshwing/plugin.hpp>

namespace sloshwing {

// The motion at fraction s of the step (0: step.begin, 1: step.end).
inline Motion smooth_motion_within_step(const Step& step, double s) {
  Motion m = interpolate(step.begin, step.end, s);  // the accelerations, linearly
  const double h = step.dt;
  // Hermite basis: p(s) = h00 p0 + h10 h v0 + h01 p1 + h11 h v1; its rate dp/dt = p'(s) / h.
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  auto pose = [&](double p0, double v0, double p1, double v1) {
    return h00 * p0 + h * (h10 * v0 + h11 * v1) + h01 * p1;
  };
  auto rate = [&](double p0, double v0, double p1, double v1) {
    return (d00 * p0 + d01 * p1) / h + d10 * v0 + d11 * v1;
  };
  const Motion& a = step.begin;
  const Motion& b = step.end;
  m.x = pose(a.x, a.vx, b.x, b.vx);
  m.y = pose(a.y, a.vy, b.y, b.vy);
  m.theta = pose(a.theta, a.omega, b.theta, b.omega);
  m.vx = rate(a.x, a.vx, b.x, b.vx);
  m.vy = rate(a.y, a.vy, b.y, b.vy);
  m.omega = rate(a.theta, a.omega, b.theta, b.omega);
  return m;
}

// The same at the end of substep k (1..step.substeps).
inline Motion smooth_motion_after_substep(const Step& step, int k) {
  return smooth_motion_within_step(step, double(k) / step.substeps);
}

}  // namespace sloshwing

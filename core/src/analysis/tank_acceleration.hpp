#pragma once
// How hard the structure shakes its fuel: the acceleration of a point fixed in the tank (the
// fuel's centre of mass at rest) in units of gravity. The paper ties the turning points of its
// phase plots to the instants "when the acceleration crosses through gravity and slamming is
// likely" (section 7): once the tank's floor accelerates downwards, along its own normal, faster
// than gravity's component there, the fuel's apparent weight points away from the floor and the
// fuel leaves it. `floor_ratio` is that downward acceleration over gravity's component: above 1
// the fuel can lift off.
#include <sloshwing/motion.hpp>

#include <cmath>
#include <filesystem>
#include <vector>

namespace sloshwing::analysis {

struct TankAcceleration {
  double peak_g = 0;            // max |a| / g of the point
  double peak_floor_ratio = 0;  // max of -(a . n) / (g n_y), n the tank's up direction
  double first_lift_off = NAN;  // first time the floor ratio passed 1 [s]; NaN if never
  int lift_offs = 0;            // how many times it passed 1 from below
};

// (bx, by): the point in body coordinates [m]; gravity [m/s^2] > 0.
TankAcceleration tank_acceleration(const std::vector<double>& t, const std::vector<Motion>& motion, double bx,
                                   double by, double gravity);

// From a history.h5 whose /parameters hold fuel.rest_centre_x, fuel.rest_centre_y and
// reference.gravity (written by runs whose fuel plugin reports its fuel at rest); `known` is false
// when they are not there.
struct TankAccelerationOfRun {
  bool known = false;
  TankAcceleration value;
};
// Over the record up to `until` [s] (the part `analyze --until` judges), after the first
// `skip_fraction` of that part (the transient `analyze` skips).
TankAccelerationOfRun tank_acceleration_of_run(const std::filesystem::path& history, double skip_fraction = 0,
                                               double until = INFINITY);

}  // namespace sloshwing::analysis

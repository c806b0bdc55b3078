#include "analysis/tank_acceleration.hpp"

#include "io/hdf5_handle.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sloshwing::analysis {

TankAcceleration tank_acceleration(const std::vector<double>& t, const std::vector<Motion>& motion, double bx,
                                   double by, double gravity) {
  TankAcceleration out;
  bool above = false;
  for (std::size_t i = 0; i < motion.size() && i < t.size(); ++i) {
    const Motion& m = motion[i];
    const PointKinematics p = body_point(m, bx, by);
    const Arm up = rotate_nose_up(m.theta, 0, 1);
    out.peak_g = std::max(out.peak_g, std::hypot(p.ax, p.ay) / gravity);
    const double ratio = -(p.ax * up.x + p.ay * up.y) / (gravity * up.y);
    out.peak_floor_ratio = std::max(out.peak_floor_ratio, ratio);
    if (ratio > 1 && !above) {
      ++out.lift_offs;
      if (std::isnan(out.first_lift_off)) out.first_lift_off = t[i];
    }
    above = ratio > 1;
  }
  return out;
}

namespace {

TankAccelerationOfRun read_tank_acceleration(const std::filesystem::path& history, double skip_fraction, double until) {
  TankAccelerationOfRun out;
  const io::Handle file = io::open_file(history, false);
  if (!io::link_exists(file.get(), "parameters") || !io::link_exists(file.get(), "history")) return out;
  const io::Handle parameters = io::open_group(file.get(), "parameters");
  for (const char* name : {"fuel.rest_centre_x", "fuel.rest_centre_y", "reference.gravity"})
    if (!io::attribute_exists(parameters.get(), name)) return out;
  const double bx = io::read_double_attribute(parameters.get(), "fuel.rest_centre_x");
  const double by = io::read_double_attribute(parameters.get(), "fuel.rest_centre_y");
  const double g = io::read_double_attribute(parameters.get(), "reference.gravity");
  if (!(g > 0)) return out;
  const io::Handle h = io::open_group(file.get(), "history");
  std::vector<double> t = io::read_doubles(h.get(), "t");
  t.erase(std::upper_bound(t.begin(), t.end(), until), t.end());
  std::array<std::vector<double>, Motion::size> columns;
  for (int c = 0; c < Motion::size; ++c) columns[std::size_t(c)] = io::read_column(h.get(), "motion", hsize_t(c));
  const double from = t.empty() ? 0 : t.front() + skip_fraction * (t.back() - t.front());
  std::vector<double> kept;
  std::vector<Motion> motion;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from) continue;
    std::array<double, Motion::size> row{};
    for (int c = 0; c < Motion::size; ++c) row[std::size_t(c)] = columns[std::size_t(c)][i];
    kept.push_back(t[i]);
    motion.push_back(Motion::from_array(row));
  }
  out.known = true;
  out.value = tank_acceleration(kept, motion, bx, by, g);
  return out;
}

}  // namespace

TankAccelerationOfRun tank_acceleration_of_run(const std::filesystem::path& history, double skip_fraction,
                                               double until) {
  return io::read_history_file(history, [&] { return read_tank_acceleration(history, skip_fraction, until); });
}

}  // namespace sloshwing::analysis

#include "flow_output.hpp"

#include "surface_loads.hpp"

#include <cmath>

namespace sloshwing::aero_euler {
namespace {

// A body-frame point [chords] where the pose puts it, in metres.
void add_placed_point(Dataset& d, const SectionPose& pose, double bx, double by, double chord) {
  double rx, ry;
  pose.rotate(bx, by, rx, ry);
  d.add_point((pose.x + rx) * chord, (pose.y + ry) * chord);
}

}  // namespace

Dataset flow_dataset(const BodyMetrics& m, const SectionPose& pose, const std::vector<Conserved>& U,
                     const ReferenceFlow& f) {
  Dataset d;
  d.unstructured = true;
  const double chord = f.chord(), a = f.sound_speed, rho = f.density;
  const int ni = m.ni, nj = m.nj;
  d.points.reserve(m.node_x.size());
  for (std::size_t k = 0; k < m.node_x.size(); ++k) add_placed_point(d, pose, m.node_x[k], m.node_y[k], chord);
  auto node = [&](int i, int j) { return static_cast<std::int64_t>((i % ni) + ni * j); };
  FieldArray density{"density", 1, {}}, velocity{"velocity", 3, {}}, pressure{"pressure", 1, {}};
  FieldArray mach{"mach", 1, {}}, cp{"cp", 1, {}};
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      // Counter-clockwise corners (the index directions are left-handed, see o_grid.hpp).
      d.add_cell(CellShape::quad, {node(i, j), node(i, j + 1), node(i + 1, j + 1), node(i + 1, j)});
      const Primitive w = primitive(U[m.cell(i, j)]);
      density.values.push_back(w.rho * rho);
      velocity.values.insert(velocity.values.end(), {w.u * a, w.v * a, 0.0});
      pressure.values.push_back(w.p * rho * a * a);
      mach.values.push_back(std::hypot(w.u, w.v) / sound_speed(w));
      cp.values.push_back(pressure_coefficient(w.p, f.mach));
    }
  for (FieldArray* array : {&density, &velocity, &pressure, &mach, &cp}) d.cell_data.push_back(std::move(*array));
  return d;
}

std::vector<double> wall_node_cp(const BodyMetrics& m, const std::vector<Conserved>& U, double mach) {
  const int ni = m.ni;
  const std::vector<double> p = wall_pressures(m, U);
  std::vector<double> cp(static_cast<std::size_t>(ni));
  // Wall node i joins face i-1 (ending there) and face i (starting there).
  for (int i = 0; i < ni; ++i) cp[i] = pressure_coefficient(0.5 * (p[(i + ni - 1) % ni] + p[i]), mach);
  return cp;
}

Dataset outline_dataset(const BodyMetrics& m, const SectionPose& pose, const std::vector<Conserved>& U,
                        const ReferenceFlow& f) {
  Dataset d;
  const int ni = m.ni;
  FieldArray cp{"cp", 1, wall_node_cp(m, U, f.mach)}, x_over_c{"x_over_c", 1, m.wall_node_chord};
  std::vector<std::int64_t> ids;
  for (int i = 0; i < ni; ++i) {
    add_placed_point(d, pose, m.node_x[i], m.node_y[i], f.chord());
    ids.push_back(i);
  }
  ids.push_back(0);  // closed
  d.add_cell(CellShape::polyline, ids);
  d.point_data.push_back(std::move(cp));
  d.point_data.push_back(std::move(x_over_c));
  return d;
}

}  // namespace sloshwing::aero_euler

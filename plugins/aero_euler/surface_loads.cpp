#include "surface_loads.hpp"

#include "boundary_conditions.hpp"

namespace sloshwing::aero_euler {

std::vector<double> wall_pressures(const BodyMetrics& m, const std::vector<Conserved>& U) {
  std::vector<double> p(m.ni);
  for (int i = 0; i < m.ni; ++i)
    p[i] = wall_pressure(primitive(U[m.cell(i, 0)]).p, primitive(U[m.cell(i, 1)]).p, m.wall_weight[i]);
  return p;
}

SurfaceForces integrate_wall_pressure(const BodyMetrics& m, const MovingGeometry& placed,
                                      const std::vector<double>& p_wall, const SectionPose& pose) {
  const double p_inf = 1 / gamma_gas;
  SurfaceForces f;
  for (int i = 0; i < m.ni; ++i) {  // in order, on one thread: the same sum every run
    const MovingFace& face = placed.j_faces[i];
    const double gauge = p_wall[i] - p_inf;
    const double fx = -gauge * face.sx, fy = -gauge * face.sy;
    double rx, ry;
    pose.rotate(m.j_faces[i].mx, m.j_faces[i].my, rx, ry);
    f.fx += fx;
    f.fy += fy;
    f.moment_ccw += rx * fy - ry * fx;
  }
  return f;
}

ForceCoefficients section_coefficients(const BodyMetrics& m, const std::vector<Conserved>& U, const SectionPose& pose,
                                       double mach) {
  MovingGeometry placed;
  place_grid(m, pose, placed);
  const SurfaceForces f = integrate_wall_pressure(m, placed, wall_pressures(m, U), pose);
  return force_coefficients(f.fx, f.fy, f.moment_ccw, mach);
}

double pressure_coefficient(double p, double mach) { return (p - 1 / gamma_gas) / (0.5 * mach * mach); }

}  // namespace sloshwing::aero_euler

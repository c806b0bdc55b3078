#pragma once
// The aerodynamic force and moment from the wall pressure. Each wall face pushes on the body with
// -(p_wall - p_inf) S, S pointing from the body into the fluid (the free-stream pressure integrates
// to zero around the closed wall; taking it off keeps round-off out of the sums), and turns it about
// the elastic axis with the arm from the axis to the face midpoint.
#include "grid_metrics.hpp"
#include "section_frame.hpp"

#include <vector>

namespace sloshwing::aero_euler {

// Pressure on each wall face (index i) of the state U, extrapolated as the slip wall does.
std::vector<double> wall_pressures(const BodyMetrics& m, const std::vector<Conserved>& U);

struct SurfaceForces {
  double fx = 0, fy = 0;  // on the body, inertial axes [solver units]
  double moment_ccw = 0;  // about the elastic axis, counter-clockwise [solver units]
};

SurfaceForces integrate_wall_pressure(const BodyMetrics& m, const MovingGeometry& placed,
                                      const std::vector<double>& p_wall, const SectionPose& pose);

// Coefficients of the state U on the grid placed at `pose`.
ForceCoefficients section_coefficients(const BodyMetrics& m, const std::vector<Conserved>& U, const SectionPose& pose,
                                       double mach);

// (p - p_inf) / (rho a^2 M^2 / 2) for pressures p in solver units.
double pressure_coefficient(double p, double mach);

}  // namespace sloshwing::aero_euler

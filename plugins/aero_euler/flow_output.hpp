#pragma once
// What the plugin shows: the grid with the flow (a quad mesh, SI units, where the section is) and the
// aerofoil outline with the wall pressure coefficient on it (Cp against x/c is a plot over this
// series in ParaView).
#include "grid_metrics.hpp"
#include "section_frame.hpp"

#include <sloshwing/output.hpp>

#include <vector>

namespace sloshwing::aero_euler {

// Cells: density [kg/m^3], velocity [m/s] (3 components), pressure [Pa], mach, cp.
Dataset flow_dataset(const BodyMetrics& m, const SectionPose& pose, const std::vector<Conserved>& U,
                     const ReferenceFlow& f);

// Pressure coefficient at each wall node: the mean of the two wall faces that meet there.
std::vector<double> wall_node_cp(const BodyMetrics& m, const std::vector<Conserved>& U, double mach);

// A closed polyline through the wall nodes; points: cp (wall_node_cp) and
// x_over_c (chordwise position from the leading edge).
Dataset outline_dataset(const BodyMetrics& m, const SectionPose& pose, const std::vector<Conserved>& U,
                        const ReferenceFlow& f);

}  // namespace sloshwing::aero_euler

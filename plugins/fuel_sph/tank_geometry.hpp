#pragma once
// The tank's geometry is the toolkit's, shared by every fuel plugin (sloshwing/toolkit/).
#include <sloshwing/toolkit/tank_geometry.hpp>

namespace sloshwing::fuel_sph {
using sloshwing::distance_to_segment;
using sloshwing::Point;
using sloshwing::Segment;
using sloshwing::TankGeometry;
}  // namespace sloshwing::fuel_sph

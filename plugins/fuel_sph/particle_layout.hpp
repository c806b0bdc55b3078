#pragma once
// Where the particles start, in body coordinates. Fluid and wall particles share one square
// lattice of spacing dx whose nodes sit half a spacing inside the corner of the tank's bounding
// box, so a wall along a lattice line lies exactly midway between the last fluid row and the
// first wall row, and no two particles start closer than dx.
//
// Wall particles are the lattice nodes outside the outline within `layers` spacings of it, and
// the nodes within half that depth of a baffle on either side (a baffle as thick as a wall, so
// that fluid on one side never sees fluid on the other through it). With layers * dx >= 2h, a
// fluid particle anywhere in the tank finds wall particles over its whole kernel support: any
// node within 2h of a point inside lies within 2h of the outline. Sloping edges become lattice
// staircases; the fill and the forces do not depend on the wall's fine shape at this resolution.
#include "tank_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>
#include <vector>

namespace sloshwing::fuel_sph {

// Which part of the tank holds fluid at t = 0 (body frame).
struct FillSpec {
  enum class Kind { level, column } kind = Kind::level;
  // kind = level without a wave: the surface is level in the inertial frame at the initial pose
  // (true: fluid held at rest in a tilted tank has settled) or parallel to the tank's floor
  // (false: the layout as drawn in the body frame, whatever the pose).
  bool level_at_initial_pose = true;
  // kind = level: fluid below  level + wave_amplitude cos(pi (x - x_min) / width), the first
  // sloshing mode of a tank of width `width` at rest.
  double level = 0, wave_amplitude = 0;
  // kind = column: fluid in [x_min, x_min + column_width] x [y_min, y_min + column_height] of the
  // bounding box (a dam-break column at the left wall).
  double column_width = 0, column_height = 0;

  // Height of the free surface above body-frame abscissa x (for the initial hydrostatic density).
  double surface_at(double x, const Box& tank) const {
    if (kind == Kind::column) return tank.y_min + column_height;
    const double width = tank.x_max - tank.x_min;
    return level + wave_amplitude * std::cos(std::numbers::pi * (x - tank.x_min) / width);
  }
  bool holds_fluid(Point p, const Box& tank) const {
    if (kind == Kind::column) return p.x < tank.x_min + column_width && p.y < tank.y_min + column_height;
    return p.y < surface_at(p.x, tank);
  }
};

struct ParticleLayout {
  std::vector<Point> fluid;         // body frame
  std::vector<double> fluid_depth;  // below the initial free surface [m]
  std::vector<Point> walls;         // body frame
  std::vector<Point> dry;           // lattice nodes inside the tank that hold no fluid (body frame)

  // Refills the tank with the same number of fluid particles (the same volume), now the lowest
  // lattice nodes under gravity along -y of the frame that `height_of` maps body points into:
  // a level surface at that pose. The surface is put midway between the highest fluid node and
  // the lowest dry one, which for an untilted tank is the level fill's own, half a spacing above
  // its top row.
  template <class HeightOf>
  void level_in(HeightOf&& height_of) {
    std::vector<Point> nodes = fluid;
    nodes.insert(nodes.end(), dry.begin(), dry.end());
    std::vector<std::pair<double, std::size_t>> heights(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) heights[k] = {height_of(nodes[k]), k};
    // Ties broken by the node's place in the lattice, so the choice never depends on the sort.
    std::sort(heights.begin(), heights.end());
    const std::size_t n = fluid.size();
    if (n == 0 || n == nodes.size()) return;
    const double surface = 0.5 * (heights[n - 1].first + heights[n].first);
    fluid.clear();
    dry.clear();
    fluid_depth.clear();
    for (std::size_t r = 0; r < heights.size(); ++r) {
      const Point p = nodes[heights[r].second];
      if (r < n) {
        fluid.push_back(p);
        fluid_depth.push_back(surface - heights[r].first);
      } else {
        dry.push_back(p);
      }
    }
  }
};

inline ParticleLayout make_layout(const TankGeometry& tank, double dx, int layers, const FillSpec& fill) {
  const Box b = tank.bounding_box();
  const double wall_depth = layers * dx, baffle_half_depth = 0.5 * layers * dx;
  const int pad = layers + 1;
  const int nx = static_cast<int>(std::ceil((b.x_max - b.x_min) / dx - 1e-9));
  const int ny = static_cast<int>(std::ceil((b.y_max - b.y_min) / dx - 1e-9));
  ParticleLayout out;
  for (int j = -pad; j < ny + pad; ++j) {
    for (int i = -pad; i < nx + pad; ++i) {
      const Point p{b.x_min + (i + 0.5) * dx, b.y_min + (j + 0.5) * dx};
      const bool in_baffle = tank.distance_to_baffles(p) <= baffle_half_depth;
      if (tank.contains(p) && !in_baffle) {
        if (fill.holds_fluid(p, b)) {
          out.fluid.push_back(p);
          out.fluid_depth.push_back(std::max(0.0, fill.surface_at(p.x, b) - p.y));
        } else {
          out.dry.push_back(p);
        }
      } else if (in_baffle || tank.distance_to_outline(p) <= wall_depth) {
        out.walls.push_back(p);
      }
    }
  }
  return out;
}

}  // namespace sloshwing::fuel_sph

#pragma once
// A body-fitted O-grid around a symmetric aerofoil, in chords, leading edge at (0, 0), trailing edge
// at (1, 0). Node (i, j): i = 0 .. ni-1 runs counter-clockwise around the aerofoil from the trailing
// edge (over the upper surface first), periodic; j = 0 .. nj runs outward from the wall (j = 0) to
// the far-field circle (j = nj), centred at mid-chord. Cell (i, j) lies between node rows j, j+1
// and node columns i, i+1.
#include <sloshwing/toolkit/aerofoil.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sloshwing::aero_euler {

using sloshwing::SymmetricAerofoil;  // the toolkit's geometry, shared with the tank reader

struct GridParameters {
  int cells_around = 160;          // ni, even so that the leading edge is a node
  int cells_normal = 48;           // nj
  double far_field_radius = 25.0;  // [chords] from mid-chord
  double wall_spacing = 0.002;     // first cell height [chords]
  // The layer heights grow by the one ratio that fits cells_normal layers from the wall spacing to
  // the far field; a case that would need more than this is refused.
  double max_stretching = 1.25;
  // Largest number of [1 2 1]/4 smoothing passes of the marching directions (one at the wall, two
  // more per layer). They open the jump of the normal at the sharp trailing edge into a fan over a
  // few cells; elsewhere the normal turns smoothly and they change it little.
  int normal_smoothing_passes = 40;
  // Passes of smoothing along each new layer at the far field (fewer closer in). Without them the
  // lines that leave the flat middle of the aerofoil stay bunched all the way out.
  int tangential_smoothing = 300;
};

struct StructuredGrid {
  int ni = 0, nj = 0;
  std::vector<double> x, y;  // node (i, j) at index i + ni * j, j = 0 .. nj

  std::size_t node(int i, int j) const { return static_cast<std::size_t>(((i % ni) + ni) % ni + ni * j); }
  std::size_t node_count() const { return x.size(); }
};

// The geometric ratio q with which nj cells starting at height `first` add up to `length`.
double geometric_ratio(double first, double length, int cells);

// Parameters the grid cannot be made from; `key` names the plugin's key to blame (aero_euler_keys.hpp)
// and what() says why, without the key.
struct GridKeyError : std::invalid_argument {
  GridKeyError(std::string blamed, const std::string& why) : std::invalid_argument(why), key(std::move(blamed)) {}
  std::string key;
};

// Builds the grid: wall nodes by cosine spacing in x (clustered at both edges), then layer after
// layer marched outward along the normals of the previous layer, with geometric heights from
// `wall_spacing` so that the layers reach `far_field_radius`. The parameters must lie within the
// bounds of their keys (aero_euler_keys.hpp), which the plugin's configure checks; throws
// GridKeyError when the layers would need more stretching than max_stretching.
StructuredGrid generate_o_grid(const GridParameters& p, const SymmetricAerofoil& aerofoil);

// Quality figures of a grid, for the log and the tests.
struct GridQuality {
  double min_cell_area = 0;                  // [chords^2]; > 0 for a valid grid
  double max_wall_skew_deg = 0;              // largest departure from orthogonality of the first grid line
  double max_wall_skew_deg_ahead_of_te = 0;  // the same over x < 0.95 (away from the sharp edge)
  double stretching = 0;                     // the geometric ratio used
};
GridQuality grid_quality(const StructuredGrid& g, const GridParameters& p);

}  // namespace sloshwing::aero_euler

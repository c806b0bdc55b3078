#pragma once
// The finite-volume geometry of the O-grid: in the body frame once (areas, face vectors, wall
// extrapolation), and in the inertial frame at each pose (face vectors turned with the section, the
// grid's normal velocity through each face).
//
// Indexing (ni around, nj out): cell (i, j) at i + ni j. The i-face (i, j) separates cells (i-1, j)
// and (i, j) and is the edge from node (i, j) to node (i, j+1); its vector points to +i. The j-face
// (i, j), j = 0 .. nj, separates cells (i, j-1) and (i, j) and is the edge from node (i, j) to node
// (i+1, j); its vector points to +j, out of the body at j = 0 (the wall) and out of the domain at
// j = nj (the far field). Cell (i, j) is bounded by +i-face(i+1, j), -i-face(i, j), +j-face(i, j+1)
// and -j-face(i, j).
//
// Rigid motion keeps every area fixed and turns every face vector; the grid velocity is linear in
// position, so its flux through a straight face is exactly its midpoint value times the face vector.
// Summed over a closed cell that is the divergence of a rigid velocity field, zero: the geometric
// conservation law holds to round-off, whatever the motion.
#include "o_grid.hpp"
#include "section_frame.hpp"

#include <cstddef>
#include <vector>

namespace sloshwing::aero_euler {

struct FaceGeometry {
  double sx = 0, sy = 0;  // area vector (normal times length) [chords]
  double mx = 0, my = 0;  // midpoint
};

struct BodyMetrics {
  int ni = 0, nj = 0;
  std::vector<double> node_x, node_y;  // body frame, relative to the elastic axis [chords]
  std::vector<double> area, centre_x, centre_y;
  std::vector<FaceGeometry> i_faces, j_faces;
  // Wall pressure from the two cells next to it, linear in the wall distance of their centres:
  // p_wall = (1 + w) p(i, 0) - w p(i, 1).
  std::vector<double> wall_weight;
  std::vector<double> wall_node_chord;  // chordwise position xi of each wall node, for output

  // Cell (i, j), i taken around the ring. The stencils reach at most two cells past either end of
  // a row, so one wrap by comparison does (no integer division in the flux loops); anything
  // farther takes the general remainder.
  std::size_t cell(int i, int j) const {
    if (i < 0)
      i += ni;
    else if (i >= ni)
      i -= ni;
    if (i < 0 || i >= ni) i = ((i % ni) + ni) % ni;
    return static_cast<std::size_t>(i + ni * j);
  }
  std::size_t cell_count() const { return area.size(); }
};

// `axis_chord` is the elastic axis position from the leading edge in chords.
BodyMetrics body_metrics(const StructuredGrid& g, double axis_chord);

struct MovingFace {
  double sx = 0, sy = 0;  // area vector, turned with the section
  double vg = 0;          // grid velocity . area vector
};

struct MovingGeometry {
  std::vector<MovingFace> i_faces, j_faces;
};

void place_grid(const BodyMetrics& m, const SectionPose& pose, MovingGeometry& out);

}  // namespace sloshwing::aero_euler

#include "o_grid.hpp"

#include "aero_euler_keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sloshwing::aero_euler {
namespace {

struct Vec {
  double x, y;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y}; }
double length(Vec a) { return std::hypot(a.x, a.y); }
Vec unit(Vec a) { return (1.0 / length(a)) * a; }

// Wall node i of n: cosine spacing in x clusters nodes at the leading edge, where the curvature is
// large, and at the trailing edge, where the upper and lower surfaces meet at an angle.
Vec wall_node(const SymmetricAerofoil& a, int i, int n) {
  const double phi = 2 * std::numbers::pi * i / n;
  const double x = 0.5 * (1 + std::cos(phi));
  const double y = a.half_thickness(x);
  return {x, 2 * i <= n ? y : -y};
}

// Outward normal at each wall node from the central difference of its neighbours (counter-clockwise
// traversal: the fluid is on the right of the tangent).
std::vector<Vec> wall_normals(const std::vector<Vec>& w) {
  const int n = static_cast<int>(w.size());
  std::vector<Vec> normal(w.size());
  for (int i = 0; i < n; ++i) {
    const Vec t = w[(i + 1) % n] - w[(i + n - 1) % n];
    normal[i] = unit({t.y, -t.x});
  }
  return normal;
}

// Normals of a closed counter-clockwise curve, smoothed `passes` times with [1 2 1]/4.
std::vector<Vec> smoothed_normals(const std::vector<Vec>& curve, int passes) {
  const int n = static_cast<int>(curve.size());
  std::vector<Vec> normal = wall_normals(curve), s(curve.size());
  for (int pass = 0; pass < passes; ++pass) {
    for (int i = 0; i < n; ++i) s[i] = unit(normal[(i + n - 1) % n] + 2.0 * normal[i] + normal[(i + 1) % n]);
    normal.swap(s);
  }
  return normal;
}

}  // namespace

double geometric_ratio(double first, double length, int cells) {
  if (first * cells >= length) return 1.0;  // no stretching needed (or possible)
  auto total = [&](double q) { return first * (std::pow(q, cells) - 1) / (q - 1); };
  double lo = 1.0 + 1e-12, hi = 2.0;
  while (total(hi) < length) hi = 1 + 2 * (hi - 1);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (total(mid) < length ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

StructuredGrid generate_o_grid(const GridParameters& p, const SymmetricAerofoil& aerofoil) {
  // The keys' own bounds (aero_euler_keys.hpp), which configure has applied already: here they are
  // the preconditions of a grid built directly (tests, benchmarks), with one definition. What only
  // the grid can tell is whether the layers fit.
  const auto outside = [](const IntegerKey& k, std::int64_t v) { return v < k.lo || v > k.hi; };
  if (outside(keys::cells_around, p.cells_around) || p.cells_around % 2 != 0)
    throw GridKeyError(keys::cells_around.name, "must be an even number in " + keys::cells_around.info().range);
  if (outside(keys::cells_normal, p.cells_normal))
    throw GridKeyError(keys::cells_normal.name, "outside " + keys::cells_normal.info().range);
  if (!keys::far_field_radius_chords.bounds.contains(p.far_field_radius))
    throw GridKeyError(keys::far_field_radius_chords.name, "outside " + keys::far_field_radius_chords.bounds.str());
  if (!keys::wall_spacing_chords.bounds.contains(p.wall_spacing))
    throw GridKeyError(keys::wall_spacing_chords.name, "outside " + keys::wall_spacing_chords.bounds.str());
  const int ni = p.cells_around, nj = p.cells_normal;
  // The layers march a total distance of R from the wall, which for a body one chord long puts the
  // far field about R from mid-chord.
  const double q = geometric_ratio(p.wall_spacing, p.far_field_radius, nj);
  if (q > p.max_stretching)
    throw GridKeyError(keys::cells_normal.name,
                       std::to_string(nj) + " cells from a wall spacing of " + std::to_string(p.wall_spacing) +
                           " chords to a far field at " + std::to_string(p.far_field_radius) +
                           " chords need a stretching of " + std::to_string(q) + ", more than max_stretching = " +
                           std::to_string(p.max_stretching) + "; add cells or raise the wall spacing");
  std::vector<Vec> layer(ni);
  for (int i = 0; i < ni; ++i) layer[i] = wall_node(aerofoil, i, ni);

  StructuredGrid g;
  g.ni = ni;
  g.nj = nj;
  g.x.resize(static_cast<std::size_t>(ni) * (nj + 1));
  g.y.resize(g.x.size());
  auto store = [&](int j) {
    for (int i = 0; i < ni; ++i) {
      g.x[g.node(i, j)] = layer[i].x;
      g.y[g.node(i, j)] = layer[i].y;
    }
  };
  store(0);
  // March outward layer by layer along the normals of the previous layer. The aerofoil is convex,
  // so the fronts never fold; what needs care is the sharp trailing edge, where the normal jumps.
  // Smoothing the marching direction (more passes further out) opens that jump into a fan over a
  // few cells, and smoothing the new layer along itself evens out the node spacing as the front
  // rounds into a near-circle; next to the wall both are weak, so the first cells stay orthogonal.
  for (int j = 0; j < nj; ++j) {
    const double height = p.wall_spacing * std::pow(q, j);
    const int passes = std::min(p.normal_smoothing_passes, 2 * j + 1);
    const std::vector<Vec> direction = smoothed_normals(layer, passes);
    std::vector<Vec> next(ni);
    for (int i = 0; i < ni; ++i) next[i] = layer[i] + height * direction[i];
    const double weight = 0.5 * std::min(1.0, double(j + 1) / 8.0);
    const double depth = double(j) / nj;
    for (int pass = 0; pass < int(p.tangential_smoothing * depth * depth); ++pass) {
      std::vector<Vec> s(ni);
      for (int i = 0; i < ni; ++i) {
        // Only the component along the front: nodes slide along the layer, which stays where the
        // marching put it (a plain Laplacian would also shrink it towards the body).
        const Vec before = next[(i + ni - 1) % ni], after = next[(i + 1) % ni];
        const Vec t = unit(after - before), d = 0.5 * (before + after) - next[i];
        s[i] = next[i] + (weight * (d.x * t.x + d.y * t.y)) * t;
      }
      next.swap(s);
    }
    layer.swap(next);
    store(j + 1);
  }
  return g;
}

GridQuality grid_quality(const StructuredGrid& g, const GridParameters& p) {
  GridQuality q;
  q.stretching = geometric_ratio(p.wall_spacing, p.far_field_radius, p.cells_normal);
  q.min_cell_area = INFINITY;
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i) {
      // Counter-clockwise: (i,j), (i,j+1), (i+1,j+1), (i+1,j).
      const std::size_t n[4] = {g.node(i, j), g.node(i, j + 1), g.node(i + 1, j + 1), g.node(i + 1, j)};
      double a = 0;
      for (int k = 0; k < 4; ++k) a += g.x[n[k]] * g.y[n[(k + 1) % 4]] - g.x[n[(k + 1) % 4]] * g.y[n[k]];
      q.min_cell_area = std::min(q.min_cell_area, 0.5 * a);
    }
  for (int i = 0; i < g.ni; ++i) {
    const Vec t{g.x[g.node(i + 1, 0)] - g.x[g.node(i - 1, 0)], g.y[g.node(i + 1, 0)] - g.y[g.node(i - 1, 0)]};
    const Vec line{g.x[g.node(i, 1)] - g.x[g.node(i, 0)], g.y[g.node(i, 1)] - g.y[g.node(i, 0)]};
    const double c = std::clamp((t.x * line.x + t.y * line.y) / (length(t) * length(line)), -1.0, 1.0);
    const double skew = std::abs(90.0 - std::acos(c) * 180 / std::numbers::pi);
    q.max_wall_skew_deg = std::max(q.max_wall_skew_deg, skew);
    if (g.x[g.node(i, 0)] < 0.95) q.max_wall_skew_deg_ahead_of_te = std::max(q.max_wall_skew_deg_ahead_of_te, skew);
  }
  return q;
}

}  // namespace sloshwing::aero_euler

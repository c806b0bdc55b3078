#pragma once
// Toolkit (not part of the versioned interface): a tank in body coordinates (metres from the
// body's reference point, the elastic axis): a closed counter-clockwise polygon, plus optional
// baffles (line segments inside it), and the geometry every fuel model needs of it: the liquid
// below a level, its area, centre and second moment. Pure geometry.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace sloshwing {

struct Box {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;

  static Box around(const double* x, const double* y, std::size_t n) {
    Box b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
          std::numeric_limits<double>::lowest()};
    for (std::size_t i = 0; i < n; ++i) {
      b.x_min = std::min(b.x_min, x[i]);
      b.x_max = std::max(b.x_max, x[i]);
      b.y_min = std::min(b.y_min, y[i]);
      b.y_max = std::max(b.y_max, y[i]);
    }
    return b;
  }
  Box expanded(double margin) const { return {x_min - margin, y_min - margin, x_max + margin, y_max + margin}; }
  bool contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
};

struct Point {
  double x = 0, y = 0;
};

struct Segment {
  Point a, b;
};

inline double distance_to_segment(Point p, const Segment& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((p.x - s.a.x) * ex + (p.y - s.a.y) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (s.a.x + t * ex), p.y - (s.a.y + t * ey));
}

// Area, centroid and polar second moment about the origin (the reference point) of a closed
// polygon, counter-clockwise (Green's theorem over its edges; exact for straight edges).
struct AreaMoments {
  double area = 0;
  double centroid_x = 0, centroid_y = 0;
  double polar_moment = 0;  // integral of x^2 + y^2 over the area [m^4]
};

inline AreaMoments area_moments(const std::vector<Point>& polygon) {
  double a = 0, cx = 0, cy = 0, ixx = 0, iyy = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point& p = polygon[k];
    const Point& q = polygon[(k + 1) % polygon.size()];
    const double c = p.x * q.y - q.x * p.y;
    a += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
    ixx += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
    iyy += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
  }
  AreaMoments m;
  m.area = 0.5 * a;
  if (m.area != 0) {
    m.centroid_x = cx / (3 * a);
    m.centroid_y = cy / (3 * a);
  }
  m.polar_moment = (ixx + iyy) / 12;
  return m;
}

// Whether two segments cross at a point inside both (touching at an end does not count).
inline bool segments_cross(const Segment& s, const Segment& t) {
  auto orient = [](Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
  const double d1 = orient(s.a, s.b, t.a), d2 = orient(s.a, s.b, t.b);
  const double d3 = orient(t.a, t.b, s.a), d4 = orient(t.a, t.b, s.b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

struct TankGeometry {
  std::vector<Point> outline;  // counter-clockwise, the last vertex joins the first
  std::vector<Segment> baffles;

  static TankGeometry rectangle(double width, double height, Point centre) {
    const double hw = 0.5 * width, hh = 0.5 * height;
    TankGeometry t;
    t.outline = {{centre.x - hw, centre.y - hh},
                 {centre.x + hw, centre.y - hh},
                 {centre.x + hw, centre.y + hh},
                 {centre.x - hw, centre.y + hh}};
    return t;
  }

  Segment edge(std::size_t k) const { return {outline[k], outline[(k + 1) % outline.size()]}; }

  // Positive for a counter-clockwise outline (shoelace formula).
  double signed_area() const {
    double a = 0;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const Segment e = edge(k);
      a += e.a.x * e.b.y - e.b.x * e.a.y;
    }
    return 0.5 * a;
  }

  // Crossing-number test; points exactly on an edge may fall either way, which the particle
  // layout never relies on (lattice points sit half a spacing off lattice-aligned walls).
  bool contains(Point p) const {
    bool inside = false;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const Segment e = edge(k);
      if ((e.a.y > p.y) != (e.b.y > p.y)) {
        const double x_cross = e.a.x + (p.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y);
        if (p.x < x_cross) inside = !inside;
      }
    }
    return inside;
  }

  double distance_to_outline(Point p) const {
    double d = INFINITY;
    for (std::size_t k = 0; k < outline.size(); ++k) d = std::min(d, distance_to_segment(p, edge(k)));
    return d;
  }
  double distance_to_baffles(Point p) const {
    double d = INFINITY;
    for (const Segment& s : baffles) d = std::min(d, distance_to_segment(p, s));
    return d;
  }

  Box bounding_box() const {
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Point& p : outline) {
      b.x_min = std::min(b.x_min, p.x);
      b.x_max = std::max(b.x_max, p.x);
      b.y_min = std::min(b.y_min, p.y);
      b.y_max = std::max(b.y_max, p.y);
    }
    return b;
  }

  // Area of the part of the tank below the height `level` (body frame): the outline clipped by
  // the half plane y <= level (Sutherland-Hodgman against one edge), then the shoelace formula.
  // Baffles are lines and take no area.
  double area_below(double level) const { return area_moments(below(level)).area; }

  // The part of the tank below the height `level`, as a polygon (empty when none is).
  std::vector<Point> below(double level) const {
    std::vector<Point> clipped;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const Segment e = edge(k);
      const bool a_in = e.a.y <= level, b_in = e.b.y <= level;
      if (a_in) clipped.push_back(e.a);
      if (a_in != b_in) {
        const double s = (level - e.a.y) / (e.b.y - e.a.y);
        clipped.push_back({e.a.x + s * (e.b.x - e.a.x), level});
      }
    }
    return clipped;
  }

  // The length of the horizontal line at `level` that lies inside the tank: the width of a free
  // surface there, and the abscissa of its middle.
  struct Chord {
    double length = 0, middle = 0;
  };
  Chord chord_at(double level) const {
    std::vector<double> xs;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const Segment e = edge(k);
      if ((e.a.y > level) != (e.b.y > level)) xs.push_back(e.a.x + (level - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y));
    }
    std::sort(xs.begin(), xs.end());
    Chord c;
    double weighted = 0;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      c.length += xs[k + 1] - xs[k];
      weighted += 0.5 * (xs[k + 1] + xs[k]) * (xs[k + 1] - xs[k]);
    }
    if (c.length > 0) c.middle = weighted / c.length;
    return c;
  }

  // Whether two edges that do not share a vertex cross: an outline that crosses itself has no
  // inside.
  bool crosses_itself() const {
    const std::size_t n = outline.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j)
        if (!(i == 0 && j == n - 1) && segments_cross(edge(i), edge(j))) return true;
    return false;
  }

  // Whether a segment lies inside the tank; its ends may touch the outline (a baffle fixed to a
  // wall), within `tolerance` [m].
  bool holds(const Segment& s, double tolerance) const {
    constexpr int samples = 64;
    for (int k = 0; k <= samples; ++k) {
      const double f = double(k) / samples;
      const Point p{s.a.x + f * (s.b.x - s.a.x), s.a.y + f * (s.b.y - s.a.y)};
      if (!contains(p) && distance_to_outline(p) > tolerance) return false;
    }
    return true;
  }

  // The height below which the tank holds `area` [m^2] (bisection on area_below, which is
  // monotonic in the level).
  double level_for_area(double area) const {
    const Box b = bounding_box();
    double lo = b.y_min, hi = b.y_max;
    for (int k = 0; k < 200 && hi - lo > 1e-14 * (b.y_max - b.y_min); ++k) {
      const double mid = 0.5 * (lo + hi);
      (area_below(mid) < area ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

}  // namespace sloshwing

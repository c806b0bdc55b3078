#pragma once
// Toolkit (not part of the versioned interface): the tank and the fuel in it, read the same way by
// every fuel plugin, so that a case swaps one fuel model for another by changing its `plugin` line.
//
//   [fuel]       fill = 0.4 (liquid depth / tank height, in (0, 1])  or  fill_volume [m^2 per m of
//                span]  or  column = [width, height] (a dam-break column at the left wall)
//                fuel_density = 800 [kg/m^3]  or  density_ratio = 833.3 (over [reference] density)
//   [fuel.tank]  kind = "rectangle" (default): width, height [m], centre = [x, y] [m] (default [0, 0])
//                kind = "polygon":   points = [[x, y], ...] counter-clockwise [m]
//                kind = "aerofoil":  inside the NACA 64A010 between from_chord and to_chord (x/c),
//                                    the profile less skin_chord (skin thickness / chord); stations
//                kind = "pod":       an under-wing pod (a stadium), centre_chord = [x/c, y/c] from the
//                                    leading edge, length_chord, height_chord; stations
//                baffles = [[x1, y1, x2, y2], ...] thin walls inside the tank [m] (optional)
//                placement = "free" (default) | "internal" | "external": a rectangle or polygon
//                                    checked to lie inside, or wholly outside, the aerofoil
// Lengths are body coordinates from the reference point (the elastic axis) in metres; keys ending
// in _chord are in chords from the leading edge and need [reference] semichord and elastic_axis.
// Everything is per unit span.
#include <sloshwing/context.hpp>
#include <sloshwing/keys.hpp>
#include <sloshwing/mass.hpp>
#include <sloshwing/motion.hpp>
#include <sloshwing/output.hpp>
#include <sloshwing/params.hpp>
#include <sloshwing/toolkit/aerofoil.hpp>
#include <sloshwing/toolkit/tank_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace sloshwing {

// A tank's shape ([fuel.tank] kind) and where a rectangle or polygon must lie (placement).
enum class TankShape { rectangle, polygon, aerofoil, pod };
enum class Placement { free, internal, external };

// The keys every fuel plugin reads the same way, declared once (keys.hpp): [fuel] and [fuel.tank].
namespace fuel_tank::keys {
// Each key below joins this list as it is declared (sloshwing/keys.hpp); the tank's shape keys are
// named in the sub-table [fuel.tank].
inline KeyDeclarations declared;
inline const TableKey tank = declared.add(TableKey{.name = "tank", .doc = "the tank: kind and its shape's keys"});
inline const EnumKey<TankShape> kind = declared.add(EnumKey<TankShape>{.name = "kind",
                                                                       .doc = "the tank's shape",
                                                                       .choices = {{"rectangle", TankShape::rectangle},
                                                                                   {"polygon", TankShape::polygon},
                                                                                   {"aerofoil", TankShape::aerofoil},
                                                                                   {"pod", TankShape::pod}},
                                                                       .fallback = TankShape::rectangle},
                                                    "tank");
// A tank from a tenth of a millimetre (a test's) to a kilometre (more than any vehicle's).
inline const NumberKey width = declared.add(
    NumberKey{.name = "width", .unit = "m", .doc = "rectangle: inside width", .bounds = Bounds::closed(1e-4, 1e3)},
    "tank");
inline const NumberKey height = declared.add(
    NumberKey{.name = "height", .unit = "m", .doc = "rectangle: inside height", .bounds = Bounds::closed(1e-4, 1e3)},
    "tank");
inline const VectorKey centre = declared.add(VectorKey{.name = "centre",
                                                       .unit = "m",
                                                       .doc = "rectangle: centre in body coordinates",
                                                       .size = 2,
                                                       .default_text = "[0, 0]"},
                                             "tank");
inline const RowsKey points = declared.add(
    RowsKey{.name = "points", .unit = "m", .doc = "polygon: outline [[x, y], ...], counter-clockwise", .columns = 2},
    "tank");
inline const NumberKey from_chord = declared.add(NumberKey{.name = "from_chord",
                                                           .doc = "aerofoil: front wall, x/c from the leading edge",
                                                           .bounds = Bounds{0, 1, true, true}},
                                                 "tank");
inline const NumberKey to_chord = declared.add(
    NumberKey{.name = "to_chord", .doc = "aerofoil: rear wall, x/c", .bounds = Bounds{0, 1, true, true}}, "tank");
inline const NumberKey skin_chord = declared.add(NumberKey{.name = "skin_chord",
                                                           .unit = "chords",
                                                           .doc = "aerofoil: skin thickness",
                                                           .bounds = Bounds{0, 0.05, false, true},
                                                           .fallback = 0.0},
                                                 "tank");
inline const IntegerKey stations = declared.add(
    IntegerKey{
        .name = "stations", .doc = "aerofoil, pod: points along each curved wall", .lo = 2, .hi = 400, .fallback = 24},
    "tank");
inline const VectorKey centre_chord = declared.add(
    VectorKey{
        .name = "centre_chord", .unit = "chords", .doc = "pod: centre [x/c, y/c] from the leading edge", .size = 2},
    "tank");
inline const NumberKey length_chord = declared.add(
    NumberKey{.name = "length_chord", .unit = "chords", .doc = "pod: length", .bounds = Bounds::positive()}, "tank");
inline const NumberKey height_chord = declared.add(
    NumberKey{.name = "height_chord", .unit = "chords", .doc = "pod: height", .bounds = Bounds::positive()}, "tank");
inline const EnumKey<Placement> placement = declared.add(
    EnumKey<Placement>{
        .name = "placement",
        .doc = "rectangle, polygon: checked to lie inside or wholly outside the aerofoil",
        .choices = {{"free", Placement::free}, {"internal", Placement::internal}, {"external", Placement::external}},
        .fallback = Placement::free},
    "tank");
inline const RowsKey baffles = declared.add(RowsKey{.name = "baffles",
                                                    .unit = "m",
                                                    .doc = "thin walls [[x1, y1, x2, y2], ...] inside the tank",
                                                    .columns = 4,
                                                    .default_text = "none"},
                                            "tank");
// Liquids: from liquid hydrogen (71 kg/m^3) to mercury (13 534 kg/m^3), with room either side; a
// density ratio to the air from 1 to a liquid's over a near vacuum.
inline const NumberKey fuel_density = declared.add(NumberKey{.name = "fuel_density",
                                                             .unit = "kg/m^3",
                                                             .doc = "the fuel's density",
                                                             .bounds = Bounds::closed(1, 1e5),
                                                             .fallback = 800.0});
inline const NumberKey density_ratio = declared.add(NumberKey{.name = "density_ratio",
                                                              .doc = "the fuel's density over [reference] density",
                                                              .bounds = Bounds::closed(1, 1e6),
                                                              .default_text = "or fuel_density"});
inline const NumberKey fill = declared.add(NumberKey{.name = "fill",
                                                     .doc = "liquid depth / tank height",
                                                     .bounds = Bounds{0, 1, true, false},
                                                     .default_text = "one of fill, fill_volume, column"});
inline const NumberKey fill_volume = declared.add(NumberKey{.name = "fill_volume",
                                                            .unit = "m^2",
                                                            .doc = "liquid area per metre of span",
                                                            .bounds = Bounds::positive(),
                                                            .default_text = "or fill"});
inline const VectorKey column = declared.add(VectorKey{.name = "column",
                                                       .unit = "m",
                                                       .doc = "a dam-break column [width, height] at the left wall",
                                                       .bounds = Bounds::positive(),
                                                       .size = 2,
                                                       .default_text = "or fill"});

}  // namespace fuel_tank::keys

// A rectangle aligned with the body axes and the depth of liquid in it: the tank of the models
// that need one (the equivalent mechanical model), exact for a rectangular tank and the
// equivalent rectangle of any other (fuel_tank below).
struct RectangularTank {
  double center_x = 0, center_y = 0;  // the tank's centre in body coordinates [m]
  double width = 0, height = 0;       // inside dimensions [m]
  double depth = 0;                   // of the liquid, from the tank floor [m]

  double floor() const { return center_y - 0.5 * height; }
  double surface() const { return floor() + depth; }
  double liquid_area() const { return width * depth; }  // m^3 per metre of span
};

struct FuelTank {
  TankShape kind = *fuel_tank::keys::kind.fallback;
  TankGeometry geometry;  // body coordinates [m]
  double density = 0;     // of the fuel [kg/m^3]
  // The fuel at rest with the body at its reference pose: below the level `level` (body y), or a
  // column [x_min, x_min + column_width] x [y_min, y_min + column_height] of the bounding box.
  bool column = false;
  double level = 0, column_width = 0, column_height = 0;
  double fill = 0;  // liquid depth / tank height

  Box box() const { return geometry.bounding_box(); }
  bool full() const { return !column && level >= box().y_max; }

  // The liquid's region at rest.
  std::vector<Point> liquid() const {
    if (!column) return geometry.below(level);
    const Box b = box();
    return {{b.x_min, b.y_min},
            {b.x_min + column_width, b.y_min},
            {b.x_min + column_width, b.y_min + column_height},
            {b.x_min, b.y_min + column_height}};
  }

  // Mass, centre of mass and inertia about the reference point of the fuel at rest, as a
  // continuum (a particle model reports its own discrete sums instead).
  MassProperties liquid_mass() const {
    const AreaMoments a = area_moments(liquid());
    return {density * a.area, a.centroid_x, a.centroid_y, density * a.polar_moment, density};
  }

  // The rectangle of the same liquid area whose free surface has the width and the height of the
  // tank's at rest (exact for a rectangular tank): the lateral slosh modes of a tank of gently
  // varying width are those of the rectangle spanning its free surface (Abramson, NASA SP-106,
  // ch. 2, on equivalent tanks), to a few per cent for the wing tanks here.
  RectangularTank equivalent_rectangle() const {
    const Box b = box();
    RectangularTank r;
    const double area = area_moments(liquid()).area;
    const TankGeometry::Chord surface = geometry.chord_at(std::min(level, b.y_max - 1e-12 * (b.y_max - b.y_min)));
    r.width = kind == TankShape::rectangle ? b.x_max - b.x_min : surface.length;
    r.center_x = kind == TankShape::rectangle ? 0.5 * (b.x_min + b.x_max) : surface.middle;
    r.depth = area / r.width;
    const double floor = level - r.depth;
    r.height = std::max(b.y_max - floor, r.depth);
    r.center_y = floor + 0.5 * r.height;
    return r;
  }
};

namespace tank_detail {

inline std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Where chord coordinates (x/c from the leading edge, y/c) lie in the body frame.
struct ChordFrame {
  double semichord = 1, elastic_axis = 0;
  Point body(double xc, double yc) const {
    return {-semichord * (1 + elastic_axis) + 2 * semichord * xc, 2 * semichord * yc};
  }
  double chord_x(double body_x) const { return (body_x + semichord * (1 + elastic_axis)) / (2 * semichord); }
  // The aerofoil's half thickness above body abscissa x [m] (0 off the chord).
  double half_thickness(const SymmetricAerofoil& a, double body_x) const {
    return 2 * semichord * a.half_thickness(chord_x(body_x));
  }
};

inline ChordFrame chord_frame(const Context& ctx, const std::string& why) {
  const std::string who = "fuel plugin '" + ctx.plugin_name + "' (" + why + ")";
  return {ctx.reference.require(ctx.reference.semichord, "semichord", who),
          ctx.reference.require(ctx.reference.elastic_axis, "elastic_axis", who)};
}

inline TankGeometry inside_aerofoil(const Params& t, const ChordFrame& f, const SymmetricAerofoil& a) {
  const double x0 = fuel_tank::keys::from_chord.read(t);
  const double x1 = fuel_tank::keys::to_chord.read(t);
  if (!(x1 > x0)) throw fuel_tank::keys::to_chord.error(t, "must lie aft of from_chord = " + str(x0));
  const double skin = fuel_tank::keys::skin_chord.read(t);
  const int n = static_cast<int>(fuel_tank::keys::stations.read(t));
  std::vector<double> xs(n + 1);
  for (int k = 0; k <= n; ++k) {
    xs[k] = x0 + (x1 - x0) * k / n;
    if (!(a.half_thickness(xs[k]) > skin))
      throw fuel_tank::keys::skin_chord.error(t, "the aerofoil is only " + str(2 * a.half_thickness(xs[k])) +
                                                     " chords thick at x/c = " + str(xs[k]) +
                                                     ", no more than twice the skin " + str(skin));
  }
  TankGeometry g;  // counter-clockwise: the lower skin forward to aft, the upper skin aft to forward
  for (int k = 0; k <= n; ++k) g.outline.push_back(f.body(xs[k], -(a.half_thickness(xs[k]) - skin)));
  for (int k = n; k >= 0; --k) g.outline.push_back(f.body(xs[k], a.half_thickness(xs[k]) - skin));
  return g;
}

// A stadium: a rectangle with half-round ends, the 2-D section of a pod along the chord.
inline TankGeometry pod(const Params& t, const ChordFrame& f) {
  const auto c = t.get_vector(fuel_tank::keys::centre_chord.name);
  if (c.size() != 2)
    throw fuel_tank::keys::centre_chord.error(t,
                                              "expected [x/c, y/c]: the pod's centre in chords from the leading edge");
  const double length = fuel_tank::keys::length_chord.read(t);
  const double height = fuel_tank::keys::height_chord.read(t);
  if (!(length >= height))
    throw fuel_tank::keys::length_chord.error(t, "must be at least height_chord (" + str(height) + ")");
  const int n = static_cast<int>(fuel_tank::keys::stations.read(t));
  const double r = 0.5 * height, half = 0.5 * length - r;
  TankGeometry g;
  for (int end = 0; end < 2; ++end) {  // aft cap from the bottom up, then the front cap from the top down
    const double cx = c[0] + (end == 0 ? half : -half);
    for (int k = 0; k <= n; ++k) {
      const double phi = -0.5 * std::numbers::pi + std::numbers::pi * k / n + end * std::numbers::pi;
      g.outline.push_back(f.body(cx + r * std::cos(phi), c[1] + r * std::sin(phi)));
    }
  }
  return g;
}

// Points along the outline, every edge split into `parts`.
inline std::vector<Point> outline_samples(const TankGeometry& g, int parts) {
  std::vector<Point> out;
  for (std::size_t k = 0; k < g.outline.size(); ++k) {
    const Segment e = g.edge(k);
    for (int i = 0; i < parts; ++i) {
      const double s = double(i) / parts;
      out.push_back({e.a.x + s * (e.b.x - e.a.x), e.a.y + s * (e.b.y - e.a.y)});
    }
  }
  return out;
}

// Refuses a tank that should lie inside the aerofoil (or wholly outside it) and does not.
inline void check_placement(const Params& t, const std::string& key, const TankGeometry& g, const ChordFrame& f,
                            const SymmetricAerofoil& a, bool internal) {
  for (const Point& p : outline_samples(g, 16)) {
    const double xc = f.chord_x(p.x), thickness = f.half_thickness(a, p.x);
    const bool inside = xc > 0 && xc < 1 && std::abs(p.y) < thickness;
    if (inside != internal) {
      std::ostringstream s;
      s << "the tank's outline passes through [" << p.x << ", " << p.y << "] m (x/c = " << xc << "), "
        << (internal ? "outside" : "inside") << " the aerofoil's surface (half thickness " << thickness
        << " m there); an " << (internal ? "internal" : "external") << " tank must lie wholly "
        << (internal ? "inside" : "outside") << " it";
      throw t.error(key, s.str());
    }
  }
}

}  // namespace tank_detail

// Reads [fuel] and [fuel.tank] as described at the top, checked: a tank outline that crosses
// itself, a baffle outside its tank, a tank that crosses the aerofoil's surface, a fill that does
// not fit are errors naming the key.
inline FuelTank read_fuel_tank(const Params& p, const Context& ctx) {
  using namespace tank_detail;
  FuelTank tank;
  namespace k = fuel_tank::keys;
  const Params& t = k::tank.read(p);
  tank.kind = k::kind.read(t);
  const SymmetricAerofoil aerofoil = SymmetricAerofoil::naca64a010();
  std::string where_key = k::kind.name;
  if (tank.kind == TankShape::rectangle) {
    const double width = k::width.read(t);
    const double height = k::height.read(t);
    Point centre;
    if (k::centre.given(t)) {
      const auto c = t.get_vector(k::centre.name);
      if (c.size() != 2) throw k::centre.error(t, "expected [x, y]: the tank's centre in body coordinates [m]");
      centre = {c[0], c[1]};
      where_key = k::centre.name;
    }
    tank.geometry = TankGeometry::rectangle(width, height, centre);
  } else if (tank.kind == TankShape::polygon) {
    for (const auto& row : k::points.read(t)) tank.geometry.outline.push_back({row[0], row[1]});
    auto& o = tank.geometry.outline;
    if (o.size() > 1 && o.front().x == o.back().x && o.front().y == o.back().y) o.pop_back();
    if (o.size() < 3) throw k::points.error(t, "a tank outline needs at least three points");
    if (tank.geometry.crosses_itself()) throw k::points.error(t, "the outline crosses itself");
    const double area = tank.geometry.signed_area();
    if (!(area > 0))
      throw k::points.error(t, area < 0 ? "the outline runs clockwise; list the points counter-clockwise"
                                        : "the outline encloses no area");
    where_key = k::points.name;
  } else if (tank.kind == TankShape::aerofoil) {
    tank.geometry = inside_aerofoil(t, chord_frame(ctx, "a tank inside the aerofoil"), aerofoil);
  } else {
    const ChordFrame f = chord_frame(ctx, "a pod under the aerofoil");
    tank.geometry = pod(t, f);
    check_placement(t, k::centre_chord.name, tank.geometry, f, aerofoil, /*internal=*/false);
  }
  if (tank.kind == TankShape::rectangle || tank.kind == TankShape::polygon) {
    const Placement placement = k::placement.read(t);
    if (placement != Placement::free)
      check_placement(t, where_key, tank.geometry,
                      chord_frame(ctx, "placement = \"" + k::placement.name_of(placement) + "\""), aerofoil,
                      placement == Placement::internal);
  }
  const Box box = tank.box();
  const double width = box.x_max - box.x_min, height = box.y_max - box.y_min;
  if (k::baffles.given(t)) {
    for (const auto& row : k::baffles.read(t)) {
      const Segment s{{row[0], row[1]}, {row[2], row[3]}};
      if (std::hypot(s.b.x - s.a.x, s.b.y - s.a.y) <= 0) throw k::baffles.error(t, "a baffle has zero length");
      if (!tank.geometry.holds(s, 1e-9 * std::max(width, height)))
        throw k::baffles.error(t, "the baffle [" + str(row[0]) + ", " + str(row[1]) + ", " + str(row[2]) + ", " +
                                      str(row[3]) + "] does not lie inside the tank");
      tank.geometry.baffles.push_back(s);
    }
  }

  if (k::fuel_density.given(p) && k::density_ratio.given(p))
    throw k::density_ratio.error(p, "give one of fuel_density [kg/m^3] and density_ratio (over [reference] density)");
  if (k::density_ratio.given(p)) {
    const double rho = ctx.reference.require(ctx.reference.density, "density", "fuel key density_ratio");
    tank.density = k::density_ratio.read(p) * rho;
  } else {
    tank.density = k::fuel_density.read(p);
  }

  const int fills = int(k::fill.given(p)) + int(k::fill_volume.given(p)) + int(k::column.given(p));
  if (fills != 1)
    throw k::fill.error(p,
                        "give exactly one of fill (liquid depth / tank height), fill_volume [m^2 per metre of span] "
                        "and column = [width, height]");
  const double capacity = tank.geometry.signed_area();
  if (k::column.given(p)) {
    const auto c = p.get_vector(k::column.name, k::column.bounds);
    if (c.size() != 2) throw k::column.error(p, "expected [width, height] in metres");
    if (c[0] > width || c[1] > height) throw k::column.error(p, "the column is larger than the tank");
    tank.column = true;
    tank.column_width = c[0];
    tank.column_height = c[1];
    tank.level = box.y_min + c[1];
  } else if (k::fill.given(p)) {
    tank.level = box.y_min + k::fill.read(p) * height;
  } else {
    const double area = k::fill_volume.read(p);
    if (area > capacity * (1 + 1e-12))
      throw k::fill_volume.error(p, "value " + str(area) + " exceeds the tank's capacity of " + str(capacity) + " m^2");
    tank.level = area >= capacity ? box.y_max : tank.geometry.level_for_area(area);
  }
  tank.fill = (tank.level - box.y_min) / height;
  if (!(tank.liquid_mass().mass > 0)) throw k::fill.error(p, "the fill leaves no fuel in the tank");
  return tank;
}

// The tank's walls (and baffles) as polylines at the body's pose m, for VTK.
inline void add_tank_outline(Dataset& d, const Motion& m, const TankGeometry& g) {
  std::vector<std::int64_t> ids;
  for (const Point& p : g.outline) {
    const auto q = body_point(m, p.x, p.y);
    ids.push_back(d.add_point(q.x, q.y));
  }
  ids.push_back(ids.front());
  d.add_cell(CellShape::polyline, ids);
  for (const Segment& s : g.baffles) {
    const auto a = body_point(m, s.a.x, s.a.y), b = body_point(m, s.b.x, s.b.y);
    d.add_cell(CellShape::polyline, {d.add_point(a.x, a.y), d.add_point(b.x, b.y)});
  }
}

}  // namespace sloshwing

// The tank reader every fuel plugin shares (sloshwing/toolkit/fuel_tank.hpp): the shapes it draws,
// the liquid's mass properties at rest, and the tanks, baffles and fills it refuses.
#include "case/case_file.hpp"

#include <sloshwing/toolkit/fuel_tank.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace {

using namespace sloshwing;

Context scene_context() {
  Context c;
  c.plugin_name = "fuel_test";
  c.reference.semichord = 2.0;
  c.reference.elastic_axis = -2.0;  // the leading edge 2 m aft of the reference point, the chord 4 m
  c.reference.density = 1.2;
  c.reference.source = "tank.toml";
  return c;
}

// Reads the [fuel] table of `text` (a [fuel] table and its [fuel.tank]).
FuelTank read(const std::string& text, const Context& ctx = scene_context()) {
  const CaseFile c = parse_case_text("[structure]\nplugin = \"x\"\n" + text, "tank.toml");
  return read_fuel_tank(*c.table("fuel"), ctx);
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) { return e.what(); }
  return "(no error)";
}

TEST(AreaMoments, RectangleAndTriangleAgreeWithTheirFormulas) {
  // A 2 x 1 rectangle from (1, -1): area 2, centroid (2, -0.5), polar moment about the origin
  // I_c + A d^2 = A (w^2 + h^2)/12 + A (2^2 + 0.5^2).
  const AreaMoments r = area_moments({{1, -1}, {3, -1}, {3, 0}, {1, 0}});
  EXPECT_DOUBLE_EQ(r.area, 2.0);
  EXPECT_DOUBLE_EQ(r.centroid_x, 2.0);
  EXPECT_DOUBLE_EQ(r.centroid_y, -0.5);
  EXPECT_NEAR(r.polar_moment, 2.0 * (4 + 1) / 12 + 2.0 * (4 + 0.25), 1e-14);
  // The right triangle (0,0), (3,0), (0,3): Ixx = Iyy = b h^3 / 12 about the origin = 81/12.
  const AreaMoments t = area_moments({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_DOUBLE_EQ(t.area, 4.5);
  EXPECT_DOUBLE_EQ(t.centroid_x, 1.0);
  EXPECT_NEAR(t.polar_moment, 2 * 81.0 / 12, 1e-13);
}

TEST(FuelTank, RectangleLiquidIsTheFilledRectangle) {
  const FuelTank t =
      read("[fuel]\nfill = 0.25\nfuel_density = 800\n[fuel.tank]\nwidth = 2\nheight = 0.4\ncentre = [1, 0.2]\n");
  const MassProperties m = t.liquid_mass();
  EXPECT_NEAR(m.mass, 800 * 2 * 0.1, 1e-12);
  EXPECT_NEAR(m.x, 1.0, 1e-14);
  EXPECT_NEAR(m.y, 0.05, 1e-14);
  EXPECT_NEAR(m.inertia_about_centre(), m.mass * (4 + 0.01) / 12, 1e-10);
  EXPECT_DOUBLE_EQ(t.fill, 0.25);
  const RectangularTank r = t.equivalent_rectangle();
  EXPECT_NEAR(r.width, 2, 1e-14);
  EXPECT_NEAR(r.depth, 0.1, 1e-14);
  EXPECT_NEAR(r.surface(), 0.1, 1e-14);
  EXPECT_NEAR(r.floor(), 0.0, 1e-14);
}

TEST(FuelTank, DensityRatioIsOverTheReferenceDensity) {
  const FuelTank t = read("[fuel]\nfill = 0.5\ndensity_ratio = 833.3\n[fuel.tank]\nwidth = 1\nheight = 1\n");
  EXPECT_NEAR(t.density, 833.3 * 1.2, 1e-9);
  EXPECT_NE(
      error_of("[fuel]\nfill = 0.5\ndensity_ratio = 800\nfuel_density = 800\n[fuel.tank]\nwidth = 1\nheight = 1\n")
          .find("density_ratio"),
      std::string::npos);
}

TEST(FuelTank, AerofoilTankFollowsTheProfileLessTheSkin) {
  const FuelTank t = read(
      "[fuel]\nfill = 0.4\n[fuel.tank]\nkind = \"aerofoil\"\nfrom_chord = 0.2\nto_chord = 0.6\nskin_chord = 0.005\n");
  const SymmetricAerofoil a = SymmetricAerofoil::naca64a010();
  const double b = 2, le = -b * (1 - 2);  // leading edge at body x = 2 m
  ASSERT_GT(t.geometry.outline.size(), 10u);
  for (const Point& p : t.geometry.outline) {
    const double xc = (p.x - le) / (2 * b);
    EXPECT_GE(xc, 0.2 - 1e-12);
    EXPECT_LE(xc, 0.6 + 1e-12);
    // Every vertex lies on the profile less the skin.
    EXPECT_NEAR(std::abs(p.y), 2 * b * (a.half_thickness(xc) - 0.005), 1e-12);
  }
  EXPECT_FALSE(t.geometry.crosses_itself());
  EXPECT_GT(t.geometry.signed_area(), 0);
  // 40 % by depth of the deepest section: the level is 0.4 of the way up.
  const Box box = t.box();
  EXPECT_NEAR(t.level, box.y_min + 0.4 * (box.y_max - box.y_min), 1e-12);
  EXPECT_NEAR(t.liquid_mass().mass, 800 * t.geometry.area_below(t.level), 1e-9);
}

TEST(FuelTank, AerofoilTankThinnerThanItsSkinIsRefused) {
  const std::string m = error_of(
      "[fuel]\nfill = 0.4\n[fuel.tank]\nkind = \"aerofoil\"\nfrom_chord = 0.5\nto_chord = 0.99\nskin_chord = 0.02\n");
  EXPECT_NE(m.find("skin_chord"), std::string::npos) << m;
  EXPECT_NE(m.find("tank.toml"), std::string::npos) << m;
}

TEST(FuelTank, PodLiesBelowTheAerofoil) {
  const FuelTank t = read(
      "[fuel]\nfill = 0.3\n[fuel.tank]\nkind = \"pod\"\ncentre_chord = [0.35, -0.12]\nlength_chord = "
      "0.35\nheight_chord = 0.08\n");
  const Box box = t.box();
  EXPECT_NEAR(box.y_max - box.y_min, 2 * 2 * 0.08, 1e-12);
  EXPECT_NEAR(box.x_max - box.x_min, 2 * 2 * 0.35, 1e-12);
  EXPECT_LT(box.y_max, -2 * 2 * 0.049);  // below the lower surface (half thickness under 0.0496 c there)
  // A pod pushed up into the aerofoil is refused, naming the key that placed it.
  const std::string m = error_of(
      "[fuel]\nfill = 0.3\n[fuel.tank]\nkind = \"pod\"\ncentre_chord = [0.35, -0.05]\nlength_chord = "
      "0.35\nheight_chord = 0.08\n");
  EXPECT_NE(m.find("centre_chord"), std::string::npos) << m;
  EXPECT_NE(m.find("inside the aerofoil"), std::string::npos) << m;
}

TEST(FuelTank, InternalRectangleThatCrossesTheSurfaceIsRefused) {
  // At x/c = 0.4 the NACA 64A010 is 0.0999 c thick: 0.4 m on a 4 m chord. A 0.3 m tall box fits,
  // a 0.5 m one does not.
  const std::string fits =
      "[fuel]\nfill = 0.4\n[fuel.tank]\nplacement = \"internal\"\nwidth = 0.4\nheight = 0.3\ncentre = [3.6, 0]\n";
  EXPECT_EQ(error_of(fits), "(no error)");
  const std::string m = error_of(
      "[fuel]\nfill = 0.4\n[fuel.tank]\nplacement = \"internal\"\nwidth = 0.4\nheight = 0.5\ncentre = [3.6, 0]\n");
  EXPECT_NE(m.find("centre"), std::string::npos) << m;
  EXPECT_NE(m.find("outside the aerofoil"), std::string::npos) << m;
}

TEST(FuelTank, BaffleOutsideItsTankIsRefused) {
  const std::string tank = "[fuel]\nfill = 0.4\n[fuel.tank]\nwidth = 1\nheight = 0.5\n";
  EXPECT_EQ(error_of(tank + "baffles = [[0, -0.25, 0, 0.1]]\n"), "(no error)");  // fixed to the floor
  const std::string m = error_of(tank + "baffles = [[2, 0, 3, 0]]\n");
  EXPECT_NE(m.find("baffles"), std::string::npos) << m;
  EXPECT_NE(m.find("does not lie inside the tank"), std::string::npos) << m;
  EXPECT_NE(error_of(tank + "baffles = [[0, 0, 0.9, 0]]\n").find("baffles"), std::string::npos);  // half out
}

TEST(FuelTank, OutlineThatCrossesItselfIsRefused) {
  const std::string m =
      error_of("[fuel]\nfill = 0.4\n[fuel.tank]\nkind = \"polygon\"\npoints = [[0, 0], [1, 1], [1, 0], [0, 1]]\n");
  EXPECT_NE(m.find("points"), std::string::npos) << m;
  EXPECT_NE(m.find("crosses itself"), std::string::npos) << m;
}

TEST(FuelTank, FillsAreReadOneWay) {
  const std::string tank = "[fuel.tank]\nwidth = 1\nheight = 0.5\n";
  EXPECT_NEAR(read("[fuel]\nfill_volume = 0.1\n" + tank).fill, 0.2, 1e-12);  // 0.1 m^2 over a 1 m floor: 0.1 m of 0.5
  EXPECT_DOUBLE_EQ(read("[fuel]\nfill = 1\n" + tank).fill, 1.0);             // full: every model takes (0, 1]
  EXPECT_TRUE(read("[fuel]\nfill = 1\n" + tank).full());
  EXPECT_NE(error_of("[fuel]\nfill = 0\n" + tank).find("fill"), std::string::npos);
  EXPECT_NE(error_of("[fuel]\nfill_volume = 0.6\n" + tank).find("capacity"), std::string::npos);
  EXPECT_NE(error_of("[fuel]\nfill = 0.4\nfill_volume = 0.1\n" + tank).find("exactly one"), std::string::npos);
  const FuelTank column = read("[fuel]\ncolumn = [0.2, 0.3]\n" + tank);
  EXPECT_NEAR(column.liquid_mass().x, -0.5 + 0.1, 1e-14);
}

}  // namespace

// The loads of aero_euler in SDK terms: the mapping of coefficients to SI loads, the meaning of a
// nose-up pitch for the grid, and the signs that come out of a flow: a positive angle of attack
// lifts, about the quarter chord the subsonic moment nearly vanishes, and about an axis ahead of
// the aerofoil the lift pitches the nose down.
#include "aero_euler/o_grid.hpp"
#include "aero_euler/section_flow.hpp"
#include "aero_euler/surface_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

namespace {

using namespace sloshwing::aero_euler;

TEST(EulerLoads, CoefficientsMapToLiftDragAndNoseUpMomentInSiUnits) {
  ReferenceFlow f;
  f.density = 1.2;
  f.sound_speed = 300;
  f.mach = 0.5;
  f.semichord = 0.75;
  const double q = 0.5 * 1.2 * 150.0 * 150.0, c = 1.5;
  const sloshwing::Loads l = section_loads({0.4, 0.02, -0.05}, f);
  EXPECT_DOUBLE_EQ(l.fy, 0.4 * q * c);
  EXPECT_DOUBLE_EQ(l.fx, 0.02 * q * c);
  EXPECT_DOUBLE_EQ(l.mz, -0.05 * q * c * c);
  // A force up and back on the body and a clockwise (nose-up, leading edge at -x) moment.
  const ForceCoefficients k = force_coefficients(0.01, 0.1, -0.002, 0.5);
  EXPECT_GT(k.cl, 0);
  EXPECT_GT(k.cd, 0);
  EXPECT_GT(k.cm, 0);
}

TEST(EulerLoads, NoseUpPitchRaisesTheLeadingEdge) {
  ReferenceFlow f;
  f.elastic_axis = -0.5;
  sloshwing::Motion m;
  m.theta = 0.1;
  m.omega = 2.0;
  const SectionPose pose = section_pose(m, f, true);
  const double le = -f.axis_chord_position();  // leading edge in body coordinates [chords]
  double rx, ry;
  pose.rotate(le, 0.0, rx, ry);
  EXPECT_GT(ry, 0.0);
  EXPECT_NEAR(ry, -le * std::sin(0.1), 1e-15);
  EXPECT_GT(pose.velocity_y(rx, ry), 0.0);  // and a nose-up rate moves it up
  pose.rotate(1 + le, 0.0, rx, ry);         // trailing edge
  EXPECT_LT(ry, 0.0);
}

TEST(EulerLoads, GridPlacementAndMomentAgreeWithTheSdkHelpers) {
  // The plugin places its grid in solver units (chords, a / c) with its own counter-clockwise turn;
  // every placed point, its grid velocity and the moment of a force must be what the SDK's
  // body_point and moment_about give in SI units.
  ReferenceFlow f;
  f.semichord = 0.75;
  f.sound_speed = 300;
  f.elastic_axis = -0.3;
  sloshwing::Motion m;
  m.x = 0.2;
  m.y = -0.1;
  m.theta = 0.3;
  m.vx = 4;
  m.vy = -7;
  m.omega = 5;
  const SectionPose pose = section_pose(m, f, true);
  const double c = f.chord(), a = f.sound_speed;
  for (const auto& [bx, by] :
       {std::pair{-0.35, 0.0}, std::pair{0.65, 0.0}, std::pair{0.1, 0.05}, std::pair{0.0, -0.04}}) {
    double rx, ry;
    pose.rotate(bx, by, rx, ry);
    const sloshwing::PointKinematics sdk = sloshwing::body_point(m, bx * c, by * c);
    EXPECT_NEAR((pose.x + rx) * c, sdk.x, 1e-14);
    EXPECT_NEAR((pose.y + ry) * c, sdk.y, 1e-14);
    EXPECT_NEAR(pose.velocity_x(rx, ry) * a, sdk.vx, 1e-12);
    EXPECT_NEAR(pose.velocity_y(rx, ry) * a, sdk.vy, 1e-12);
    // A force (fx, fy) at that point: the plugin's counter-clockwise moment, turned into cm and
    // mapped to SI loads, is the SDK's nose-up moment.
    const double fx = 0.3, fy = -0.8, moment_ccw = rx * fy - ry * fx;
    f.mach = 0.5;
    const sloshwing::Loads l = section_loads(force_coefficients(fx, fy, moment_ccw, f.mach), f);
    // Newtons per unit span of one solver force unit (rho a^2 c), over the coefficients' q = M^2 / 2.
    const double scale = f.density * a * a * c;
    EXPECT_NEAR(l.fx, fx * scale, 1e-9 * scale);
    EXPECT_NEAR(l.fy, fy * scale, 1e-9 * scale);
    EXPECT_NEAR(l.mz, sloshwing::moment_about(rx * c, ry * c, fx * scale, fy * scale), 1e-9 * scale);
  }
}

TEST(EulerLoads, AngleOfAttackLiftsAndTheQuarterChordMomentNearlyVanishes) {
  GridParameters g;
  g.cells_around = 96;
  g.cells_normal = 32;
  g.far_field_radius = 20;
  g.wall_spacing = 0.003;
  g.max_stretching = 1.3;
  const StructuredGrid grid = generate_o_grid(g, SymmetricAerofoil::naca64a010());
  ReferenceFlow f;
  f.mach = 0.5;
  f.elastic_axis = -0.5;  // quarter chord
  FlowSettings s;
  s.steady_mode = true;
  s.steady.max_iterations = 3000;
  s.steady.drop_orders = 4;
  SectionFlow flow(grid, f, s);
  sloshwing::Motion m;
  const double alpha = 2 * std::numbers::pi / 180;
  m.theta = alpha;
  const ForceCoefficients k = flow.initialize(m);
  ASSERT_TRUE(flow.report().converged);
  // Thin-aerofoil theory with Prandtl-Glauert: 2 pi alpha / beta = 0.253; thickness adds a little.
  const double thin = 2 * std::numbers::pi * alpha / std::sqrt(1 - 0.25);
  EXPECT_GT(k.cl, thin);
  EXPECT_LT(k.cl, 1.15 * thin);
  EXPECT_LT(std::abs(k.cm), 0.01);
  EXPECT_LT(std::abs(k.cd), 0.005);  // subsonic: no wave drag, only discretisation error

  // The same flow about Isogai's axis, half a chord ahead of the leading edge (a = -2): the lift
  // acts 0.75 chord behind it, so the moment is nose-down by about 0.75 cl.
  ReferenceFlow ahead = f;
  ahead.elastic_axis = -2.0;
  const BodyMetrics about_ahead = body_metrics(grid, ahead.axis_chord_position());
  const ForceCoefficients k2 =
      section_coefficients(about_ahead, flow.state(), section_pose(m, ahead, false), ahead.mach);
  EXPECT_NEAR(k2.cl, k.cl, 1e-12);
  EXPECT_NEAR(k2.cm, k.cm - 0.75 * (k.cl * std::cos(alpha) + k.cd * std::sin(alpha)), 1e-10);
}

}  // namespace

// The fluxes of aero_euler: the ALE flux and its wall limit, the characteristic far field, the JST
// residual of a uniform flow (zero on any moving grid), discrete conservation (interior fluxes
// cancel in the sum over all cells) and the residual smoothing's tridiagonal solves.
#include "aero_euler/boundary_conditions.hpp"
#include "aero_euler/cube_root.hpp"
#include "aero_euler/grid_metrics.hpp"
#include "aero_euler/jst_scheme.hpp"
#include "aero_euler/o_grid.hpp"
#include "aero_euler/residual_smoothing.hpp"

#include "euler_test_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using namespace sloshwing::aero_euler;

BodyMetrics coarse_metrics() { return body_metrics(test::small_grid(), 0.25); }

TEST(EulerFlux, AleFluxIsThePhysicalFluxRelativeToTheFace) {
  const Primitive w{1.3, 0.7, -0.2, 0.9};
  const Conserved U = conserved(w);
  const double sx = 0.3, sy = -0.4, vg = 0.05;
  const Conserved f = ale_flux(w, U[3], sx, sy, vg);
  const double qn = w.u * sx + w.v * sy;
  EXPECT_DOUBLE_EQ(f[0], w.rho * (qn - vg));
  EXPECT_DOUBLE_EQ(f[1], w.rho * w.u * (qn - vg) + w.p * sx);
  EXPECT_DOUBLE_EQ(f[2], w.rho * w.v * (qn - vg) + w.p * sy);
  EXPECT_NEAR(f[3], (U[3] + w.p) * qn - U[3] * vg, 1e-15);
  // A face moving with the flow passes no mass: the flux is the wall flux.
  const Conserved wall = wall_flux(w.p, sx, sy, qn);
  const Conserved same = ale_flux(w, U[3], sx, sy, qn);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(same[k], wall[k], 1e-15);
}

TEST(EulerFlux, FarFieldKeepsTheFreeStreamOnAMovingFace) {
  const Primitive inf = free_stream(0.8);
  for (double angle : {0.0, 1.0, 2.0, 3.0, 4.5}) {
    const double nx = std::cos(angle), ny = std::sin(angle);
    const Primitive b = far_field_state(inf, inf, nx, ny, 0.1 * std::sin(3 * angle));
    EXPECT_NEAR(b.rho, inf.rho, 1e-14);
    EXPECT_NEAR(b.u, inf.u, 1e-14);
    EXPECT_NEAR(b.v, inf.v, 1e-14);
    EXPECT_NEAR(b.p, inf.p, 1e-14);
  }
  // Subsonic inflow takes the free-stream entropy whatever the interior.
  const Primitive in{1.2, 0.5, 0.1, 0.8};
  const Primitive b = far_field_state(in, inf, -1, 0, 0);
  EXPECT_NEAR(b.p / std::pow(b.rho, gamma_gas), inf.p / std::pow(inf.rho, gamma_gas), 1e-14);
}

TEST(EulerFlux, UniformFlowHasNoResidualOnAMovingGrid) {
  const BodyMetrics m = coarse_metrics();
  JstScheme scheme(m, DissipationSettings{}, 0.7, InnerBoundary::far_field);
  SectionPose pose;
  pose.cos_turn = std::cos(0.3);
  pose.sin_turn = std::sin(0.3);
  pose.vx = 0.1;
  pose.vy = -0.2;
  pose.spin = 0.4;
  MovingGeometry g;
  place_grid(m, pose, g);
  scheme.set_geometry(g);
  const std::vector<Conserved> U(m.cell_count(), conserved(free_stream(0.7)));
  ASSERT_EQ(scheme.update_primitives(U), -1);
  scheme.update_spectral_radii();
  std::vector<Conserved> Q, D;
  scheme.convective_residual(U, Q);
  scheme.dissipative_residual(U, D);
  for (std::size_t c = 0; c < m.cell_count(); ++c)
    for (int k = 0; k < 4; ++k) {
      ASSERT_LT(std::abs(Q[c][k]) / m.area[c], 1e-12) << "cell " << c;
      // Differences of equal states: zero up to the round-off of the spectral-radius scaling
      // (contracted multiply-adds leave ~1e-19 where the states are O(1)).
      ASSERT_LT(std::abs(D[c][k]), 1e-15) << "cell " << c;
    }
}

TEST(EulerFlux, InteriorFluxesCancelInTheSumOverTheCells) {
  // Discrete conservation: summed over all cells, the residual is what crosses the wall and the
  // far field, for any (non-uniform) state.
  const BodyMetrics m = coarse_metrics();
  JstScheme scheme(m, DissipationSettings{}, 0.6, InnerBoundary::slip_wall);
  MovingGeometry g;
  place_grid(m, SectionPose{}, g);
  scheme.set_geometry(g);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  std::vector<Conserved> U(m.cell_count());
  for (auto& u : U)
    u = conserved({1 + noise(random), 0.6 + noise(random), noise(random), 1 / gamma_gas + noise(random)});
  ASSERT_EQ(scheme.update_primitives(U), -1);
  scheme.update_spectral_radii();
  std::vector<Conserved> Q, D;
  scheme.convective_residual(U, Q);
  scheme.dissipative_residual(U, D);
  // Boundary fluxes: out through the far field, in through the wall (its face vector points into
  // the domain).
  Conserved boundary{0, 0, 0, 0};
  for (int i = 0; i < m.ni; ++i) {
    const MovingFace& far = g.j_faces[i + m.ni * m.nj];
    const double len = std::hypot(far.sx, far.sy);
    const Primitive b =
        far_field_state(primitive(U[m.cell(i, m.nj - 1)]), free_stream(0.6), far.sx / len, far.sy / len, 0.0);
    const Conserved out = ale_flux(b, conserved(b)[3], far.sx, far.sy, 0.0);
    const MovingFace& wall = g.j_faces[i];
    const Conserved in = wall_flux(scheme.wall_pressure_at(i), wall.sx, wall.sy, 0.0);
    for (int k = 0; k < 4; ++k) boundary[k] += out[k] - in[k];
  }
  for (int k = 0; k < 4; ++k) {
    double total = 0, dissipation = 0, scale = 0;
    for (std::size_t c = 0; c < m.cell_count(); ++c) {
      total += Q[c][k];
      dissipation += D[c][k];
      scale += std::abs(Q[c][k]) + std::abs(D[c][k]);
    }
    EXPECT_NEAR(total, boundary[k], 1e-13 * scale) << "component " << k;
    EXPECT_NEAR(dissipation, 0.0, 1e-13 * scale) << "component " << k;  // none at the boundaries
  }
}

TEST(EulerSmoothing, SolvesTheVariableCoefficientSystems) {
  const int ni = 20, nj = 9;
  ResidualSmoother s(ni, nj, SmoothingCoefficients{2.5, 0.125});
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0.1, 10);
  std::vector<double> li(ni * nj), lj(ni * nj);
  for (int c = 0; c < ni * nj; ++c) {
    li[c] = u(random);
    lj[c] = u(random);
  }
  s.set_coefficients(li, lj);
  std::vector<Conserved> R(ni * nj), S;
  for (auto& r : R)
    for (double& x : r) x = u(random) - 5;
  S = R;
  s.smooth(S);
  // Apply (1 - eps_j d2_j) then (1 - eps_i d2_i) (the order the smoother inverts them in).
  auto at = [&](std::vector<Conserved>& v, int i, int j) -> Conserved& { return v[((i % ni) + ni) % ni + ni * j]; };
  std::vector<Conserved> T(S.size()), V(S.size());
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      for (int k = 0; k < 4; ++k) {
        const double e = s.eps_j()[i + ni * j], x = at(S, i, j)[k];
        const double down = j > 0 ? at(S, i, j - 1)[k] - x : 0, up = j < nj - 1 ? at(S, i, j + 1)[k] - x : 0;
        at(T, i, j)[k] = x - e * (down + up);
      }
  double error = 0;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      for (int k = 0; k < 4; ++k) {
        const double e = s.eps_i()[i + ni * j], x = at(T, i, j)[k];
        at(V, i, j)[k] = x - e * (at(T, i - 1, j)[k] + at(T, i + 1, j)[k] - 2 * x);
        error = std::max(error, std::abs(at(V, i, j)[k] - at(R, i, j)[k]));
      }
  EXPECT_LT(error, 1e-12);
  // The stronger direction of a long thin cell gets the larger coefficient.
  li.assign(ni * nj, 1.0);
  lj.assign(ni * nj, 50.0);
  s.set_coefficients(li, lj);
  EXPECT_GT(s.eps_j()[0], 0.5);
  EXPECT_EQ(s.eps_i()[0], 0.0);
}

TEST(EulerCubeRoot, AgreesWithTheLibraryToAFewUnitsInTheLastPlace) {
  // The dissipation's directional scaling takes (lambda_j / lambda_i)^(2/3) through cube_root; the
  // ratios of the spectral radii span many decades on stretched grids.
  double worst = 0;
  for (double e = -30; e <= 30; e += 0.001) {
    const double x = std::pow(10.0, e), exact = std::cbrt(x);
    worst = std::max(worst, std::abs(cube_root(x) - exact) / exact);
  }
  EXPECT_LT(worst, 1e-15);  // about 4.5 units in the last place
  EXPECT_EQ(cube_root(1.0), 1.0);
  EXPECT_EQ(cube_root(8.0), 2.0);
}

}  // namespace

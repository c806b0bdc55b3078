// The p-k flutter solver's parts: Theodorsen's function and Jones's approximation of it, the
// aerodynamic matrix, the structure at zero speed, the p-k roots and the flutter-point search.
#include "flutter/pk_solver.hpp"
#include "aero_linear/indicial_lift.hpp"
#include "flutter/aerodynamic_matrix.hpp"
#include "flutter/flutter_point.hpp"
#include "flutter/static_divergence.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

using namespace sloshwing;
using namespace sloshwing::flutter;
constexpr double pi = std::numbers::pi;

TypicalSection isogai_case_a() { return section_of({60, 1.8, 3.48, 1.0}, -2.0); }
TypicalSection hodges_pierce() { return section_of({20, 0.1, 0.24, 0.4}, -0.2); }

TEST(Theodorsen, QuasiSteadyAndHighFrequencyLimits) {
  EXPECT_EQ(theodorsen_exact(0.0), std::complex<double>(1.0));
  EXPECT_NEAR(std::abs(theodorsen_exact(1e-6) - 1.0), 0.0, 2e-5);  // C = 1 + O(k ln k)
  // C(k) = 1/2 - i/(8k) + O(1/k^2) for large k.
  for (double k : {1e3, 1e5}) {
    EXPECT_NEAR(theodorsen_exact(k).real(), 0.5, 1e-5) << k;
    EXPECT_NEAR(theodorsen_exact(k).imag(), -1 / (8 * k), 1e-3 / k) << k;
  }
  EXPECT_EQ(theodorsen_exact(-0.3), std::conj(theodorsen_exact(0.3)));
}

TEST(Theodorsen, TabulatedValues) {
  // F and G to 4 decimals as tabulated by Bisplinghoff, Ashley & Halfman (1955), table 5-1, and
  // Fung, An Introduction to the Theory of Aeroelasticity, table 6.1.
  struct Row {
    double k, F, G;
  };
  for (const Row& r : {Row{0.1, 0.8319, -0.1723}, Row{0.5, 0.5979, -0.1507}, Row{1.0, 0.5394, -0.1003}}) {
    const auto c = theodorsen_exact(r.k);
    EXPECT_NEAR(c.real(), r.F, 5e-5) << "k = " << r.k;
    EXPECT_NEAR(c.imag(), r.G, 5e-5) << "k = " << r.k;
  }
}

TEST(Theodorsen, JonesApproximationIsWithinTwoPercentOfExact) {
  // Both limits are exact by construction (1 - 0.165 - 0.335 = 1/2).
  EXPECT_NEAR(std::abs(theodorsen_jones(0.0) - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(theodorsen_jones(1e9) - 0.5), 0.0, 1e-9);
  // Between k = 0.01 and 1 the error stays below 0.02 = 2% of C(0); relative to |C(k)| it peaks at
  // 2.3% near k = 0.56, where |C| has dropped to 0.6.
  double worst = 0;
  for (int i = 0; i <= 400; ++i) {
    const double k = std::pow(10.0, -2.0 + 2.0 * i / 400);
    worst = std::max(worst, std::abs(theodorsen_jones(k) - theodorsen_exact(k)));
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(worst, 0.005);  // an approximation, not a second copy of the exact function
  EXPECT_EQ(theodorsen(0.3, TheodorsenModel::jones), theodorsen_jones(0.3));
  EXPECT_EQ(theodorsen(0.3, TheodorsenModel::exact), theodorsen_exact(0.3));
}

TEST(AerodynamicMatrix, SteadyFlowIsTwoPiAtTheQuarterChord) {
  const double a = -0.3;
  const Eigen::Matrix2cd q = aerodynamic_matrix(a, 0.0, AeroOptions{});
  // Plunge at k = 0 is a translation and makes no load; pitch gives lift 2 pi alpha (acting up, so
  // -2 pi on the downward plunge equation) and the nose-up moment 2 pi (a + 1/2) alpha.
  EXPECT_NEAR(std::abs(q(0, 0)), 0, 1e-15);
  EXPECT_NEAR(std::abs(q(1, 0)), 0, 1e-15);
  EXPECT_NEAR(std::abs(q(0, 1) - (-2 * pi)), 0, 1e-12);
  EXPECT_NEAR(std::abs(q(1, 1) - 2 * pi * (a + 0.5)), 0, 1e-12);
}

TEST(AerodynamicMatrix, HighFrequencyLimitIsTheApparentMass) {
  // For k -> infinity the k^2 (acceleration) terms dominate: Q / k^2 -> pi [1 -a; -a 1/8 + a^2], the
  // symmetric apparent mass of the flat plate about the elastic axis.
  const double a = -0.3, k = 1e5;
  const Eigen::Matrix2cd q = aerodynamic_matrix(a, k, AeroOptions{}) / (k * k);
  Eigen::Matrix2d apparent;
  apparent << 1, -a, -a, 0.125 + a * a;
  EXPECT_LT((q - (pi * apparent).cast<std::complex<double>>()).norm(), 1e-4);
}

TEST(AerodynamicMatrix, PrandtlGlauertMatchesTheTimeDomainModel) {
  // The same compressible circulatory lag as the aero_linear plugin: lift slope 2 pi / beta at
  // k = 0, and at any k the harmonic response of its two Jones lag states with rates scaled by beta^2.
  const double mach = 0.6, beta = 0.8;
  const AeroOptions pg{TheodorsenModel::jones, Compressibility::prandtl_glauert, mach};
  EXPECT_DOUBLE_EQ(prandtl_glauert_beta(pg), beta);
  EXPECT_NEAR(std::abs(aerodynamic_matrix(-0.3, 0.0, pg)(0, 1) - (-2 * pi / beta)), 0, 1e-12);

  sloshwing::aero_linear::FlowScales flow;
  flow.semichord = 0.5;
  flow.speed = 40;
  flow.beta = beta;
  const sloshwing::aero_linear::WagnerApproximation w;
  const auto rates = sloshwing::aero_linear::IndicialLift(flow, w).rates();
  for (double k : {0.02, 0.2, 1.0}) {
    const std::complex<double> iw(0, k * flow.speed / flow.semichord);
    // dz/dt = Q - r z gives z = Q / (i w + r); the effective downwash is divided by beta.
    const std::complex<double> plugin =
        ((1 - w.A1 - w.A2) + w.A1 * rates[0] / (iw + rates[0]) + w.A2 * rates[1] / (iw + rates[1])) / beta;
    EXPECT_NEAR(std::abs(circulatory_lag(k, pg) - plugin), 0, 1e-12) << "k = " << k;
  }
  EXPECT_THROW(prandtl_glauert_beta(AeroOptions{TheodorsenModel::exact, Compressibility::prandtl_glauert, 1.0}),
               std::invalid_argument);
  // Without compressibility the Mach number is not used.
  EXPECT_EQ(circulatory_lag(0.2, AeroOptions{TheodorsenModel::exact, Compressibility::none, 0.6}),
            theodorsen_exact(0.2));
}

TEST(PkSolver, ZeroSpeedGivesTheWindOffFrequencies) {
  // Isogai case A: the roots of r^2 (1 - w^2)^2 = x_a^2 w^4, w^2 = r / (r +- x_a) with r = sqrt(3.48),
  // i.e. 0.713394 and 5.337703 (quoted as 0.713 and 5.34 in the paper's section 5.2).
  const double r = std::sqrt(3.48);
  const PkResult sweep = solve_pk(isogai_case_a(), AeroOptions{}, {0.0});
  ASSERT_EQ(sweep.roots.size(), 1u);
  EXPECT_NEAR(sweep.roots[0][0].frequency_ratio(), std::sqrt(r / (r + 1.8)), 1e-12);
  EXPECT_NEAR(sweep.roots[0][1].frequency_ratio(), std::sqrt(r / (r - 1.8)), 1e-11);
  EXPECT_NEAR(sweep.roots[0][0].frequency_ratio(), 0.7134, 5e-5);
  EXPECT_NEAR(sweep.roots[0][1].frequency_ratio(), 5.34, 5e-3);
  for (const ModeRoot& m : sweep.roots[0]) {
    EXPECT_EQ(m.damping_ratio(), 0.0);
    EXPECT_TRUE(m.converged);
  }
}

TEST(PkSolver, StructuralDampingAndFuelFactorFollowThePlugin) {
  // Without static imbalance the modes are the uncoupled ones: damping ratios as given, and
  // frequencies sqrt(f_s) sigma and sqrt(f_s) (f_s scales the stiffness).
  const TypicalSection s = section_of({20, 0.0, 0.25, 0.5, 1.5, 0.02, 0.05}, -0.2);
  const ModeRoots modes = wind_off_modes(s);
  const double omega_h = std::sqrt(1.5) * 0.5, omega_alpha = std::sqrt(1.5);
  EXPECT_NEAR(std::abs(modes[0].p), omega_h, 1e-12);
  EXPECT_NEAR(modes[0].damping_ratio(), 0.02, 1e-12);
  EXPECT_NEAR(std::abs(modes[1].p), omega_alpha, 1e-12);
  EXPECT_NEAR(modes[1].damping_ratio(), 0.05, 1e-12);
}

TEST(PkSolver, LowSpeedLimitCarriesTheAirsApparentMass) {
  // As V -> 0+ the circulatory terms vanish (O(V) damping, O(V^2) stiffness) but the apparent mass
  // (f_s/mu)[1 -a; -a 1/8 + a^2] stays: the roots tend to those of the structure carrying it.
  const TypicalSection s = isogai_case_a();
  const StructuralMatrices m = structural_matrices(s);
  Eigen::Matrix2d apparent;
  apparent << 1, -s.elastic_axis, -s.elastic_axis, 0.125 + s.elastic_axis * s.elastic_axis;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> loaded(m.stiffness,
                                                                         m.mass + apparent / s.mass_ratio());
  const PkResult sweep = solve_pk(s, AeroOptions{}, {1e-5});
  for (int i = 0; i < mode_count; ++i) {
    EXPECT_NEAR(sweep.roots[0][i].frequency_ratio(), std::sqrt(loaded.eigenvalues()(i)), 1e-4) << i;
    EXPECT_TRUE(sweep.roots[0][i].converged);
  }
  // The effect is real: the loaded frequencies differ from the wind-off ones by more than that.
  EXPECT_GT(std::abs(std::sqrt(loaded.eigenvalues()(0)) - wind_off_modes(s)[0].frequency_ratio()), 1e-3);
}

TEST(PkSolver, EveryRootSolvesTheFlutterDeterminantAtItsOwnReducedFrequency) {
  const TypicalSection s = hodges_pierce();
  const PkResult sweep = solve_pk(s, AeroOptions{}, speed_range(0.05, 4.0, 80));
  for (std::size_t i = 0; i < sweep.speeds.size(); ++i)
    for (const ModeRoot& root : sweep.roots[i]) {
      ASSERT_TRUE(root.converged) << "V = " << sweep.speeds[i];
      const double v = sweep.speeds[i], k = root.reduced_frequency(v);
      const Eigen::Matrix2cd f = flutter_matrix(s, AeroOptions{}, v, k, root.p);
      // Relative to the size of the matrix: singular to round-off.
      EXPECT_LT(std::abs(f.determinant()) / f.squaredNorm(), 1e-10) << "V = " << v;
    }
}

TEST(PkSolver, ModesAreFollowedByContinuity) {
  // Hodges & Pierce's section: the pitch mode (mode 2, from w/w_a ~ 1) falls towards the plunge
  // mode before flutter. Each branch must move smoothly and the two must stay distinct.
  const PkResult sweep = solve_pk(hodges_pierce(), AeroOptions{}, speed_range(0, 3 * std::sqrt(20.0), 201));
  for (std::size_t i = 2; i < sweep.speeds.size(); ++i) {
    EXPECT_GT(std::abs(sweep.roots[i][0].p - sweep.roots[i][1].p), 0.05) << "V = " << sweep.speeds[i];
    for (int m = 0; m < mode_count; ++m)
      EXPECT_LT(std::abs(sweep.roots[i][m].p - sweep.roots[i - 1][m].p), 0.1)
          << "mode " << m + 1 << " jumps at V = " << sweep.speeds[i];
  }
  EXPECT_GT(sweep.roots.back()[1].damping_ratio(), -1.0);
  EXPECT_LT(sweep.roots[40][1].damping_ratio(), 0.0);  // V = 2.68, past flutter
}

TEST(PkSolver, RefusesSpeedsItCannotFollow) {
  EXPECT_THROW(solve_pk(hodges_pierce(), AeroOptions{}, {1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(solve_pk(hodges_pierce(), AeroOptions{}, {-1.0}), std::invalid_argument);
  EXPECT_THROW(solve_pk(hodges_pierce(), AeroOptions{}, {NAN}), std::invalid_argument);
  EXPECT_THROW(speed_range(1.0, 1.0, 10), std::invalid_argument);
  const auto v = speed_range(0.0, 2.0, 5);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v[1], 0.5);
  EXPECT_EQ(v.back(), 2.0);
}

TEST(FlutterPoint, IndependentOfTheSweepResolution) {
  const TypicalSection s = hodges_pierce();
  const auto coarse = find_flutter(s, AeroOptions{}, solve_pk(s, AeroOptions{}, speed_range(0, 4, 9)));
  const auto fine = find_flutter(s, AeroOptions{}, solve_pk(s, AeroOptions{}, speed_range(0, 4, 801)));
  ASSERT_TRUE(coarse && fine);
  EXPECT_NEAR(coarse->speed_index, fine->speed_index, 1e-6);
  EXPECT_NEAR(coarse->frequency_ratio, fine->frequency_ratio, 1e-5);
  EXPECT_EQ(coarse->mode, 1);
  EXPECT_DOUBLE_EQ(fine->flutter_speed_index, fine->speed_index / std::sqrt(20.0));
  EXPECT_NEAR(fine->reduced_frequency, fine->frequency_ratio / fine->speed_index, 1e-15);
  // The root there is neutral to the tolerance of the bisection.
  const ModeRoot root = converge_mode(s, AeroOptions{}, fine->speed_index, {0.0, fine->frequency_ratio});
  EXPECT_NEAR(root.damping_ratio(), 0.0, 1e-6);
}

TEST(FlutterPoint, NoneBelowTheFlutterSpeed) {
  const TypicalSection s = hodges_pierce();
  EXPECT_FALSE(find_flutter(s, AeroOptions{}, solve_pk(s, AeroOptions{}, speed_range(0, 2.0, 41))));
}

TEST(FlutterPoint, StructuralDampingRaisesTheFlutterSpeed) {
  const TypicalSection damped = section_of({20, 0.1, 0.24, 0.4, 1.0, 0.02, 0.02}, -0.2);
  const auto speeds = speed_range(0, 4, 81);
  const auto bare = find_flutter(hodges_pierce(), AeroOptions{}, solve_pk(hodges_pierce(), AeroOptions{}, speeds));
  const auto with_damping = find_flutter(damped, AeroOptions{}, solve_pk(damped, AeroOptions{}, speeds));
  ASSERT_TRUE(bare && with_damping);
  EXPECT_GT(with_damping->speed_index, bare->speed_index + 0.02);
}

TEST(StaticDivergence, ClosedFormIsWhereTheSteadyStiffnessVanishes) {
  // Hodges & Pierce's section: V_D^2 = mu r^2 / (2 (a + 1/2)) = 20 * 0.24 / 0.6 = 8.
  const TypicalSection s = hodges_pierce();
  const auto v_d = divergence_speed_index(s, AeroOptions{});
  ASSERT_TRUE(v_d);
  EXPECT_NEAR(*v_d, std::sqrt(8.0), 1e-12);
  // There the stiffness of the section in steady flow, f_s K - A(k = 0), the flutter matrix at
  // p = 0 and k = 0, is singular: its determinant changes sign.
  auto static_determinant = [&](double v) { return flutter_matrix(s, AeroOptions{}, v, 0.0, 0.0).determinant(); };
  EXPECT_NEAR(static_determinant(*v_d).real(), 0.0, 1e-12);
  EXPECT_GT(static_determinant(0.99 * *v_d).real(), 1e-4);
  EXPECT_LT(static_determinant(1.01 * *v_d).real(), -1e-4);
  // Isogai's elastic axis is half a chord ahead of the leading edge: no divergence.
  EXPECT_FALSE(divergence_speed_index(isogai_case_a(), AeroOptions{}));
}

}  // namespace

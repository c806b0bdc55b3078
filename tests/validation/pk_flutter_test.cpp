// Flutter speeds of the p-k solver on Theodorsen's function against published values, against the
// time-domain aero_linear model (the like-for-like check of the Jones option), and through the
// `sloshwing flutter` command on the reference case.
#include "flutter/flutter_point.hpp"
#include "flutter/pk_solver.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

using namespace sloshwing::flutter;
using namespace sloshwing::test;

TypicalSection hodges_pierce() { return section_of({20, 0.1, 0.24, 0.4}, -0.2); }
TypicalSection isogai_case_a() { return section_of({60, 1.8, 3.48, 1.0}, -2.0); }

FlutterPoint flutter_of(const TypicalSection& s, const AeroOptions& aero) {
  const auto point = find_flutter(s, aero);
  if (!point) throw std::runtime_error("no flutter found");
  return *point;
}

// At a neutral root the motion is harmonic, where Theodorsen's loads are exact: the flutter
// determinant at p = i w must vanish (the k method's condition), whatever p-k did to get there.
// Relative to the matrix's size; `speed_scale` moves the speed off the point, to show the check is
// sensitive. At the point it is as small as the bisection's 1e-6 in V allows (about 1e-8).
double harmonic_determinant(const TypicalSection& s, const AeroOptions& aero, const FlutterPoint& f,
                            double speed_scale = 1.0) {
  const Eigen::Matrix2cd m =
      flutter_matrix(s, aero, speed_scale * f.speed_index, f.reduced_frequency / speed_scale, {0.0, f.frequency_ratio});
  return std::abs(m.determinant()) / m.squaredNorm();
}

TEST(PkFlutter, HodgesPierceSection) {
  // Reference: Hodges & Pierce, Introduction to Structural Dynamics and Aeroelasticity (2nd ed.,
  // 2011), ch. 5: a = -1/5, x_theta = 1/10, mu = 20, r^2 = 6/25, sigma = 2/5 flutters at about
  // U/(b w_theta) = 2.17 by the p-k method on Theodorsen's function.
  // This solver: 2.1839, w/w_a = 0.6490 (k = 0.2972), the pitch mode (mode 2).
  // Tolerance 0.02 (1%): the reference is quoted to three figures and the computed value lies 0.6%
  // above it. The neutral point itself is checked by the harmonic determinant.
  const TypicalSection s = hodges_pierce();
  const FlutterPoint f = flutter_of(s, AeroOptions{});
  std::cout << "Hodges & Pierce: V = " << f.speed_index << ", w/w_a = " << f.frequency_ratio
            << ", k = " << f.reduced_frequency << ", mode " << f.mode + 1 << "\n";
  EXPECT_NEAR(f.speed_index, 2.17, 0.02);
  EXPECT_EQ(f.mode, 1);
  EXPECT_GT(f.frequency_ratio,
            wind_off_modes(s)[0].frequency_ratio());  // between the two wind-off frequencies 0.40 and 1.03
  EXPECT_LT(f.frequency_ratio, 1.0);
  EXPECT_LT(harmonic_determinant(s, AeroOptions{}, f), 1e-7);
  EXPECT_GT(harmonic_determinant(s, AeroOptions{}, f, 1.01), 1e-5);
}

TEST(PkFlutter, IsogaiCaseAIncompressible) {
  // Reference: V_f = V / sqrt(mu) ~ 2.37 for Isogai's case A (mu 60, x_a 1.8, r_a^2 3.48,
  // sigma 1, a = -2) with incompressible Theodorsen aerodynamics, an estimate quoted to three
  // figures (the boundaries Isogai 1979 and Alonso & Jameson 1994 publish are transonic).
  // This solver: V = 18.3788, V_f = 2.37269, w/w_a = 2.5348, the mode that starts at 0.713.
  // Tolerance 0.01: the last quoted figure. The harmonic determinant checks the neutral point.
  const TypicalSection s = isogai_case_a();
  const FlutterPoint f = flutter_of(s, AeroOptions{});
  std::cout << "Isogai case A, M = 0: V = " << f.speed_index << ", V_f = " << f.flutter_speed_index
            << ", w/w_a = " << f.frequency_ratio << ", mode " << f.mode + 1 << "\n";
  EXPECT_NEAR(f.flutter_speed_index, 2.37, 0.01);
  EXPECT_EQ(f.mode, 0);
  EXPECT_LT(harmonic_determinant(s, AeroOptions{}, f), 1e-7);
  EXPECT_GT(harmonic_determinant(s, AeroOptions{}, f, 1.01), 1e-5);
}

TEST(PkFlutter, JonesApproximationMovesTheFlutterSpeedByUnderOnePercent) {
  // Jones's C(k) is within 0.02 of Theodorsen's (pk_solver_test); on these sections it moves the
  // flutter speed by 0.6% (Hodges & Pierce 2.1704 against 2.1839, Isogai 2.3870 against 2.3727).
  const AeroOptions jones{TheodorsenModel::jones};
  for (const TypicalSection& s : {hodges_pierce(), isogai_case_a()}) {
    const double exact = flutter_of(s, AeroOptions{}).speed_index, approximate = flutter_of(s, jones).speed_index;
    std::cout << "mu " << s.mass_ratio() << ": exact " << exact << ", Jones " << approximate << "\n";
    EXPECT_NEAR(approximate / exact, 1.0, 0.01);
    EXPECT_NE(approximate, exact);
  }
}

// Growth of |alpha| over the second half of a time-domain run: the largest |alpha| in the last
// quarter over the largest in the second quarter (> 1 grows, < 1 decays).
double time_domain_growth(double speed_index, const std::string& extra_sets, const std::string& tag) {
  const auto out = scratch_dir() / tag;
  std::ostringstream sets;
  sets.precision(17);
  // The linear section's pitch limit exists to stop runs of real wings; here the growth itself is
  // the measurement. A tight coupling tolerance keeps the partitioned solution on the monolithic one.
  sets << " --set structure.speed_index=" << speed_index << " --set structure.limit_alpha_deg=1e12"
       << " --set structure.limit_h=1e12 --set coupling.tolerance=1e-8 --set simulation.vtk_every=0" << extra_sets;
  const auto r = run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_linear_flutter.toml") +
                               " -q --no-progress --out " + quote(out.string()) + sets.str());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto alpha = read_h5_doubles(out / "history.h5", "/history/scalars/structure/alpha");
  const std::size_t n = alpha.size();
  if (n < 8) return NAN;
  auto largest = [&](std::size_t from, std::size_t to) {
    double m = 0;
    for (std::size_t i = from; i < to; ++i) m = std::max(m, std::abs(alpha[i]));
    return m;
  };
  return largest(3 * n / 4, n) / largest(n / 4, n / 2);
}

TEST(PkFlutter, TimeDomainJonesModelChangesStabilityAtThePkFlutterSpeed) {
  // The aero_linear plugin integrates Jones's indicial function in time, so its response must turn
  // from decaying to growing where p-k with Jones's C(k) puts the boundary. Reference: the p-k
  // value with --theodorsen jones (V_f = 2.38695 incompressible, 2.25329 with Prandtl-Glauert at
  // M = 0.5). Tolerance: 1% either side of it. There |alpha| falls by a factor 0.002 (0.015 at
  // M = 0.5) and grows by 1000 (110) from the second to the last quarter of the 40 periods, so the
  // bounds 0.5 and 2 leave a wide margin (an integration of the same equations at 200 steps per
  // period turns neutral within 0.02% of the p-k speed).
  struct Condition {
    double mach;
    std::string sets;
  };
  for (const Condition& c : {Condition{0.0, ""}, Condition{0.5,
                                                           " --set reference.sound_speed=200 --set "
                                                           "aerodynamics.compressibility='\"prandtl_glauert\"'"}}) {
    AeroOptions aero{TheodorsenModel::jones};
    if (c.mach > 0) aero = AeroOptions{TheodorsenModel::jones, Compressibility::prandtl_glauert, c.mach};
    const double v_f = flutter_of(isogai_case_a(), aero).flutter_speed_index;
    const double below = time_domain_growth(0.99 * v_f, c.sets, "below_" + std::to_string(c.mach));
    const double above = time_domain_growth(1.01 * v_f, c.sets, "above_" + std::to_string(c.mach));
    std::cout << "M = " << c.mach << ": p-k V_f = " << v_f << "; time-domain growth " << below << " at -1%, " << above
              << " at +1%\n";
    EXPECT_LT(below, 0.5) << "M = " << c.mach;
    EXPECT_GT(above, 2.0) << "M = " << c.mach;
  }
}

TEST(PkFlutter, CommandReportsTheReferenceCase) {
  const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/hodges_pierce_pk.toml";
  const auto out = scratch_dir();
  auto r = run_sloshwing("flutter " + quote(case_file) + " --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const FlutterPoint f = flutter_of(hodges_pierce(), AeroOptions{});
  auto fixed6 = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6f", x);
    return std::string(text);
  };
  for (const char* label : {"V = U/(b w_a)", "V_f = V/sqrt(mu)", "w/w_a"})
    EXPECT_NE(r.output.find(label), std::string::npos) << r.output;
  for (double value : {f.speed_index, f.flutter_speed_index, f.frequency_ratio})
    EXPECT_NE(r.output.find("= " + fixed6(value)), std::string::npos) << fixed6(value) << "\n" << r.output;
  const std::string csv = read_text(out / "flutter.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "V,V_f,zeta_1,omega_ratio_1,zeta_2,omega_ratio_2");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 202);  // header and 201 speeds

  // The same section from options, in a range without flutter: a result, not an error.
  r = run_sloshwing("flutter --mass-ratio 20 --xa 0.1 --ra2 0.24 --sigma 0.4 --a -0.2 --v-max 2 --csv " +
                    quote((out / "low.csv").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no flutter"), std::string::npos) << r.output;

  // Bad input is reported like the case reader reports it, with exit code 2.
  r = run_sloshwing("flutter " + quote(case_file) + " --set structure.radius_of_gyration_sq=0.001 --out " +
                    quote(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[structure] radius_of_gyration_sq"), std::string::npos) << r.output;
  r = run_sloshwing("flutter --mass-ratio 20 --xa 0.1 --ra2 0.24 --sigma 0.4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--a"), std::string::npos) << r.output;

  // The section comes from the structure plugin (Structure::linear_section): one that states no
  // linear section is refused at its plugin line, naming it.
  r = run_sloshwing("flutter " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/slosh_box.toml") +
                    " --set reference.elastic_axis=0 --out " + quote(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[structure] plugin: sloshwing flutter analyses a structure that states its equations as a "
                          "linear pitch-plunge section"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'hinged_box' does not"), std::string::npos) << r.output;

  // The case is also a valid time-domain case.
  r = run_sloshwing("run " + quote(case_file) + " -q --no-progress --set simulation.periods=1 --out " +
                    quote((out / "run").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;

  ASSERT_EQ(run_shell(std::string(SLOSHWING_PYTHON) + " -c 'import numpy, matplotlib'").exit_code, 0)
      << "--plot needs numpy and matplotlib for " << SLOSHWING_PYTHON << ": run core/scripts/install-deps.sh";
  r = run_sloshwing("flutter " + quote(case_file) + " --plot --csv " + quote((out / "plotted.csv").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string png = read_text(out / "plotted.png");
  ASSERT_GT(png.size(), 10000u) << r.output;
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace

// The collapse of a fuel column in fuel_sph (cases/dam_break.toml: a column a = 0.1 m wide and
// 2a high at the left wall of a fixed tank 5a wide), against the surge front that Martin & Moyce
// (1952) measured for this column, run through the sloshwing command.
//
// Reference: Martin & Moyce, Phil. Trans. R. Soc. A 244, 312-324 (1952), the surge front of the
// column with n^2 = 2 (height 2a, a = 2.25 in), Z = z / a against T = t sqrt(2 g / a): the points
// below, at their spacing of 0.5 in in z, as tabulated in that paper and reproduced in the SPH and
// MPS literature (e.g. Koshizuka & Oka 1996, Colagrossi & Landrini 2003). The simulated front is
// the fluid's continuum edge, half a spacing beyond the foremost particle (fuel/fluid_x_max).
// Checks:
//  - the front speed dZ/dT, least-squares over T >= 1.6 (the surge after the column's initial
//    acceleration), against the same fit of the data: 1.340. Tolerance 3 %, the accuracy the
//    design asks of the front speed, at the case's resolution of 20 particles across (measured
//    +2.9 %). It is not a converged figure: the measured front was slowed by the floor's
//    boundary layer, which this inviscid model (1e-6 m^2/s, unresolved) does not have, so the
//    converging runs rise above it (measured: -5.7 %, +2.9 % and +4.5 % at 10, 20 and 40
//    particles across; FrontErrorShrinksWithResolutionSlow prints them);
//  - the front position after one time shift, which the experiment needs because its gate took
//    time to open (converged solvers lead it by about 0.2 in T): rms dZ <= 0.06 over the data,
//    about a quarter of the data's own spacing in Z (0.22), with the shift in [0, 0.4] (measured:
//    0.039 with a shift of 0.15).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace sloshwing::test;

const std::string case_file = std::string(SLOSHWING_SOURCE_DIR) + "/cases/dam_break.toml";
constexpr double g = 9.80665, a = 0.1;  // the case's column width [m]

// Martin & Moyce (1952), n^2 = 2: (T, Z).
constexpr std::array<std::pair<double, double>, 15> martin_moyce{{{0.41, 1.11},
                                                                  {0.84, 1.22},
                                                                  {1.19, 1.44},
                                                                  {1.43, 1.67},
                                                                  {1.63, 1.89},
                                                                  {1.83, 2.11},
                                                                  {1.98, 2.33},
                                                                  {2.20, 2.56},
                                                                  {2.32, 2.78},
                                                                  {2.51, 3.00},
                                                                  {2.65, 3.22},
                                                                  {2.83, 3.44},
                                                                  {2.98, 3.67},
                                                                  {3.11, 3.89},
                                                                  {3.33, 4.11}}};

struct Front {
  std::vector<double> T, Z;
  // Z at T by linear interpolation, held at the ends.
  double at(double t) const {
    if (t <= T.front()) return Z.front();
    for (std::size_t i = 1; i < T.size(); ++i)
      if (t <= T[i]) return Z[i - 1] + (Z[i] - Z[i - 1]) * (t - T[i - 1]) / (T[i] - T[i - 1]);
    return Z.back();
  }
};

// Least-squares slope of z against t over the points with t >= t_min.
double slope(const std::vector<double>& t, const std::vector<double>& z, double t_min, double t_max) {
  double n = 0, st = 0, sz = 0, stt = 0, stz = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_min || t[i] > t_max) continue;
    n += 1, st += t[i], sz += z[i], stt += t[i] * t[i], stz += t[i] * z[i];
  }
  return (n * stz - st * sz) / (n * stt - st * st);
}

// The case at spacing dx, until just after the data's last point (T = 3.33, t = 0.238 s), with
// any further settings.
Front run_front(double dx, const std::string& sets = "", const std::string& tag = "") {
  const auto h5 = run_case(case_file, "dx_" + std::to_string(dx) + tag,
                           "--set simulation.end_time=0.26 --set fuel.fuel_sph.dx=" + std::to_string(dx) + sets);
  const auto t = read_h5_doubles(h5, "/history/t");
  const auto x = read_h5_doubles(h5, "/history/scalars/fuel/fluid_x_max");
  Front f;
  for (std::size_t i = 0; i < t.size(); ++i) {
    f.T.push_back(t[i] * std::sqrt(2 * g / a));
    f.Z.push_back((x[i] + 0.5 * dx) / a);
  }
  return f;
}

struct Comparison {
  double speed_error, shift, rms;
};

Comparison compare(const Front& f) {
  std::vector<double> tm, zm;
  for (const auto& [T, Z] : martin_moyce) tm.push_back(T), zm.push_back(Z);
  const double measured = slope(tm, zm, 1.6, 3.33), simulated = slope(f.T, f.Z, 1.6, 3.33);
  Comparison c{simulated / measured - 1, 0, INFINITY};
  // The experiment at T shows the front the simulation had at T - shift.
  for (double shift = -0.5; shift <= 1.0; shift += 0.005) {
    double sum = 0;
    for (const auto& [T, Z] : martin_moyce) sum += std::pow(f.at(T - shift) - Z, 2);
    const double rms = std::sqrt(sum / double(martin_moyce.size()));
    if (rms < c.rms) c = {c.speed_error, shift, rms};
  }
  return c;
}

TEST(SphDamBreak, SurgeFrontFollowsMartinMoyce) {
  const Front f = run_front(0.005);  // the case's 20 particles across the column
  ASSERT_NEAR(f.Z.front(), 1.0, 1e-9);
  ASSERT_GT(f.T.back(), 3.33);
  const Comparison c = compare(f);
  std::cout << "surge front: speed " << 100 * c.speed_error << "% from Martin & Moyce's; after a shift of " << c.shift
            << " in T, rms dZ = " << c.rms << "\n";
  EXPECT_NEAR(c.speed_error, 0.0, 0.03);
  EXPECT_LE(c.rms, 0.06);
  EXPECT_GE(c.shift, 0.0);
  EXPECT_LE(c.shift, 0.4);
}

TEST(SphDamBreak, TheFastSettingsStayOnTheAccuracyPlateau) {
  // The settings that reach the accuracy plateau fastest (docs/speed.md): 15 particles across
  // the column, h = 1.5 dx and substeps at Courant number 0.45, about a fifth of the case's cost.
  // The plateau is where finer runs no longer get closer to the data: rms dZ <= 0.05 after the
  // shift and the front speed within 3 % (measured at Martin & Moyce's scale by
  // tests/bench/dam_break_race.py: 0.037 and +0.4 %; finer runs give 0.038-0.039).
  const Front f = run_front(0.1 / 15, " --set fuel.fuel_sph.h_factor=1.5 --set fuel.fuel_sph.courant=0.45", "_fast");
  const Comparison c = compare(f);
  std::cout << "fast settings: speed " << 100 * c.speed_error << "%, shift " << c.shift << ", rms dZ " << c.rms << "\n";
  EXPECT_NEAR(c.speed_error, 0.0, 0.03);
  EXPECT_LE(c.rms, 0.05);
  EXPECT_GE(c.shift, 0.0);
  EXPECT_LE(c.shift, 0.4);
}

TEST(SphDamBreak, FrontErrorShrinksWithResolutionSlow) {
  // 10, 20 and 40 particles across the column: the rms distance from the data after the best
  // shift must fall with each halving of dx (measured: 0.058, 0.039, 0.038) and the shift grow
  // towards the converged lead (measured: -0.01, 0.15, 0.22). The speed does not converge to the
  // data's (see the top): it is printed, not checked against it.
  std::vector<Comparison> runs;
  for (double dx : {0.01, 0.005, 0.0025}) {
    runs.push_back(compare(run_front(dx)));
    std::cout << "dx = " << dx << " m: speed " << 100 * runs.back().speed_error << "%, shift " << runs.back().shift
              << ", rms dZ " << runs.back().rms << "\n";
  }
  for (std::size_t k = 1; k < runs.size(); ++k) {
    EXPECT_LT(runs[k].rms, runs[k - 1].rms) << "front error did not shrink at step " << k;
    EXPECT_GT(runs[k].shift, runs[k - 1].shift) << "the lead did not grow at step " << k;
  }
}

}  // namespace

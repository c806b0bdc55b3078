// The fuel plugins through the sloshwing command. fuel_frozen on the dry section is the full
// section (cases/frozen_full_section.toml, frozen_fuelled_section.toml). fuel_pendulum's free
// period, damping, forced response and tilted equilibrium against the analysis of its equivalent
// system (pendulum_free_decay.toml, pendulum_sway.toml, pendulum_tilt.toml); its restart; and
// the tanks both plugins refuse.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string cases = std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/";
constexpr double pi = std::numbers::pi, g = 9.80665;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

fs::path run_case(const std::string& name, const std::string& tag, const std::string& sets = "") {
  const auto out = scratch_dir() / tag;
  const auto r =
      run_sloshwing("run " + quote(cases + name) + " -q --no-progress --out " + quote(out.string()) + " " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out / "history.h5";
}

// max |a - b| / max |a|
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(a[i]));
  }
  return diff / scale;
}

// Column c of an N x 3 load history.
std::vector<double> column(const std::vector<double>& rows, int c) {
  std::vector<double> v;
  for (std::size_t i = c; i < rows.size(); i += 3) v.push_back(rows[i]);
  return v;
}

// ---- fuel_frozen --------------------------------------------------------------------------------

// frozen_full_section.toml: the Isogai section wind off.
constexpr double mass_ratio = 60, x_alpha = 1.8, r_alpha_sq = 3.48, frequency_ratio = 1, omega_alpha = 62.83,
                 alpha_rate = 1e-5, air_density = 1.225, semichord = 1;
// The fuel of frozen_fuelled_section.toml: 0.5 m x 0.15 m of fuel at 800 kg/m^3, centre of mass
// at body (1.5 m, 0): behind the elastic axis.
constexpr double fuel_mass = 800 * 0.5 * 0.15, fuel_cg_x = 1.5, fuel_inertia = fuel_mass * (0.25 + 0.0225) / 12;

// The dry section's keys: the full section minus the fuel (see frozen_fuelled_section.toml for
// the derivation), with omega_alpha and omega_h/omega_alpha such that the dimensional stiffnesses
// stay those of the full section.
std::string dry_section_settings() {
  const double total = mass_ratio * pi * air_density * semichord * semichord, dry = total - fuel_mass;
  const double fs = total / dry, xi = fuel_cg_x / semichord;
  const double x_dry = fs * x_alpha - (fs - 1) * xi;
  const double r_dry_sq = fs * r_alpha_sq - (fs - 1) * xi * xi - fuel_inertia / (dry * semichord * semichord);
  const double omega_dry = omega_alpha * std::sqrt(r_alpha_sq / r_dry_sq);
  return "--set structure.fuel_mass_factor=" + number(fs) + " --set structure.static_imbalance=" + number(x_dry) +
         " --set structure.radius_of_gyration_sq=" + number(r_dry_sq) +
         " --set structure.omega_alpha=" + number(omega_dry) +
         " --set structure.frequency_ratio=" + number(frequency_ratio * omega_alpha / omega_dry) +
         " --set structure.initial_alpha_rate=" + number(alpha_rate * omega_alpha / omega_dry);
}

double history_difference(const fs::path& a, const fs::path& b) {
  double worst = 0;
  for (const char* name : {"/history/scalars/structure/h", "/history/scalars/structure/alpha"}) {
    const auto x = read_h5_doubles(a, name), y = read_h5_doubles(b, name);
    EXPECT_EQ(x.size(), 1001u) << name;
    if (x.size() != y.size()) return INFINITY;
    worst = std::max(worst, relative_difference(x, y));
  }
  return worst;
}

TEST(FrozenFuel, OnTheDrySectionItMakesTheFullSection) {
  const auto full = run_case("frozen_full_section.toml", "full");
  const auto fuelled = run_case("frozen_fuelled_section.toml", "fuelled", dry_section_settings());
  // pitch_plunge is linear and the frozen fuel's loads are exact rigid-body ones: they differ at
  // relative order alpha^2 (alpha < 1e-5 rad here), which builds up over the 10 pitch periods into
  // a phase drift of order omega t alpha^2 ~ 1e-9. The converged coupling adds less than 1e-10
  // (absolute_tolerance 1e-15 against amplitudes of 1e-5). The test allows 1e-8.
  const double difference = history_difference(full, fuelled);
  std::printf("dry section + frozen fuel against the full section: %.3g relative\n", difference);
  EXPECT_LT(difference, 1e-8);

  // The comparison sees the fuel: 1 % more of it, or the same fuel mirrored to the other side of
  // the elastic axis, changes the history by far more.
  const auto heavier =
      run_case("frozen_fuelled_section.toml", "heavier", dry_section_settings() + " --set fuel.fuel_density=808.0");
  EXPECT_GT(history_difference(full, heavier), 1e-3);
  const auto mirrored = run_case("frozen_fuelled_section.toml", "mirrored",
                                 dry_section_settings() + " --set fuel.tank.centre='[-1.5, 0.075]'");
  EXPECT_GT(history_difference(full, mirrored), 0.1);
}

// ---- fuel_pendulum ------------------------------------------------------------------------------

// The tank of the pendulum_*.toml cases: 0.5 m wide, 0.15 m of fuel at 800 kg/m^3.
constexpr double tank_width = 0.5, liquid_depth = 0.15, fuel_density = 800, liquid_mass = 800 * 0.5 * 0.15;

// Linear sloshing theory for the antisymmetric mode n (Ibrahim 2005, ch. 6).
double mode_omega(int n) {
  const double k = (2 * n - 1) * pi / tank_width;
  return std::sqrt(g * k * std::tanh(k * liquid_depth));
}
double mode_mass(int n) {
  const double k = (2 * n - 1) * pi / tank_width;
  return 8 * fuel_density * std::tanh(k * liquid_depth) / (tank_width * k * k * k);
}

// Times where v crosses zero upwards, interpolated linearly between samples.
std::vector<double> upward_zero_crossings(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> crossings;
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    if (v[i] < 0 && v[i + 1] >= 0) crossings.push_back(t[i] - v[i] * (t[i + 1] - t[i]) / (v[i + 1] - v[i]));
  return crossings;
}

TEST(PendulumFuel, FreeSloshingOscillatesAtTheFirstModeFrequency) {
  const auto h5 = run_case("pendulum_free_decay.toml", "free");
  const auto t = read_h5_doubles(h5, "/history/t");
  const auto loads = read_h5_doubles(h5, "/history/loads/fuel");
  const auto fx = column(loads, 0), fy = column(loads, 1);
  ASSERT_EQ(t.size(), 2001u);

  // Only mode 1 is displaced and the tank is still, so the force is its spring's, m_1 w_1^2 u_1.
  const double u0 = 0.005, amplitude = mode_mass(1) * mode_omega(1) * mode_omega(1) * u0;
  EXPECT_NEAR(fx[0], amplitude, 1e-12 * amplitude);
  for (double f : fy) EXPECT_NEAR(f, -liquid_mass * g, 1e-12 * liquid_mass * g);
  for (double u : read_h5_doubles(h5, "/history/scalars/fuel/mode2_displacement")) EXPECT_EQ(u, 0.0);

  // Newmark-beta lengthens the period by (w dt)^2 / 12 = 9.5e-5 at dt = 5 ms (Hughes, The Finite
  // Element Method, 2000, ch. 9); linear interpolation of zero crossings errs at O(dt^3).
  const auto crossings = upward_zero_crossings(t, fx);
  ASSERT_GE(crossings.size(), 9u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  std::printf("free slosh period %.6f s, linear theory %.6f s\n", period, 2 * pi / mode_omega(1));
  EXPECT_NEAR(period * mode_omega(1) / (2 * pi), 1.0, 1e-3);

  // Undamped, Newmark-beta conserves the oscillators' energy exactly: only round-off changes it.
  const auto energy = read_h5_doubles(h5, "/history/scalars/fuel/slosh_energy");
  const double e0 = 0.5 * mode_mass(1) * mode_omega(1) * mode_omega(1) * u0 * u0;
  EXPECT_NEAR(energy.front(), e0, 1e-12 * e0);
  for (double e : energy) ASSERT_NEAR(e, e0, 1e-10 * e0);
}

TEST(PendulumFuel, DampedFreeSloshingDecaysAtTheGivenDampingRatio) {
  const double zeta = 0.02;
  const auto h5 =
      run_case("pendulum_free_decay.toml", "damped", "--set fuel.fuel_pendulum.damping_ratio=" + number(zeta));
  const auto fx = column(read_h5_doubles(h5, "/history/loads/fuel"), 0);
  // Successive maxima, each refined by the vertex of the parabola through three samples.
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < fx.size(); ++i)
    if (fx[i] > fx[i - 1] && fx[i] >= fx[i + 1] && fx[i] > 0)
      peaks.push_back(fx[i] -
                      (fx[i + 1] - fx[i - 1]) * (fx[i + 1] - fx[i - 1]) / (8 * (fx[i + 1] - 2 * fx[i] + fx[i - 1])));
  ASSERT_GE(peaks.size(), 8u);
  // Logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2) per period.
  const double delta = std::log(peaks.front() / peaks.back()) / double(peaks.size() - 1);
  const double measured = delta / std::sqrt(4 * pi * pi + delta * delta);
  std::printf("damping ratio from the decay %.6f, key %.6f\n", measured, zeta);
  // Newmark-beta's damping error is of order (w dt)^2 = 1.1e-3; allow 5 times that.
  EXPECT_NEAR(measured / zeta, 1.0, 5e-3);
}

// Steady force amplitude under sway x = A sin(W t) of the tank: each mode obeys
// u'' + 2 zeta w u' + w^2 u = W^2 A sin(W t) and passes on m (w^2 u + 2 zeta w u'); the rest of the
// liquid, m_f - sum m_n, follows the tank. Complex amplitude of the force per unit of A sin(W t):
double steady_sway_force(double W, double zeta, double A) {
  std::complex<double> f = liquid_mass;
  for (int n = 1; n <= 3; ++n) {
    const double w = mode_omega(n);
    const std::complex<double> spring(w * w, 2 * zeta * w * W);
    f += mode_mass(n) * (spring / (spring - W * W) - 1.0);
  }
  return std::abs(f) * W * W * A;
}

TEST(PendulumFuel, SteadySwayForceIsTheEquivalentSystemsResponse) {
  const double zeta = 0.05, A = 0.002;
  for (const double ratio : {0.3, 0.95}) {  // forcing frequency / first slosh frequency
    const double W = ratio * mode_omega(1);
    const auto h5 =
        run_case("pendulum_sway.toml", "ratio" + number(ratio), "--set structure.frequency=" + number(W / (2 * pi)));
    const auto t = read_h5_doubles(h5, "/history/t");
    const auto fx = column(read_h5_doubles(h5, "/history/loads/fuel"), 0);
    ASSERT_EQ(t.size(), 8001u);
    // Fourier coefficient at W over the last 10 periods (2000 samples): exact for a sinusoid. The
    // phase is not compared: with a prescribed structure the scheduler hands the load models the
    // motion at the start of each step, so the force lags by one step; the amplitude is unaffected.
    std::complex<double> c = 0;
    for (std::size_t i = t.size() - 2001; i + 1 < t.size(); ++i)
      c += fx[i] * std::exp(std::complex<double>(0, -W * t[i]));
    const double measured = 2 * std::abs(c) / 2000, expected = steady_sway_force(W, zeta, A);
    std::printf("W / w_1 = %.2f: force amplitude %.6f N/m, equivalent system %.6f N/m\n", ratio, measured, expected);
    // Newmark-beta's frequency error (w dt)^2 / 12 ~ 1e-4 at 200 steps per period, times the slope
    // d ln|F| / d ln w_1 ~ 10 of the response near resonance (zeta 0.05, ratio 0.95): 1e-3. What
    // is left of the start-up transient, exp(-zeta w_1 t) at t = 30 periods, is below 1e-4.
    EXPECT_NEAR(measured / expected, 1.0, 3e-3) << ratio;
    // (Fuel moving rigidly with the tank would give m_f W^2 A, outside the tolerance.)
    EXPECT_GT(std::abs(liquid_mass * W * W * A / expected - 1), 0.03) << ratio;
  }
}

// Centroid x of a horizontal slice below `level` of a convex polygon, and its area.
std::pair<double, double> area_and_centroid_x_below(const std::vector<std::pair<double, double>>& polygon,
                                                    double level) {
  std::vector<std::pair<double, double>> clipped;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    if (a.second <= level) clipped.push_back(a);
    if ((a.second <= level) != (b.second <= level)) {
      const double s = (level - a.second) / (b.second - a.second);
      clipped.push_back({a.first + s * (b.first - a.first), level});
    }
  }
  double area = 0, moment = 0;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const auto a = clipped[i], b = clipped[(i + 1) % clipped.size()];
    const double cross = a.first * b.second - b.first * a.second;
    area += cross / 2;
    moment += (a.first + b.first) * cross / 6;
  }
  return {area, moment / area};
}

TEST(PendulumFuel, TiltedTankHoldsItsLiquidWithALevelSurface) {
  // pendulum_tilt.toml: the tank (centre (0.3, -0.1) m, 0.5 m x 0.3 m, 0.15 m deep) tilted by 2
  // degrees about the reference point. The exact static moment is the weight's at the centroid of
  // the tilted tank's interior below a level surface holding the same area.
  const double theta = 2 * pi / 180, c = std::cos(theta), s = std::sin(theta);
  std::vector<std::pair<double, double>> tank;
  for (const auto& [bx, by] : {std::pair{0.05, -0.25}, {0.55, -0.25}, {0.55, 0.05}, {0.05, 0.05}})
    tank.push_back({c * bx + s * by, -s * bx + c * by});  // pitched nose-up: clockwise
  double lo = -1, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double level = 0.5 * (lo + hi);
    if (area_and_centroid_x_below(tank, level).first < tank_width * liquid_depth)
      lo = level;
    else
      hi = level;
  }
  // The weight behind the reference point (x > 0) pitches the nose up: a positive moment.
  const double exact = liquid_mass * g * area_and_centroid_x_below(tank, lo).second;
  // Frozen, the liquid's centroid would stay at body (0.3, -0.175).
  const double frozen = liquid_mass * g * (c * 0.3 + s * (-0.175));

  for (const char* modes : {"3", "1"}) {  // exact for a slowly tilted tank whatever the mode count
    const auto h5 = run_case("pendulum_tilt.toml", std::string("modes") + modes,
                             std::string("--set fuel.fuel_pendulum.modes=") + modes);
    const auto loads = read_h5_doubles(h5, "/history/loads/fuel");
    ASSERT_EQ(loads.size(), 3u * 201);
    for (std::size_t i = 0; i < loads.size(); i += 3) {
      // At rest, level: the load is the weight alone, and it does not change.
      EXPECT_NEAR(loads[i], 0.0, 1e-12 * liquid_mass * g) << i / 3;
      EXPECT_NEAR(loads[i + 1], -liquid_mass * g, 1e-12 * liquid_mass * g) << i / 3;
      EXPECT_NEAR(loads[i + 2], loads[2], 1e-12 * std::abs(loads[2])) << i / 3;
    }
    std::printf("modes %s: tilted moment %.6f N m/m, level-surface geometry %.6f, frozen %.6f\n", modes, loads[2],
                exact, frozen);
    // The model is linear in the tilt; the exact geometry differs from it at relative order
    // theta^2 = 1.2e-3 in the part the slosh adds to the frozen moment. Allow twice that.
    EXPECT_NEAR(loads[2], exact, 2 * theta * theta * std::abs(exact - frozen)) << modes;
  }
}

TEST(PendulumFuel, RestartReproducesTheRunBitForBit) {
  const std::string sets = "--set simulation.periods=10 --set simulation.restart_every=500";
  const auto full = run_case("pendulum_sway.toml", "full", sets);
  run_case("pendulum_sway.toml", "continued", sets);
  const auto restart = scratch_dir() / "continued" / "restart" / "restart_001000.h5";
  ASSERT_TRUE(fs::exists(restart));
  const auto continued = run_case("pendulum_sway.toml", "continued", sets + " --restart " + quote(restart.string()));
  for (const char* name : {"/history/loads/fuel", "/history/scalars/fuel/mode1_displacement",
                           "/history/scalars/fuel/mode3_displacement", "/history/scalars/fuel/slosh_energy"}) {
    const auto a = read_h5_doubles(full, name), b = read_h5_doubles(continued, name);
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << name << "[" << i << "]";
  }
}

// ---- bad input ----------------------------------------------------------------------------------

TEST(FuelPlugins, RefuseTanksThatCannotHoldTheirFuel) {
  const std::string pendulum = cases + "pendulum_free_decay.toml", frozen = cases + "frozen_fuelled_section.toml";
  struct Refused {
    std::string case_file, setting, expected;  // the message names the key or the reason
  };
  const std::vector<Refused> refused = {
      {pendulum, "fuel.fill=1.0", "[fuel] fill"},  // a full tank has no free surface to slosh
      {frozen, "fuel.fill=1.01", "[fuel] fill"},
      {pendulum, "fuel.tank.width=0.0", "[fuel.tank] width"},
      {frozen, "fuel.tank.height=-0.3", "[fuel.tank] height"},
      {pendulum, "fuel.tank.centre=[0.0]", "[fuel.tank] centre"},
      {pendulum, "fuel.fill_volume=0.05", "give exactly one of fill"},
      {pendulum, "reference.gravity=0.0", "[reference] gravity"},
      {pendulum, "fuel.fuel_pendulum.initial_displacement=0.2", "[fuel.fuel_pendulum] initial_displacement"},
      {pendulum, "fuel.fuel_pendulum.modes=0", "[fuel.fuel_pendulum] modes"},
  };
  for (const auto& bad : refused) {
    const auto r = run_sloshwing("check " + quote(bad.case_file) + " --set " + quote(bad.setting));
    EXPECT_EQ(r.exit_code, 2) << bad.setting << "\n" << r.output;
    EXPECT_NE(r.output.find(bad.expected), std::string::npos) << bad.setting << "\n" << r.output;
  }
  // fill_volume alone, more than the tank holds.
  const auto volume_case = write_file(scratch_dir() / "volume.toml",
                                      "[simulation]\ndt = 0.01\nsteps = 1\n[structure]\nplugin = \"prescribed\"\n"
                                      "kind = \"fixed\"\n[fuel]\nplugin = \"fuel_pendulum\"\nfill_volume = 0.15\n"
                                      "fuel_density = 800.0\n[fuel.tank]\nwidth = 0.5\nheight = 0.3\n");
  const auto r = run_sloshwing("check " + quote(volume_case.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("volume.toml:9: [fuel] fill_volume"), std::string::npos) << r.output;
  // A frozen tank may be full.
  EXPECT_EQ(run_sloshwing("check " + quote(frozen) + " --set fuel.fill=1.0").exit_code, 0);
}

// One tank reader for every fuel model: each shipped case with fuel is checked with its plugin
// line swapped for each fuel plugin and nothing else changed. Each model's own settings sit in
// [fuel.<plugin>], which the others set aside. The one thing a model may refuse is a scene it
// cannot represent (fuel_pendulum: a dam-break column), and then it names the key.
TEST(FuelPlugins, EveryFuelCaseRunsUnderEveryFuelPluginByItsPluginLine) {
  const fs::path shipped = fs::path(SLOSHWING_SOURCE_DIR) / "cases";
  int fuel_cases = 0;
  for (const auto& entry : fs::directory_iterator(shipped)) {
    const std::string text = read_text(entry.path());
    if (entry.path().extension() != ".toml" || text.find("\n[fuel]\n") == std::string::npos) continue;
    ++fuel_cases;
    const bool column = text.find("\ncolumn = ") != std::string::npos;
    for (const char* plugin : {"fuel_sph", "fuel_pendulum", "fuel_frozen"}) {
      const auto r = run_sloshwing("check " + quote(entry.path().string()) + " -q --set 'fuel.plugin=\"" +
                                   std::string(plugin) + "\"'");
      if (column && std::string(plugin) == "fuel_pendulum") {
        EXPECT_EQ(r.exit_code, 2) << entry.path() << "\n" << r.output;
        EXPECT_NE(r.output.find("[fuel] column: a dam-break column"), std::string::npos) << r.output;
      } else {
        EXPECT_EQ(r.exit_code, 0) << entry.path() << " with " << plugin << "\n" << r.output;
      }
    }
  }
  EXPECT_GE(fuel_cases, 9);  // every shipped case with fuel was found
  // A model's own sub-table is still checked when that model reads it, and the sub-table of a
  // plugin that does not exist is an unknown key.
  const std::string sway = quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/pendulum_sway.toml");
  auto r = run_sloshwing("check " + sway + " -q --set fuel.fuel_pendulum.modes=0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[fuel.fuel_pendulum] modes"), std::string::npos) << r.output;
  r = run_sloshwing("check " + sway + " -q --set fuel.fuel_sphh.dx=0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[fuel] fuel_sphh: unknown key"), std::string::npos) << r.output;
}

TEST(SphFuel, StepAverageLoadsAreTheMeanOverTheStepsSubsteps) {
  // cases/forced_sway.toml: the tank's motion is prescribed, so both runs hold the same fuel
  // motion and differ only in the loads they hand on. About 20 substeps per coupled step follow
  // a force that varies smoothly over it, so their mean is close to the mean of the step's two
  // end values (within 2 % of the load's rms here, measured 0.8 %), while the last substep's load
  // is the end value itself: a distinct series, off the mean by half a step's change.
  const std::string sway = quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/forced_sway.toml");
  const std::string sets =
      " -q --no-progress --set simulation.periods=2 --set simulation.vtk_every=0"
      " --set fuel.fuel_sph.dx=0.025";
  const auto out = scratch_dir();
  for (const char* loads : {"last_substep", "step_average"}) {
    const auto r = run_sloshwing("run " + sway + " --out " + quote((out / loads).string()) + sets +
                                 " --set 'fuel.fuel_sph.loads=\"" + loads + "\"'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto last = read_h5_column(out / "last_substep" / "history.h5", "/history/loads/fuel", "fx");
  const auto mean = read_h5_column(out / "step_average" / "history.h5", "/history/loads/fuel", "fx");
  ASSERT_EQ(last.size(), mean.size());
  double rms = 0, off_midpoint = 0, off_end = 0;
  for (double v : last) rms += v * v;
  rms = std::sqrt(rms / double(last.size()));
  for (std::size_t k = 1; k < last.size(); ++k) {
    off_midpoint = std::max(off_midpoint, std::abs(mean[k] - 0.5 * (last[k - 1] + last[k])));
    off_end = std::max(off_end, std::abs(mean[k] - last[k]));
  }
  EXPECT_LT(off_midpoint, 0.02 * rms);
  EXPECT_GT(off_end, 3 * off_midpoint);
}

TEST(SphFuel, LoadScaleMultipliesTheLoadLessTheWeightOrItsSloshingPart) {
  // cases/forced_sway.toml sways the tank sideways (no pitch): the fuel's weight has no horizontal
  // part and the rigid fuel's horizontal load is -m ax, so the sloshing part of fx is fx + m ax.
  // With load_scale = 3 the load handed on is 3 fx ("dynamic"), or -m ax + 3 (fx + m ax)
  // ("sloshing"); the fuel's motion, prescribed, is the same. Vertically the weight -m g stays
  // as it is: fy = -m g + 3 (fy + m g).
  const std::string sway = quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/forced_sway.toml");
  const std::string sets =
      " -q --no-progress --set simulation.periods=0.5 --set simulation.vtk_every=0"
      " --set fuel.fuel_sph.dx=0.025";
  const auto out = scratch_dir();
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"physical", ""},
      {"dynamic", " --set fuel.fuel_sph.load_scale=3"},
      {"sloshing", " --set fuel.fuel_sph.load_scale=3 --set 'fuel.fuel_sph.load_scale_part=\"sloshing\"'"}};
  for (const auto& [name, extra] : runs) {
    const auto r = run_sloshwing("run " + sway + " --out " + quote((out / name).string()) + sets + extra);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    if (!extra.empty()) { EXPECT_NE(r.output.find("not the physical coupling"), std::string::npos) << r.output; }
  }
  const auto fx = read_h5_column(out / "physical" / "history.h5", "/history/loads/fuel", "fx");
  const auto dynamic = read_h5_column(out / "dynamic" / "history.h5", "/history/loads/fuel", "fx");
  const auto fy = read_h5_column(out / "physical" / "history.h5", "/history/loads/fuel", "fy");
  const auto fy_dynamic = read_h5_column(out / "dynamic" / "history.h5", "/history/loads/fuel", "fy");
  const double gravity = read_h5_double_attribute(out / "physical" / "history.h5", "/parameters", "reference.gravity");
  const auto sloshing = read_h5_column(out / "sloshing" / "history.h5", "/history/loads/fuel", "fx");
  const auto ax = read_h5_column(out / "physical" / "history.h5", "/history/motion", "ax");
  const double mass = read_h5_double_attribute(out / "physical" / "history.h5", "/parameters", "fuel.fuel_mass");
  ASSERT_GT(mass, 0);
  ASSERT_EQ(fx.size(), dynamic.size());
  ASSERT_EQ(fx.size(), sloshing.size());
  double largest = 0;
  for (double v : fx) largest = std::max(largest, std::abs(v));
  for (std::size_t k = 0; k < fx.size(); ++k) {
    EXPECT_NEAR(dynamic[k], 3 * fx[k], 1e-12 * largest) << "row " << k;
    EXPECT_NEAR(fy_dynamic[k], -mass * gravity + 3 * (fy[k] + mass * gravity), 1e-9 * mass * gravity) << "row " << k;
    EXPECT_NEAR(sloshing[k], -mass * ax[k] + 3 * (fx[k] + mass * ax[k]), 1e-9 * largest) << "row " << k;
  }
}

TEST(SphFuel, UnconvergedNewmarkSubstepsAreCountedOrStopTheRun) {
  // One fixed-point pass cannot meet a tolerance of 1e-14: every Newmark substep stops at the cap.
  const std::string box = std::string(SLOSHWING_SOURCE_DIR) + "/cases/slosh_box.toml";
  const std::string capped =
      " -q --no-progress --set simulation.vtk_every=0 --set simulation.end_time=0.0367"
      " --set 'fuel.fuel_sph.integrator=\"newmark\"'"
      " --set fuel.fuel_sph.newmark_max_iterations=1 --set fuel.fuel_sph.newmark_tolerance=1e-14";
  const auto out = scratch_dir();
  const auto warned = run_sloshwing("run " + quote(box) + " --out " + quote((out / "warn").string()) + capped);
  ASSERT_EQ(warned.exit_code, 0) << warned.output;
  const auto counts = read_h5_doubles(out / "warn" / "history.h5", "/history/scalars/fuel/unconverged_substeps");
  ASSERT_GE(counts.size(), 4u);  // t = 0 and the steps to 36.7 ms
  for (std::size_t i = 1; i < counts.size(); ++i) EXPECT_GT(counts[i], 0.0) << "step " << i;
  const auto stopped = run_sloshwing("run " + quote(box) + " --out " + quote((out / "error").string()) + capped +
                                     " --set 'fuel.fuel_sph.on_unconverged=\"error\"'");
  EXPECT_EQ(stopped.exit_code, 3) << stopped.output;
  EXPECT_NE(stopped.output.find("on_unconverged"), std::string::npos) << stopped.output;
}

}  // namespace

// Fuelled sections (pitch_plunge with section_properties = "with_fuel"): the fuel's mass at rest
// reaches the structure before anything starts. Frozen fuel under fixed totals is the unfuelled
// section; a fuelled section at rest, wind off, stays at rest for every fuel plugin; the groups that
// describe the scene are in the history's attributes.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace sloshwing::test;
namespace fs = std::filesystem;

const std::string cases = std::string(SLOSHWING_SOURCE_DIR) + "/tests/integration/cases/";

fs::path run(const std::string& case_path, const std::string& tag, const std::string& sets) {
  const auto out = scratch_dir() / tag;
  const auto r =
      run_sloshwing("run " + quote(case_path) + " -q --no-progress --out " + quote(out.string()) + " " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out / "history.h5";
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// max |a - b| / max |a|
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double diff = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) diff = std::max(diff, std::abs(a[i] - b[i]));
  return diff / max_abs(a);
}

// The paper's section 5.3.1: with the totals of section plus fuel at rest held fixed, frozen fuel
// gives exactly the unfuelled section, whatever the fill and wherever the tank. The unfuelled run
// is frozen_full_section.toml (the Isogai section wind off, released with a pitch rate); the
// fuelled ones give the same keys plus section_properties = "with_fuel" and a frozen fuel. The
// frozen fuel's loads are exact rigid-body loads, the section is linear: they differ by terms
// quadratic in the amplitude, of which the largest, the centripetal force m_f omega^2 r of a centre
// of mass off the chord line, is the pitch amplitude times y_f/x_f of the linear loads (3e-7 of the
// response at 1e-5 rad, measured). At a pitch rate of 1e-10 per unit tau that is below 1e-10, and
// the coupling tolerances take the iterations far below it: 1e-9 of the response is the test.
TEST(FuelledSection, FrozenFuelUnderFixedTotalsIsTheUnfuelledSection) {
  const std::string small = "--set structure.initial_alpha_rate=1e-10 ";
  const auto reference = run(cases + "frozen_full_section.toml", "unfuelled", small);
  const auto alpha0 = read_h5_doubles(reference, "/history/scalars/structure/alpha");
  const auto h0 = read_h5_doubles(reference, "/history/scalars/structure/h");
  struct Tank {
    const char* tag;
    double fill, x, y, width, height;
  };
  const Tank tanks[] = {{"fill20_aft", 0.2, 1.5, 0.075, 0.5, 0.3},
                        {"fill50_low", 0.5, 1.8, -0.1, 0.6, 0.2},
                        {"fill90_aft", 0.9, 2.0, 0.0, 0.8, 0.1},
                        {"full_low", 1.0, 1.7, -0.3, 0.4, 0.2}};
  for (const Tank& t : tanks) {
    char sets[512];
    std::snprintf(
        sets, sizeof sets,
        "--set structure.section_properties='\"with_fuel\"' --set fuel.plugin='\"fuel_frozen\"' "
        "--set fuel.fill=%.17g --set fuel.fuel_density=800 --set fuel.tank.width=%.17g "
        "--set fuel.tank.height=%.17g --set 'fuel.tank.centre=[%.17g, %.17g]' "
        "--set coupling.tolerance=1e-12 --set coupling.absolute_tolerance=1e-25 --set coupling.max_iterations=100",
        t.fill, t.width, t.height, t.x, t.y);
    const auto fuelled = run(cases + "frozen_full_section.toml", t.tag, small + sets);
    EXPECT_LT(relative_difference(alpha0, read_h5_doubles(fuelled, "/history/scalars/structure/alpha")), 1e-9) << t.tag;
    EXPECT_LT(relative_difference(h0, read_h5_doubles(fuelled, "/history/scalars/structure/h")), 1e-9) << t.tag;
    // The fuel is a real share of the total: the test is not of a vanishing fuel.
    const double fraction = read_h5_double_attribute(fuelled, "/parameters", "structure.fuel_mass_fraction");
    EXPECT_GT(fraction, 0.05) << t.tag;
  }
}

// Wind off, at rest, gravity on: the springs measured from the loaded equilibrium hold the fuel's
// weight, so the section stays where it is. The unloaded springs let the same weight deflect it:
// the response then swings about the static deflection, and that swing is the scale the loaded
// runs are held to.
struct AtRestCase {
  const char* plugin;
  const char* extra;
  double tolerance;  // of the unloaded run's largest |alpha|
};

class FuelledSectionAtRest : public ::testing::TestWithParam<AtRestCase> {};

TEST_P(FuelledSectionAtRest, StaysAtRestUnderItsFuelsWeight) {
  const AtRestCase c = GetParam();
  const std::string base = std::string("--set fuel.plugin='\"") + c.plugin + "\"' " + c.extra;
  const auto loaded = run(cases + "fuelled_section_at_rest.toml", "loaded", base);
  const auto unloaded =
      run(cases + "fuelled_section_at_rest.toml", "unloaded", base + " --set structure.equilibrium='\"unloaded\"'");
  const double sag = max_abs(read_h5_doubles(unloaded, "/history/scalars/structure/alpha"));
  const double h_sag = max_abs(read_h5_doubles(unloaded, "/history/scalars/structure/h"));
  // The weight does deflect the unloaded section, nose-up (the fuel lies aft of the elastic axis)
  // by about 2 m_f g x_f / K_alpha at the extreme of the swing.
  ASSERT_GT(sag, 1e-4) << c.plugin;
  const double still = max_abs(read_h5_doubles(loaded, "/history/scalars/structure/alpha"));
  const double h_still = max_abs(read_h5_doubles(loaded, "/history/scalars/structure/h"));
  EXPECT_LT(still, c.tolerance * sag) << c.plugin << ": largest |alpha| " << still << " rad against a swing of " << sag;
  EXPECT_LT(h_still, c.tolerance * h_sag) << c.plugin << ": largest |h| " << h_still << " against " << h_sag;
}

// Frozen and pendulum fuel at rest are exactly in equilibrium (their loads at rest are the weight at
// the reported centre of mass): round-off. SPH fuel starts hydrostatic on its lattice, and its
// residual acoustic motion (pressure waves of a few 1e-3 of the hydrostatic head, plugins/fuel_sph/
// README.md) moves the section a little: 3.4e-4 of the unloaded swing in pitch, 3.1e-4 in plunge
// (measured at dx = 1 cm, 9 particles over the depth, the last substep's loads); 2e-3 is held.
INSTANTIATE_TEST_SUITE_P(
    EveryFuelPlugin, FuelledSectionAtRest,
    ::testing::Values(AtRestCase{"fuel_frozen", "", 1e-9}, AtRestCase{"fuel_pendulum", "", 1e-9},
                      AtRestCase{"fuel_sph",
                                 "--set fuel.fuel_sph.dx=0.01 --set fuel.fuel_sph.integrator='\"symplectic\"' --set "
                                 "fuel.fuel_sph.delta_sph=0.1",
                                 2e-3}),
    [](const auto& test) { return std::string(test.param.plugin); });

TEST(FuelledSection, HistoryHoldsTheGroupsThatDescribeTheScene) {
  const auto h = run(cases + "fuelled_section_at_rest.toml", "groups", "--set simulation.periods=0.1");
  auto attribute = [&](const char* name) { return read_h5_double_attribute(h, "/parameters", name); };
  const double b = 1, g = 9.80665, omega = 20, rho = 1.225, mu = 60, rho_f = 800;
  EXPECT_DOUBLE_EQ(attribute("structure.omega_alpha"), omega);
  EXPECT_NEAR(read_h5_double_attribute(h, "/", "reference_period"), 2 * M_PI / omega, 1e-15);
  // k_sl = sqrt(w_a^2 b / g), mu_f = (m_d + m_f) / (pi rho_f b^2), S_f = 1 / (k_sl sqrt(mu_f)).
  const double k_sl = std::sqrt(omega * omega * b / g), mu_f = mu * rho / rho_f;
  EXPECT_NEAR(attribute("structure.slosh_frequency"), k_sl, 1e-12);
  EXPECT_NEAR(attribute("structure.fuel_mass_ratio"), mu_f, 1e-12);
  EXPECT_NEAR(attribute("structure.slosh_index"), 1 / (k_sl * std::sqrt(mu_f)), 1e-12);
  EXPECT_DOUBLE_EQ(attribute("fuel.fill"), 0.5);
  EXPECT_DOUBLE_EQ(attribute("fuel.fuel_density"), rho_f);
  const double fuel = attribute("fuel.fuel_mass"), total = mu * M_PI * rho * b * b;
  EXPECT_NEAR(attribute("structure.fuel_mass_fraction"), fuel / total, 1e-12);
  EXPECT_NEAR(attribute("structure.fuel_mass_factor"), total / (total - fuel), 1e-12);
}

TEST(FuelledSection, TheDrySectionMustStayAPositiveMass) {
  // 60 % of a heavy fuel ahead of the elastic axis: the dry section left would need a negative
  // inertia.
  const auto r = run_sloshwing("check " + quote(cases + "fuelled_section_at_rest.toml") +
                               " --set fuel.fuel_density=90000 --set fuel.fill=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fuelled_section_at_rest.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mass_ratio"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// fuelled_section_at_rest.toml in the wind (linear aerodynamics, 60 m/s) with a pendulum fuel and
// a pitch rate: the three plugins, two of them load models.
const std::string in_the_wind =
    "--set reference.speed=60 --set aerodynamics.plugin='\"aero_linear\"' "
    "--set fuel.plugin='\"fuel_pendulum\"' --set structure.initial_alpha_rate=0.01 ";

TEST(FuelledSection, LoadModelsSideBySideGiveTheSameRunAsInTurn) {
  // The aerodynamics and the fuel see the same guess and nothing of each other within an
  // iteration, so advancing them on two threads at once changes nothing but the time.
  const auto in_turn = run(cases + "fuelled_section_at_rest.toml", "in_turn", in_the_wind);
  const auto side = run(cases + "fuelled_section_at_rest.toml", "side_by_side",
                        in_the_wind + "--set coupling.load_models='\"side_by_side\"'");
  const auto a = read_h5_doubles(in_turn, "/history/motion"), b = read_h5_doubles(side, "/history/motion");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(max_abs(a), 1e-4);
  EXPECT_EQ(a, b);
  EXPECT_EQ(read_h5_doubles(in_turn, "/history/loads/total"), read_h5_doubles(side, "/history/loads/total"));
  // The log says where a step's time went, per load model.
  const std::string log = read_text(side.parent_path() / "run.log");
  EXPECT_NE(log.find("time in the coupled steps"), std::string::npos) << log;
  EXPECT_NE(log.find("aerodynamics aero_linear"), std::string::npos) << log;
  EXPECT_NE(log.find("fuel fuel_pendulum"), std::string::npos) << log;
  EXPECT_NE(log.find("the load models side by side"), std::string::npos) << log;
}

TEST(FuelledSection, QuasiNewtonConvergesToTheSameMotion) {
  // IQN-ILS and Aitken stop at the same tolerance, so their motions agree to about it.
  const std::string tight = "--set coupling.tolerance=1e-9 ";
  const auto aitken = run(cases + "fuelled_section_at_rest.toml", "aitken", in_the_wind + tight);
  const auto iqn = run(cases + "fuelled_section_at_rest.toml", "iqn",
                       in_the_wind + tight + "--set coupling.relaxation='\"iqn_ils\"'");
  const auto a = read_h5_doubles(aitken, "/history/scalars/structure/alpha");
  EXPECT_LT(relative_difference(a, read_h5_doubles(iqn, "/history/scalars/structure/alpha")), 1e-6);
  const auto iterations = read_h5_doubles(iqn, "/history/iterations");
  EXPECT_EQ(read_h5_doubles(iqn, "/history/converged"), std::vector<double>(iterations.size(), 1.0));
}

TEST(FuelledSection, GravityNumberGivesTheSemichord) {
  // g b / c^2 = 5.435e-4 with c = 340.3 m/s and g = 9.80665 m/s^2: b = 6.4177 m.
  const std::string sets =
      "--set simulation.periods=0.1 --set reference.gravity_number=5.435e-4 --set reference.sound_speed=340.3";
  const auto c = scratch_dir() / "case.toml";
  std::string text = read_text(cases + "fuelled_section_at_rest.toml");
  text.replace(text.find("semichord = 1.0\n"), 16, "");
  write_file(c, text);
  const auto h = run(c.string(), "groups", sets);
  EXPECT_NEAR(read_h5_double_attribute(h, "/parameters", "reference.gravity_number"), 5.435e-4, 1e-15);
  const double b = 5.435e-4 * 340.3 * 340.3 / 9.80665;
  // The total mass mu pi rho b^2 scales with b^2: so does the dry mass.
  const double fuel = read_h5_double_attribute(h, "/parameters", "fuel.fuel_mass");
  EXPECT_NEAR(read_h5_double_attribute(h, "/parameters", "structure.dry_mass"), 60 * M_PI * 1.225 * b * b - fuel, 1e-6);
  // Both the semichord and the number: refused, naming the key.
  const auto r = run_sloshwing("check " + quote(cases + "fuelled_section_at_rest.toml") + " " + sets);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gravity_number"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// The section's first wind-off mode, 0.7134 omega_alpha for Isogai's case A (det(K - w^2 M) = 0
// with mu, x_alpha, r_alpha^2 of structure plus fuel), with frozen fuel and with SPH fuel, released
// with a pitch rate small enough (1e-3 per unit tau: 2 mm at the tank) that no slosh worth the name
// is excited. The liquid then moves with its tank in plunge and pitch, except that it need not turn
// with it: a liquid's own rotational inertia about its centre is not that of the frozen block. For
// this tank (35 kg/m of fuel, 0.5 m x 0.09 m) that inertia is 0.094 % of the section's pitch
// inertia about the elastic axis (804 kg m^2/m), so the first mode could move by at most about
// half of it; the slosh modes (5.8 rad/s and up, against 14.3 rad/s for the section's mode) are
// excited little. Measured (the last substep's loads): -0.040 %; 0.2 % is held.
TEST(FuelledSection, SphFuelAtRestKeepsTheUnfuelledWindOffFrequency) {
  const std::string release = "--set structure.initial_alpha_rate=1e-3 --set simulation.periods=6 ";
  const auto frozen = run(cases + "fuelled_section_at_rest.toml", "frozen", release);
  const auto sph = run(cases + "fuelled_section_at_rest.toml", "sph",
                       release +
                           "--set fuel.plugin='\"fuel_sph\"' --set fuel.fuel_sph.dx=0.01 --set "
                           "fuel.fuel_sph.integrator='\"symplectic\"' "
                           "--set fuel.fuel_sph.delta_sph=0.1");
  const double omega_alpha = 20, w1 = 0.7134 * omega_alpha;
  auto period = [&](const fs::path& h) {
    return fitted_period(read_h5_doubles(h, "/history/t"), read_h5_doubles(h, "/history/scalars/structure/alpha"), w1);
  };
  const double frozen_period = period(frozen), sph_period = period(sph);
  std::printf("first wind-off mode: frozen %.5f s, SPH %.5f s (%+.3f %%), theory %.5f s\n", frozen_period, sph_period,
              100 * (sph_period / frozen_period - 1), 2 * M_PI / w1);
  // Frozen fuel is the unfuelled section (tested to 1e-9 above): its mode is theory's, less the
  // Newmark scheme's period error (w dt)^2 / 12 = 0.04 % at 40 steps per pitch period.
  EXPECT_NEAR(frozen_period, 2 * M_PI / w1, 2e-3 * frozen_period);
  EXPECT_NEAR(sph_period, frozen_period, 2e-3 * frozen_period);

  // The fuel's energies are all relative to t = 0 and add up to its total.
  auto scalar = [&](const char* name) { return read_h5_doubles(sph, std::string("/history/scalars/fuel/") + name); };
  const auto kinetic = scalar("kinetic_energy"), potential = scalar("potential_energy"),
             elastic = scalar("elastic_energy"), total = scalar("total_energy");
  EXPECT_EQ(kinetic.front(), 0.0);
  for (std::size_t i = 0; i < total.size(); ++i)
    EXPECT_NEAR(total[i], kinetic[i] + potential[i] + elastic[i],
                1e-9 * (std::abs(kinetic[i]) + std::abs(potential[i]) + 1e-12));
}

}  // namespace

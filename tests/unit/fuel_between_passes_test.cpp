// [coupling] fuel_in_iterations = "rigid_inertia" (coupling/fuel_between_passes.hpp): the fuel's
// load between two of its passes is the last pass's moved by a fitted response to the rigid
// fuel's change, and the scheduler passes again to confirm what the iterations converged on.
// Checked on fuels whose answer is known: one whose load answers linearly to the rigid load (the
// fit must find that response exactly, and the estimate must then be exact), and a lagging added
// mass on a spring-mass structure, whose converged steps must be the monolithic ones with at most
// two passes a step once the fit has its pairs, against more with a pass in every iteration.
#include "coupling/fuel_between_passes.hpp"
#include "coupling/scheduler.hpp"
#include "heave_motion.hpp"

#include <sloshwing/toolkit/newmark.hpp>
#include <sloshwing/toolkit/rigid_fuel_loads.hpp>

#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <memory>

namespace {

using namespace sloshwing;

const MassProperties kFuel{400.0, 0.3, -0.1, 60.0, 800.0};
constexpr double kGravity = 9.81;

Motion motion(double y, double theta, double ay, double alpha) {
  Motion m;
  m.y = y;
  m.theta = theta;
  m.ay = ay;
  m.alpha = alpha;
  m.vy = 0.1 * y;
  m.omega = 0.2 * theta;
  return m;
}

// A fuel whose load is a constant plus B times the rigid fuel's load.
Loads linear_fuel(const Motion& m) {
  const Loads r = rigid_fuel_loads(kFuel, m, kGravity);
  const double b[3][3] = {{0.1, 0.0, 0.0}, {0.02, 0.27, 0.01}, {0.0, -0.05, 0.3}};
  const double x[3] = {r.fx, r.fy, r.mz};
  double f[3] = {5, -7, 11};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f[i] += b[i][j] * x[j];
  return {f[0], f[1], f[2]};
}

void expect_loads_near(const Loads& a, const Loads& b, double tolerance) {
  EXPECT_NEAR(a.fx, b.fx, tolerance);
  EXPECT_NEAR(a.fy, b.fy, tolerance);
  EXPECT_NEAR(a.mz, b.mz, tolerance);
}

// Three steps of two passes each along independent motion changes, the loads from `fuel`: enough
// pairs to fix the 3 x 3 response.
void teach_three_steps(FuelBetweenPasses& estimate, Loads (*fuel)(const Motion&)) {
  const std::array<Motion, 6> passes = {motion(0.01, 0.02, 1.0, -2.0), motion(0.011, 0.02, 1.4, -2.0),
                                        motion(0.02, 0.01, -1.0, 3.0), motion(0.02, 0.013, -1.0, 2.2),
                                        motion(0.03, -0.01, 0.5, 0.5), motion(0.031, -0.012, 0.2, 0.9)};
  for (std::size_t k = 0; k < passes.size(); k += 2) {
    estimate.start_step(Motion{}, Loads{});
    estimate.passed(passes[k], fuel(passes[k]));
    estimate.passed(passes[k + 1], fuel(passes[k + 1]));
  }
}

TEST(FuelBetweenPasses, BeforeAnyPairTheLoadMovesAsTheRigidFuelsWould) {
  FuelBetweenPasses estimate(kFuel, kGravity);
  estimate.start_step(Motion{}, Loads{});
  const Motion a = motion(0.01, 0.02, 1.0, -2.0), b = motion(0.012, 0.018, 1.5, -1.0);
  estimate.passed(a, linear_fuel(a));
  const Loads ra = rigid_fuel_loads(kFuel, a, kGravity), rb = rigid_fuel_loads(kFuel, b, kGravity);
  const Loads fa = linear_fuel(a);
  expect_loads_near(estimate.loads(b), Loads{fa.fx + rb.fx - ra.fx, fa.fy + rb.fy - ra.fy, fa.mz + rb.mz - ra.mz},
                    1e-9);
}

TEST(FuelBetweenPasses, PairsOfPassesTeachTheFuelsOwnResponse) {
  // Three steps of two passes each along independent motion changes fix the 3 x 3 response; then
  // the estimate at a new motion is the fuel's own load.
  FuelBetweenPasses estimate(kFuel, kGravity);
  teach_three_steps(estimate, linear_fuel);
  const Motion probe = motion(0.035, -0.02, 0.9, 1.7);
  const Loads f = linear_fuel(probe);
  const Loads e = estimate.loads(probe);
  // The ridge towards the rigid response (1e-6 of the pairs' weight) is all that separates them.
  expect_loads_near(e, f, 1e-4 * (std::abs(f.fx) + std::abs(f.fy) + std::abs(f.mz)));
}

TEST(FuelBetweenPasses, WithinAStepTheEstimateIsExactAlongItsLastPair) {
  // A fit taught by earlier steps a response of half the rigid fuel's, then a step whose fuel
  // answers as linear_fuel: after the step's second pass the fit has moved towards the new
  // response, but only in part; along that pair's direction the step's estimate is the fuel's own
  // load, further along too (the motions differ in their accelerations only, so the rigid load
  // changes linearly along them).
  const auto half_rigid = [](const Motion& m) -> Loads {
    const Loads r = rigid_fuel_loads(kFuel, m, kGravity);
    return {5 + 0.5 * r.fx, -7 + 0.5 * r.fy, 11 + 0.5 * r.mz};
  };
  FuelBetweenPasses estimate(kFuel, kGravity);
  teach_three_steps(estimate, half_rigid);
  estimate.start_step(Motion{}, Loads{});
  const Motion a = motion(0.02, 0.01, 1.0, -1.0), b = motion(0.02, 0.01, 1.3, -0.6), c = motion(0.02, 0.01, 1.6, -0.2);
  estimate.passed(a, linear_fuel(a));
  const Loads f = linear_fuel(c);
  const double size = std::abs(f.fx) + std::abs(f.fy) + std::abs(f.mz);
  const Loads first = estimate.loads(c);
  EXPECT_GT(std::abs(first.fx - f.fx) + std::abs(first.fy - f.fy) + std::abs(first.mz - f.mz), 1e-3 * size);
  estimate.passed(b, linear_fuel(b));
  expect_loads_near(estimate.loads(c), f, 1e-9 * size);
  // The correction belongs to the step: the next one starts from the fit alone.
  estimate.start_step(b, linear_fuel(b));
  estimate.passed(b, linear_fuel(b));
  const Loads next = estimate.loads(c);
  EXPECT_GT(std::abs(next.fx - f.fx) + std::abs(next.fy - f.fy) + std::abs(next.mz - f.mz), 1e-6 * size);
}

TEST(FuelBetweenPasses, BeforeTheFirstPassTheLastTwoStepsAreExtrapolated) {
  FuelBetweenPasses estimate(kFuel, kGravity);
  const Motion m1 = motion(0.01, 0.01, 0.5, 0.5), m2 = motion(0.02, 0.015, 0.7, 0.4);
  estimate.start_step(m1, Loads{1, 2, 3});
  EXPECT_FALSE(estimate.estimates_before_pass());
  estimate.start_step(m2, Loads{2, 4, 7});
  ASSERT_TRUE(estimate.estimates_before_pass());
  // At the extrapolated motion itself the estimate is the extrapolated load.
  auto m = m2.as_array();
  const auto a = m1.as_array();
  for (int i = 0; i < Motion::size; ++i) m[i] = 2 * m[i] - a[i];
  expect_loads_near(estimate.loads(Motion::from_array(m)), Loads{3, 6, 11}, 1e-9);
}

// Motions along a line in time, so that any extrapolation of them is exact.
Motion motion_at(double n) { return motion(0.01 * n, 0.002 * n, 0.1, 0.2); }

TEST(FuelBetweenPasses, ALoadQuadraticInTimeIsExtrapolatedQuadratically) {
  // Committed loads n^2 at steps n = 1..6: once scored, the quadratic extrapolation misses by
  // nothing and the linear one by 2 a step, so the estimate at the next step's extrapolated motion
  // is 49 exactly.
  FuelBetweenPasses estimate(kFuel, kGravity);
  for (int n = 1; n <= 6; ++n) {
    const double f = n * n;
    estimate.start_step(motion_at(n), Loads{f, 2 * f, -f});
    EXPECT_EQ(estimate.extrapolates_quadratically(), n >= 4) << "step " << n;
  }
  expect_loads_near(estimate.loads(motion_at(7)), Loads{49, 98, -49}, 1e-9);
}

TEST(FuelBetweenPasses, AJitteringLoadIsExtrapolatedLinearly) {
  // Committed loads alternating in sign: the linear extrapolation misses by 4 a step, the
  // quadratic one by 8, so the estimate stays linear: 2 F_n - F_n-1 = 3 after F_6 = 1.
  FuelBetweenPasses estimate(kFuel, kGravity);
  for (int n = 1; n <= 6; ++n) {
    const double f = n % 2 == 0 ? 1.0 : -1.0;
    estimate.start_step(motion_at(n), Loads{f, f, f});
    EXPECT_FALSE(estimate.extrapolates_quadratically()) << "step " << n;
  }
  expect_loads_near(estimate.loads(motion_at(7)), Loads{3, 3, 3}, 1e-9);
}

TEST(FuelBetweenPasses, AStateFromBeforeTheQuadraticExtrapolationRestoresTheFitAndTheLastStep) {
  // The older layout: steps seen, a pass made, the last committed motion, the last pass's end
  // motion, the last committed load, then the fit's two 3 x 3 sums.
  FuelBetweenPasses estimate(kFuel, kGravity);
  estimate.start_step(motion(0.01, 0.0, 0.1, 0.2), Loads{1, 2, 3});
  estimate.passed(motion(0.01, 0.02, 1.0, -2.0), Loads{4, 5, 6});
  estimate.passed(motion(0.012, 0.021, 1.2, -2.5), Loads{4.5, 5.2, 6.1});
  const auto now = estimate.state();
  std::vector<double> old{2, 1};
  const std::size_t motion_at_0 = 2, pass_end_at = 2 + 2 * Motion::size, loads_at = 2 + 3 * Motion::size;
  old.insert(old.end(), now.begin() + long(motion_at_0), now.begin() + long(motion_at_0 + Motion::size));
  old.insert(old.end(), now.begin() + long(pass_end_at), now.begin() + long(pass_end_at + Motion::size));
  old.insert(old.end(), now.begin() + long(loads_at), now.begin() + long(loads_at + 3));
  old.insert(old.end(), now.end() - 18, now.end());
  ASSERT_EQ(old.size(), FuelBetweenPasses::kStateSizeLinear);
  FuelBetweenPasses restored(kFuel, kGravity);
  ASSERT_TRUE(restored.set_state(old));
  // The older layout held one committed step, whatever its count says: three steps on, with the
  // scores of the extrapolations made from the restored steps only, both agree in everything.
  for (int n = 0; n < 3; ++n) {
    const double f = 2.0 + n * n;
    for (auto* e : {&estimate, &restored}) e->start_step(motion(0.02 + 0.01 * n, 0.01, 0.3, 0.1), Loads{f, 3, 4});
    ASSERT_TRUE(restored.estimates_before_pass());
    EXPECT_EQ(restored.state(), estimate.state()) << "step " << n;
    const Motion probe = motion(0.03 + 0.01 * n, 0.02, 0.5, 0.5);
    const Loads a = estimate.loads(probe), b = restored.loads(probe);
    EXPECT_EQ(a.fx, b.fx);
    EXPECT_EQ(a.fy, b.fy);
    EXPECT_EQ(a.mz, b.mz);
  }
}

// One committed step with two passes, its loads growing with n so that the extrapolations' scores
// and the three committed loads all differ.
void step_with_two_passes(FuelBetweenPasses& e, int n) {
  const double f = 1.0 + 0.5 * n * n + 0.1 * n * n * n;
  e.start_step(motion(0.01 * n, 0.0, 0.1, 0.2), Loads{f, 2 * f, 3 - f});
  e.passed(motion(0.01 * n, 0.02, 1.0 + 0.1 * n, -2.0), Loads{4 + f, 5, 6 * f});
  e.passed(motion(0.012 * n, 0.021, 1.2, -2.5 + 0.2 * n), Loads{4.5 + f, 5.2 - f, 6.1});
}

TEST(FuelBetweenPasses, ItsStateRoundTripsAndAMalformedOneIsRefused) {
  FuelBetweenPasses estimate(kFuel, kGravity), copy(kFuel, kGravity);
  for (int n = 1; n <= 5; ++n) step_with_two_passes(estimate, n);
  const auto state = estimate.state();
  ASSERT_EQ(state.size(), FuelBetweenPasses::kStateSize);
  ASSERT_TRUE(copy.set_state(state));
  EXPECT_EQ(copy.state(), state);
  // Steps on from the copy are those from the original, bit for bit.
  for (int n = 6; n <= 8; ++n) {
    for (auto* e : {&estimate, &copy}) step_with_two_passes(*e, n);
    EXPECT_EQ(copy.state(), estimate.state()) << "step " << n;
    EXPECT_EQ(copy.extrapolates_quadratically(), estimate.extrapolates_quadratically());
    const Motion probe = motion(0.03, 0.02, 0.5, 0.5);
    const Loads a = estimate.loads(probe), b = copy.loads(probe);
    EXPECT_EQ(a.fx, b.fx);
    EXPECT_EQ(a.fy, b.fy);
    EXPECT_EQ(a.mz, b.mz);
  }
  EXPECT_FALSE(copy.set_state(std::vector<double>(state.begin(), state.end() - 1)));
  auto bad = state;
  bad[0] = 4;  // more committed steps seen than it keeps
  EXPECT_FALSE(copy.set_state(bad));
  bad = state;
  bad[7] = NAN;
  EXPECT_FALSE(copy.set_state(bad));
}

// The coupled problem: a spring-mass structure, m y'' + k y = fy, carrying a fuel whose load is
// minus a lagging share of its rigid inertia and a spring, fy = -c m_f ay - k_f y (an added mass
// c m_f, with c = 0.27 as on the 40 % tank), plus the fuel's weight, which the structure balances.
class LaggingFuel : public Fuel {
 public:
  explicit LaggingFuel(double share) : share_(share) {}
  void configure(const Params&, const Context&) override {}
  MassProperties mass_at_rest() const override { return {kMass, 0, 0, 0, 800}; }
  Loads initialize(const Motion& m0) override { return load(m0); }
  Loads advance(const Step& step) override {
    ++passes;
    return load(step.end);
  }
  void commit() override {}
  static constexpr double kMass = 1.5, kStiffness = 10.0;
  int passes = 0;

 private:
  Loads load(const Motion& m) const { return {0, -share_ * kMass * m.ay - kStiffness * m.y - kMass * kGravity, 0}; }
  double share_;
};

class Column : public Structure {
 public:
  explicit Column(double y0) { committed_.q(0) = y0; }
  void configure(const Params&, const Context&) override {}
  Motion initial_motion() const override { return sloshwing::test::heave_motion(committed_); }
  Motion initialize(const Loads& loads0) override {
    committed_.a = newmark_.acceleration(committed_.q, committed_.v, Vector1(loads0.fy + weight_balance()));
    trial_ = committed_;
    return sloshwing::test::heave_motion(committed_);
  }
  Motion advance(double, double dt, const Loads& loads_end) override {
    trial_ = newmark_.step(committed_, dt, Vector1(loads_end.fy + weight_balance()));
    return sloshwing::test::heave_motion(trial_);
  }
  void commit() override { committed_ = trial_; }

 private:
  using Vector1 = NewmarkLinear<1>::Vector;
  static double weight_balance() { return LaggingFuel::kMass * kGravity; }
  NewmarkLinear<1> newmark_{NewmarkLinear<1>::Matrix(2.0), NewmarkLinear<1>::Matrix(0.0),
                            NewmarkLinear<1>::Matrix(50.0)};
  NewmarkLinear<1>::State committed_, trial_;
};

class QuietLog : public Log {
 public:
  void debug(const std::string&) const override {}
  void info(const std::string&) const override {}
  void warn(const std::string&) const override {}
};

struct Outcome {
  std::vector<double> y;
  double passes_per_step_after_warmup = 0;
  int steps_with_every_pass = 0;
  std::vector<int> iterations;
};

// The lagging fuel as the coupling sees it, with its mass at rest for the estimate.
CoupledLoadModel lagging_fuel_model(const std::shared_ptr<LaggingFuel>& fuel) {
  CoupledLoadModel model{Role::fuel, "lagging", fuel};
  model.at_rest = fuel->mass_at_rest();
  model.gravity = kGravity;
  return model;
}

// IQN-ILS converged tightly, the fuel in the iterations as `mode` says.
CouplingSettings tight_settings(FuelInIterations mode) {
  CouplingSettings s;
  s.tolerance = 1e-6;
  s.absolute_tolerance = 1e-14;
  s.relaxation = RelaxationKind::iqn_ils;
  s.fuel_in_iterations = mode;
  return s;
}

Outcome run(FuelInIterations mode, int steps, double dt, int max_iterations = 50) {
  QuietLog log;
  auto fuel = std::make_shared<LaggingFuel>(0.27);
  CouplingSettings s = tight_settings(mode);
  s.max_iterations = max_iterations;
  Scheduler scheduler(std::make_shared<Column>(0.1), "column", {lagging_fuel_model(fuel)}, s, log);
  scheduler.initialize();
  Outcome out;
  int passes_after_warmup = 0;
  for (int k = 0; k < steps; ++k) {
    const int before = fuel->passes;
    const StepReport r = scheduler.step(dt);
    EXPECT_TRUE(r.converged) << "step " << k;
    EXPECT_EQ(r.fuel_passes, fuel->passes - before) << "step " << k;
    if (k >= 5) passes_after_warmup += r.fuel_passes;
    out.y.push_back(scheduler.committed().motion.y);
    out.steps_with_every_pass += r.every_pass ? 1 : 0;
    out.iterations.push_back(r.iterations);
  }
  EXPECT_EQ(scheduler.steps_with_every_pass(), out.steps_with_every_pass);
  out.passes_per_step_after_warmup = double(passes_after_warmup) / double(steps - 5);
  return out;
}

TEST(FuelBetweenPasses, ConvergedStepsAreTheMonolithicOnesWithTwoPassesAStep) {
  const double dt = 0.05;
  const int steps = 40;
  // The monolithic step: (m + c m_f) y'' + (k + k_f) y = 0.
  NewmarkLinear<1> n(NewmarkLinear<1>::Matrix(2.0 + 0.27 * LaggingFuel::kMass), NewmarkLinear<1>::Matrix(0.0),
                     NewmarkLinear<1>::Matrix(50.0 + LaggingFuel::kStiffness));
  NewmarkLinear<1>::State exact;
  exact.q(0) = 0.1;
  exact.a = n.acceleration(exact.q, exact.v, NewmarkLinear<1>::Vector(0.0));
  const Outcome estimated = run(FuelInIterations::rigid_inertia, steps, dt);
  const Outcome full = run(FuelInIterations::full, steps, dt);
  for (int k = 0; k < steps; ++k) {
    exact = n.step(exact, dt, NewmarkLinear<1>::Vector(0.0));
    EXPECT_NEAR(estimated.y[std::size_t(k)], exact.q(0), 1e-8) << "step " << k;
    EXPECT_NEAR(full.y[std::size_t(k)], exact.q(0), 1e-8) << "step " << k;
  }
  EXPECT_LE(estimated.passes_per_step_after_warmup, 2.0);
  EXPECT_GT(full.passes_per_step_after_warmup, estimated.passes_per_step_after_warmup);
}

// With [coupling] load_models = "side_by_side", the flow advancing alone between the fuel's passes
// keeps every thread (it is called outside a parallel region); only an iteration in which both
// pass runs them on a thread each.
TEST(FuelBetweenPasses, AFlowAdvancingAloneIsNotPutOnAThreadOfItsOwn) {
  class ThreadWatcher : public Aerodynamics {
   public:
    int alone = 0, beside = 0;
    void configure(const Params&, const Context&) override {}
    Loads initialize(const Motion&) override { return {}; }
    Loads advance(const Step&) override {
      ++(omp_in_parallel() ? beside : alone);
      return {};
    }
    void commit() override {}
  };
  QuietLog log;
  auto flow = std::make_shared<ThreadWatcher>();
  CouplingSettings s = tight_settings(FuelInIterations::rigid_inertia);
  s.load_models_side_by_side = true;
  Scheduler scheduler(
      std::make_shared<Column>(0.1), "column",
      {lagging_fuel_model(std::make_shared<LaggingFuel>(0.27)), CoupledLoadModel{Role::aerodynamics, "watcher", flow}},
      s, log);
  scheduler.initialize();
  int iterations = 0, passes = 0;
  for (int k = 0; k < 10; ++k) {
    const StepReport r = scheduler.step(0.05);
    iterations += r.iterations;
    passes += r.fuel_passes;
  }
  EXPECT_EQ(flow->alone + flow->beside, iterations);
  EXPECT_EQ(flow->beside, passes);  // the fuel's passes, on a thread each
  EXPECT_GT(flow->alone, 0);
}

// Iterations on the estimate that reach their cap take the step again with every pass, and the
// step converges as with "full": a cap of 5 leaves the estimate's rounds (estimated iterations, a
// confirming pass, more estimated iterations, another pass) too few, but not "full"'s iterations.
TEST(FuelBetweenPasses, AStepWhoseEstimateReachesTheCapIsTakenAgainWithEveryPass) {
  const double dt = 0.05;
  const int steps = 20, cap = 5;
  const Outcome full = run(FuelInIterations::full, steps, dt, cap);
  const Outcome estimated = run(FuelInIterations::rigid_inertia, steps, dt, cap);
  for (int k = 0; k < steps; ++k) EXPECT_LE(full.iterations[std::size_t(k)], cap) << "step " << k;
  EXPECT_GT(estimated.steps_with_every_pass, 0);
  EXPECT_EQ(full.steps_with_every_pass, 0);
  for (int k = 0; k < steps; ++k)
    EXPECT_NEAR(estimated.y[std::size_t(k)], full.y[std::size_t(k)], 1e-8) << "step " << k;
}

TEST(FuelBetweenPasses, AFuelThatDoesNotReportItsMassIsRefusedNamingTheKey) {
  class Anonymous : public Fuel {
   public:
    void configure(const Params&, const Context&) override {}
    Loads initialize(const Motion&) override { return {}; }
    Loads advance(const Step&) override { return {}; }
    void commit() override {}
  };
  QuietLog log;
  CouplingSettings s;
  s.fuel_in_iterations = FuelInIterations::rigid_inertia;
  s.fuel_in_iterations_where = SourceLocation{"case.toml", 12};
  try {
    Scheduler scheduler(std::make_shared<Column>(0.1), "column",
                        {CoupledLoadModel{Role::fuel, "anonymous", std::make_shared<Anonymous>()}}, s, log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("case.toml:12"), std::string::npos) << what;
    EXPECT_NE(what.find("fuel_in_iterations"), std::string::npos) << what;
    EXPECT_NE(what.find("anonymous"), std::string::npos) << what;
  }
}

}  // namespace

// The coupled step in process, with fake plugins whose answer is known: a spring-mass structure
// (Newmark average acceleration) and load models that are springs, dampers or probes. What the
// scheduler promises (coupling/scheduler.hpp and the life cycle in sloshwing/plugin.hpp): the
// converged step is the monolithic one, every trial starts from the committed state, commits come
// once per step after the last trial, the fuel is subcycled with the motion interpolated linearly,
// the iteration cap warns or stops as the case says, non-finite loads stop the run naming the
// plugin, and a trial a plugin refuses takes the step again once before the run stops.
#include "coupling/scheduler.hpp"

#include "coupling/predictor.hpp"
#include "heave_motion.hpp"

#include <sloshwing/toolkit/newmark.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace {

using namespace sloshwing;

// Every call the fakes receive, in order: "advance aero", "commit structure", ...
using CallLog = std::vector<std::string>;

// Side by side, two load models record their calls from two threads at once.
void record(CallLog& calls, std::string call) {
  static std::mutex guard;
  const std::lock_guard<std::mutex> lock(guard);
  calls.push_back(std::move(call));
}

class QuietLog : public Log {
 public:
  void debug(const std::string&) const override {}
  void info(const std::string&) const override {}
  void warn(const std::string& m) const override { warnings.push_back(m); }
  mutable std::vector<std::string> warnings;
};

// m y'' + k y = fy, in y only, by average-acceleration Newmark (the toolkit's).
class SpringMass : public Structure {
 public:
  SpringMass(double mass, double stiffness, double y0, CallLog& calls)
      : newmark_(Matrix1(mass), Matrix1(0.0), Matrix1(stiffness)), calls_(calls) {
    committed_.q(0) = y0;
  }
  void configure(const Params&, const Context&) override {}
  Motion initial_motion() const override { return sloshwing::test::heave_motion(committed_); }
  Motion initialize(const Loads& loads0) override {
    committed_.a = newmark_.acceleration(committed_.q, committed_.v, Vector1(loads0.fy));
    trial_ = committed_;
    return sloshwing::test::heave_motion(committed_);
  }
  Motion advance(double, double dt, const Loads& loads_end) override {
    record(calls_, "advance structure");
    trial_ = newmark_.step(committed_, dt, Vector1(loads_end.fy));
    if (std::abs(trial_.q(0)) > limit) throw Unstable("the mass left its range: y = " + std::to_string(trial_.q(0)));
    return sloshwing::test::heave_motion(trial_);
  }
  double limit = INFINITY;  // a trial beyond |y| = limit is refused, as pitch_plunge's limit_alpha_deg
  void commit() override {
    record(calls_, "commit structure");
    committed_ = trial_;
  }

 private:
  using Matrix1 = NewmarkLinear<1>::Matrix;
  using Vector1 = NewmarkLinear<1>::Vector;
  NewmarkLinear<1> newmark_;
  NewmarkLinear<1>::State committed_, trial_;
  CallLog& calls_;
};

// A spring to ground, fy = -k y at the end of the step, that records what each trial saw.
class Spring : public Fuel {
 public:
  Spring(std::string name, double stiffness, CallLog& calls, double stable_dt = std::numeric_limits<double>::infinity())
      : name_(std::move(name)), k_(stiffness), stable_dt_(stable_dt), calls_(calls) {}
  void configure(const Params&, const Context&) override {}
  Loads initialize(const Motion& m0) override { return {0, -k_ * m0.y, 0}; }
  Loads advance(const Step& step) override {
    record(calls_, "advance " + name_);
    steps.push_back(step);
    if (nan_from_step > 0 && step.t >= nan_from_step * step.dt - 1e-12) return {0, std::nan(""), 0};
    const double jitter = steps.size() % 2 ? restless_load : -restless_load;
    const double kick = kick_from_trial > 0 && steps.size() >= std::size_t(kick_from_trial) &&
                                steps.size() < std::size_t(kick_from_trial + kick_trials)
                            ? kick_load
                            : 0.0;
    return {0, -k_ * step.end.y + jitter + kick, 0};
  }
  void commit() override { record(calls_, "commit " + name_); }
  void discard_trials() override { ++discarded; }
  double stable_dt() const override { return stable_dt_; }
  // With restless_state: an internal quantity that moves by one at every trial whatever the motion
  // does (as a fuel's state can while its loads have settled).
  std::vector<double> convergence_quantities() const override {
    return restless_state ? std::vector<double>{double(steps.size())} : std::vector<double>{};
  }

  std::vector<Step> steps;  // every trial's step, in order
  bool restless_state = false;
  // A load that alternates by this much from trial to trial whatever the motion does.
  double restless_load = 0;
  int nan_from_step = 0;  // >0: non-finite loads from this step (counted from 0) on
  int discarded = 0;      // calls of discard_trials()
  // kick_load added to the trials numbered kick_from_trial (counted from 1 over the run) to
  // kick_from_trial + kick_trials - 1: a slam's load at one wild iterate.
  int kick_from_trial = 0, kick_trials = 1;
  double kick_load = 0;

 private:
  std::string name_;
  double k_, stable_dt_;
  CallLog& calls_;
};

CouplingSettings tight() {
  CouplingSettings s;
  s.tolerance = 1e-12;
  s.absolute_tolerance = 1e-14;
  return s;
}

struct Rig {
  CallLog calls;
  QuietLog log;
  std::shared_ptr<SpringMass> structure;
  std::vector<std::shared_ptr<Spring>> springs;
  std::unique_ptr<Scheduler> scheduler;

  Rig(const std::vector<double>& stiffnesses, const CouplingSettings& settings, double stable_dt = INFINITY) {
    structure = std::make_shared<SpringMass>(2.0, 50.0, 0.1, calls);
    std::vector<CoupledLoadModel> models;
    for (std::size_t i = 0; i < stiffnesses.size(); ++i) {
      const std::string name = "spring" + std::to_string(i);
      springs.push_back(std::make_shared<Spring>(name, stiffnesses[i], calls, i == 0 ? stable_dt : INFINITY));
      models.push_back({i == 0 ? Role::fuel : Role::aerodynamics, name, springs.back()});
    }
    scheduler = std::make_unique<Scheduler>(structure, "spring_mass", models, settings, log);
    scheduler->initialize();
    calls.clear();
  }
};

// The monolithic answer: one Newmark step of m y'' + (k + sum k_i) y = 0.
std::vector<double> monolithic(double extra_stiffness, double dt, int steps) {
  NewmarkLinear<1> n(NewmarkLinear<1>::Matrix(2.0), NewmarkLinear<1>::Matrix(0.0),
                     NewmarkLinear<1>::Matrix(50.0 + extra_stiffness));
  NewmarkLinear<1>::State s;
  s.q(0) = 0.1;
  s.a = n.acceleration(s.q, s.v, NewmarkLinear<1>::Vector(0.0));
  std::vector<double> y;
  for (int k = 0; k < steps; ++k) {
    s = n.step(s, dt, NewmarkLinear<1>::Vector(0.0));
    y.push_back(s.q(0));
  }
  return y;
}

TEST(Scheduler, ConvergedStepsAreTheMonolithicOnes) {
  // Two springs on a spring-mass (stiffness 50 + 30 + 20): the coupled fixed point of each step is
  // the monolithic Newmark step, to the coupling tolerance.
  for (auto relaxation : {RelaxationKind::constant, RelaxationKind::aitken, RelaxationKind::iqn_ils}) {
    CouplingSettings s = tight();
    s.relaxation = relaxation;
    Rig rig({30.0, 20.0}, s);
    const double dt = 0.05;
    const auto reference = monolithic(50.0, dt, 40);
    for (int k = 0; k < 40; ++k) {
      const StepReport r = rig.scheduler->step(dt);
      EXPECT_TRUE(r.converged);
      EXPECT_NEAR(rig.scheduler->committed().motion.y, reference[std::size_t(k)], 1e-10) << "step " << k;
    }
    EXPECT_NEAR(rig.scheduler->committed().t, 40 * dt, 1e-12);
    EXPECT_EQ(rig.scheduler->committed().step, 40);
    EXPECT_EQ(rig.scheduler->steps_not_converged(), 0);
  }
}

TEST(Scheduler, EveryTrialStartsFromTheCommittedStateAndCommitsComeOnceAfterTheLast) {
  CouplingSettings s = tight();
  s.relaxation = RelaxationKind::constant;  // several trials per step (Aitken solves this linear coupling in two)
  s.predictor = Predictor::structure;       // its trial of the structure comes first (its test is below)
  Rig rig({30.0, 20.0}, s);
  for (int k = 0; k < 3; ++k) {
    const Motion committed = rig.scheduler->committed().motion;
    const std::size_t first = rig.springs[0]->steps.size();
    rig.calls.clear();
    const StepReport r = rig.scheduler->step(0.05);
    ASSERT_GT(r.iterations, 3);  // a real iteration, not one pass
    // Per iteration: each load model, then the structure; then the commits, load models first.
    CallLog expected{"advance structure"};
    for (int i = 0; i < r.iterations; ++i)
      expected.insert(expected.end(), {"advance spring0", "advance spring1", "advance structure"});
    expected.insert(expected.end(), {"commit spring0", "commit spring1", "commit structure"});
    EXPECT_EQ(rig.calls, expected);
    for (std::size_t i = first; i < rig.springs[0]->steps.size(); ++i) {
      const Step& st = rig.springs[0]->steps[i];
      EXPECT_EQ(st.begin.y, committed.y);  // exactly: the trials do not move the committed state
      EXPECT_EQ(st.begin.vy, committed.vy);
      EXPECT_DOUBLE_EQ(st.t, 0.05 * k);
    }
  }
}

TEST(Scheduler, TheFirstGuessIsTheQuadraticPredictionByDefault) {
  Rig rig({30.0}, tight());
  rig.scheduler->step(0.05);
  const Motion c = rig.scheduler->committed().motion;
  const std::size_t first = rig.springs[0]->steps.size();
  rig.scheduler->step(0.05);
  const Step& guess = rig.springs[0]->steps[first];
  EXPECT_NEAR(guess.end.y, c.y + 0.05 * c.vy + 0.5 * 0.05 * 0.05 * c.ay, 1e-15);
  EXPECT_NEAR(guess.end.vy, c.vy + 0.05 * c.ay, 1e-15);
}

TEST(Scheduler, TheStructurePredictorIsTheStructureUnderLoadsExtrapolatedLinearly) {
  // predictor = "structure": the structure's own step under 2 L(n) - L(n-1), here the spring's
  // fy = -30 y of the last two committed steps; it lies nearer the converged motion than the
  // quadratic extrapolation of the motion (this is what saves the load models' inner iterations).
  const double dt = 0.05;
  CouplingSettings s = tight();
  s.predictor = Predictor::structure;
  Rig rig({30.0}, s);
  for (int k = 0; k < 3; ++k) rig.scheduler->step(dt);
  const CommittedState c = rig.scheduler->committed();
  ASSERT_TRUE(c.previous_loads.has_value());
  const Loads predicted = extrapolate_loads(rig.scheduler->total_loads(), c.previous_loads);
  EXPECT_DOUBLE_EQ(predicted.fy, 2 * (-30 * c.motion.y) - c.previous_loads->fy);
  // The structure alone under those loads, from a twin run to the same committed step.
  Rig twin({30.0}, s);
  for (int k = 0; k < 3; ++k) twin.scheduler->step(dt);
  const Motion expected = twin.structure->advance(c.t, dt, predicted);
  const std::size_t first = rig.springs[0]->steps.size();
  rig.scheduler->step(dt);
  const Motion guess = rig.springs[0]->steps[first].end;
  EXPECT_EQ(guess.y, expected.y);  // bit for bit: the same computation
  EXPECT_EQ(guess.vy, expected.vy);
  const Motion converged = rig.scheduler->committed().motion;
  const Motion quadratic = extrapolate_motion(c.motion, dt, Predictor::quadratic);
  EXPECT_LT(std::abs(guess.y - converged.y), 0.1 * std::abs(quadratic.y - converged.y));
  EXPECT_LT(std::abs(guess.vy - converged.vy), 0.1 * std::abs(quadratic.vy - converged.vy));
}

TEST(Scheduler, TheFuelIsSubcycledToItsStableStepWithTheMotionInterpolatedLinearly) {
  // stable_dt 0.004 s, safety 0.9: ceil(0.05 / 0.0036) = 14 substeps; the other model takes one.
  Rig rig({30.0, 20.0}, tight(), 0.004);
  EXPECT_EQ(rig.scheduler->fuel_substeps(0.05), 14);
  const StepReport r = rig.scheduler->step(0.05);
  EXPECT_EQ(r.fuel_substeps, 14);
  const Step& fuel = rig.springs[0]->steps.back();
  EXPECT_EQ(fuel.substeps, 14);
  EXPECT_EQ(rig.springs[1]->steps.back().substeps, 1);
  EXPECT_DOUBLE_EQ(fuel.substep_dt(), 0.05 / 14);
  for (int k = 0; k <= 14; ++k) {
    const double f = k / 14.0;
    EXPECT_NEAR(fuel.motion_after_substep(k).y, (1 - f) * fuel.begin.y + f * fuel.end.y, 1e-15);
  }
  // [coupling] fuel_substeps given: that many, whatever stable_dt says.
  CouplingSettings fixed = tight();
  fixed.fuel_substeps = 32;
  Rig given({30.0}, fixed, 0.004);
  EXPECT_EQ(given.scheduler->step(0.05).fuel_substeps, 32);
  // A time step the fuel cannot take even subcycled as given is refused before the run.
  fixed.fuel_substeps = 4;
  Rig too_few({30.0}, fixed, 0.004);
  EXPECT_THROW(too_few.scheduler->check_time_step(0.05, SourceLocation{"case.toml", 3}, "dt"), InputError);
}

TEST(Scheduler, TheIterationCapWarnsOrStopsAsTheCaseSays) {
  CouplingSettings capped = tight();
  capped.max_iterations = 2;
  capped.relaxation = RelaxationKind::constant;
  Rig warn({30.0}, capped);
  const StepReport r = warn.scheduler->step(0.05);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(warn.scheduler->steps_not_converged(), 1);
  ASSERT_EQ(warn.log.warnings.size(), 1u);
  EXPECT_NE(warn.log.warnings[0].find("did not converge in 2 iterations"), std::string::npos) << warn.log.warnings[0];
  EXPECT_EQ(warn.scheduler->committed().step, 1);  // committed all the same

  capped.fail_on_max_iterations = true;
  Rig stop({30.0}, capped);
  EXPECT_THROW(stop.scheduler->step(0.05), Unstable);
  EXPECT_EQ(stop.scheduler->committed().step, 0);  // nothing committed
}

// The measure's tests: `measure` at `tolerance`, capped at 12 iterations.
CouplingSettings measured_by(ConvergenceMeasureKind measure, double tolerance) {
  CouplingSettings s;
  s.tolerance = tolerance;
  s.max_iterations = 12;
  s.measure = measure;
  return s;
}

TEST(Scheduler, TheInterfaceMeasureComparesLoadsNotAModelsOwnQuantities) {
  // The paper's measure follows the restless quantity and never converges; the interface measure
  // compares the spring's loads, which converge with the motion.
  for (const auto measure : {ConvergenceMeasureKind::paper, ConvergenceMeasureKind::interface}) {
    Rig rig({30.0}, measured_by(measure, 1e-6));
    rig.springs[0]->restless_state = true;
    rig.scheduler->initialize();  // again, with the quantity there from the start
    const StepReport r = rig.scheduler->step(0.01);
    if (measure == ConvergenceMeasureKind::paper) {
      EXPECT_FALSE(r.converged);
      EXPECT_EQ(r.iterations, 12);
    } else {
      EXPECT_TRUE(r.converged);
      EXPECT_LT(r.iterations, 12);
    }
  }
}

TEST(Scheduler, TheMotionMeasureIgnoresLoadsThatDoNotMoveTheStructure) {
  // A spring whose own quantity moves at every trial (restless_state) and whose load swings by
  // 2e-4 N from trial to trial (restless_load = 1e-4, alternating), where its load changes by
  // about 6e-3 N over the step: 3e-2 of that change, 30 times the tolerance. So neither the
  // paper's measure nor the interface measure converges. Over dt = 0.01 s the 2 kg mass answers
  // the swing by about 1e-5 of the step's change of its displacement and velocity, so the motion
  // measure converges, on the monolithic step to well within the tolerance.
  const double dt = 0.01;
  const double y_monolithic = monolithic(30.0, dt, 1)[0];
  for (const auto measure :
       {ConvergenceMeasureKind::paper, ConvergenceMeasureKind::interface, ConvergenceMeasureKind::motion}) {
    Rig rig({30.0}, measured_by(measure, 1e-3));
    rig.springs[0]->restless_state = true;
    rig.springs[0]->restless_load = 1e-4;
    rig.scheduler->initialize();  // again, with the quantity there from the start
    const double y0 = rig.scheduler->committed().motion.y;
    const StepReport r = rig.scheduler->step(dt);
    if (measure == ConvergenceMeasureKind::motion) {
      EXPECT_TRUE(r.converged);
      EXPECT_LT(r.iterations, 12);
      EXPECT_NEAR(rig.scheduler->committed().motion.y, y_monolithic, 1e-3 * std::abs(y_monolithic - y0));
    } else {
      EXPECT_FALSE(r.converged) << "measure " << int(measure);
      EXPECT_EQ(r.iterations, 12);
    }
  }
}

TEST(Scheduler, NonFiniteLoadsStopTheStepNamingThePlugin) {
  Rig rig({30.0, 20.0}, tight());
  rig.springs[1]->nan_from_step = 2;
  rig.scheduler->step(0.05);
  rig.scheduler->step(0.05);
  try {
    rig.scheduler->step(0.05);
    FAIL() << "expected Unstable";
  } catch (const Unstable& e) {
    EXPECT_NE(std::string(e.what()).find("aerodynamics plugin 'spring1' gave non-finite loads"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(rig.scheduler->committed().step, 2);
}

TEST(Scheduler, ARefusedTrialTakesTheStepAgainFromItsFirstGuessWithoutEarlierColumns) {
  // A load kick at the second trial of step 4 throws the mass out of its range; the step taken
  // again from its first guess converges on the monolithic answer, as every other step does.
  CouplingSettings s = tight();
  s.relaxation = RelaxationKind::iqn_ils;
  s.iqn_reuse_steps = 2;
  Rig rig({30.0, 20.0}, s);
  rig.structure->limit = 0.2;  // the response stays within 0.1
  const double dt = 0.05;
  const auto reference = monolithic(50.0, dt, 6);
  for (int k = 0; k < 6; ++k) {
    auto& spring = *rig.springs[0];
    if (k == 3) {
      spring.kick_from_trial = int(spring.steps.size()) + 2;
      spring.kick_load = 1e4;
    }
    const std::size_t first = spring.steps.size();
    const StepReport r = rig.scheduler->step(dt);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.after_refusal, k == 3) << "step " << k;
    EXPECT_NEAR(rig.scheduler->committed().motion.y, reference[std::size_t(k)], 1e-10) << "step " << k;
    if (k == 2) {
      // The first step's columns are kept (the next steps converged on them without new ones).
      EXPECT_EQ(rig.scheduler->committed().relaxation_columns.at(0), 1.0);
    }
    if (k == 3) {
      // The third trial is the first of the step taken again: at the step's first guess.
      ASSERT_GT(spring.steps.size(), first + 3);
      EXPECT_EQ(spring.steps[first + 2].end.y, spring.steps[first].end.y);
      // The first step's columns were dropped: the step taken again begins with a relaxation step,
      // not with their quasi-Newton guess, which on this linear problem would be the answer itself.
      EXPECT_GT(std::abs(spring.steps[first + 3].end.y - reference[3]), 1e-6);
      EXPECT_EQ(rig.scheduler->committed().relaxation_columns.at(0), 1.0);  // this step's own
    }
  }
  EXPECT_EQ(rig.scheduler->steps_after_refusal(), 1);
  for (const auto& spring : rig.springs) EXPECT_EQ(spring->discarded, 1);  // a warm start would be dropped
  ASSERT_EQ(rig.log.warnings.size(), 1u);
  EXPECT_NE(rig.log.warnings[0].find("step 4 iteration 2: the mass left its range"), std::string::npos)
      << rig.log.warnings[0];
}

TEST(Scheduler, ARefusalAtTheFirstGuessOrInTheStepTakenAgainStops) {
  // Out of range at the first guess, with every model passing: nothing to take again.
  {
    Rig rig({30.0, 20.0}, tight());
    rig.structure->limit = 0.05;  // the mass starts at 0.1
    EXPECT_THROW(rig.scheduler->step(0.05), Unstable);
    EXPECT_EQ(rig.scheduler->steps_after_refusal(), 0);
    EXPECT_EQ(rig.scheduler->committed().step, 0);
  }
  // Kicked at the second trial and at the first of the step taken again: stopped, saying so.
  Rig rig({30.0, 20.0}, tight());
  rig.structure->limit = 0.2;
  rig.springs[0]->kick_from_trial = 2;
  rig.springs[0]->kick_trials = 2;
  rig.springs[0]->kick_load = 1e4;
  try {
    rig.scheduler->step(0.05);
    FAIL() << "expected Unstable";
  } catch (const Unstable& e) {
    EXPECT_NE(std::string(e.what()).find("the mass left its range"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in step 1 taken again after an earlier trial was refused"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(rig.scheduler->steps_after_refusal(), 1);
  EXPECT_EQ(rig.scheduler->committed().step, 0);
}

TEST(Scheduler, SideBySideGivesTheSameStepsAsInTurn) {
  CouplingSettings s = tight();
  Rig in_turn({30.0, 20.0}, s);
  s.load_models_side_by_side = true;
  Rig side_by_side({30.0, 20.0}, s);
  EXPECT_TRUE(side_by_side.scheduler->cost().side_by_side);
  for (int k = 0; k < 10; ++k) {
    const StepReport a = in_turn.scheduler->step(0.05), b = side_by_side.scheduler->step(0.05);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(in_turn.scheduler->committed().motion.y, side_by_side.scheduler->committed().motion.y);  // bit for bit
  }
}

TEST(Scheduler, ResumeTakesTheCommittedStateOfARestartAndRefusesOneOfAnotherCase) {
  // The scheduler's share of a restart: a fresh scheduler whose plugins already hold the states
  // of step 5 (here: run to step 5 again) continues from the committed state it is handed exactly
  // as the uninterrupted one does.
  Rig a({30.0}, tight()), b({30.0}, tight());
  for (int k = 0; k < 5; ++k) a.scheduler->step(0.05), b.scheduler->step(0.05);
  CommittedState handed = a.scheduler->committed();
  b.scheduler->resume(handed);
  EXPECT_EQ(b.scheduler->committed().step, 5);
  EXPECT_EQ(b.scheduler->committed().t, handed.t);
  for (int k = 0; k < 5; ++k) {
    a.scheduler->step(0.05);
    b.scheduler->step(0.05);
    EXPECT_EQ(a.scheduler->committed().motion.y, b.scheduler->committed().motion.y);
  }
  // The predictor's second point travels with the state: without it the next step's first guess,
  // and so its converged answer within the tolerance, differs.
  EXPECT_TRUE(handed.previous_loads.has_value());
  handed.model_loads.push_back({});  // loads of two load models for a case with one
  EXPECT_THROW(b.scheduler->resume(handed), InputError);
}

}  // namespace

#include "coupling/scheduler.hpp"

#include "coupling/run_stopped.hpp"

#include "coupling/predictor.hpp"
#include "run/wall_clock.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <utility>

namespace sloshwing {
namespace {

std::string describe(const Loads& l) {
  std::ostringstream s;
  s << "fx=" << l.fx << " fy=" << l.fy << " mz=" << l.mz;
  return s.str();
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b, const std::string& who) {
  if (a.size() != b.size())
    throw std::logic_error(who + " changed the number of its convergence quantities within a step");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

}  // namespace

void Scheduler::advance_load_models(const std::vector<Step>& steps, std::vector<Loads>& loads,
                                    const std::vector<bool>& passes) {
  const auto phase = std::chrono::steady_clock::now();
  auto advance = [&](std::size_t i) {
    if (!passes[i]) return;
    const auto start = std::chrono::steady_clock::now();
    loads[i] = attributed_to(role_name(models_[i].role), [&] { return models_[i].model->advance(steps[i]); });
    cost_.models[i] += seconds_since(start);
  };
  // Side by side only when two or more models pass: a model advancing alone (the flow in the
  // iterations between a fuel's passes) keeps every thread for its own regions.
  const auto passing = std::count(passes.begin(), passes.end(), true);
  if (cost_.side_by_side && passing > 1) {
    // One thread per load model; the plugins' own OpenMP regions inside run on that thread alone
    // (nested parallelism is off), so two models share the cores instead of each taking both in
    // turn. An exception on either thread is carried out and rethrown here.
    std::vector<std::exception_ptr> failures(models_.size());
#pragma omp parallel for num_threads(static_cast <int>(models_.size())) schedule(static, 1)
    for (std::size_t i = 0; i < models_.size(); ++i) {
      try {
        advance(i);
      } catch (...) { failures[i] = std::current_exception(); }
    }
    // A failure that is not a plugin's Unstable (a bug, no memory) leaves at once, ahead of any
    // Unstable: the step must not be taken again over it (see step()).
    std::exception_ptr unstable;
    for (const auto& f : failures) {
      if (!f) continue;
      try {
        std::rethrow_exception(f);
      } catch (const Unstable&) {
        if (!unstable) unstable = f;
      }
    }
    if (unstable) std::rethrow_exception(unstable);
  } else {
    for (std::size_t i = 0; i < models_.size(); ++i) advance(i);
  }
  cost_.load_models += seconds_since(phase);
}

Scheduler::Scheduler(std::shared_ptr<Structure> structure, std::string structure_name,
                     std::vector<CoupledLoadModel> models, CouplingSettings settings, const Log& log)
    : structure_(std::move(structure)),
      structure_name_(std::move(structure_name)),
      models_(std::move(models)),
      settings_(settings),
      log_(log),
      relaxation_(settings),
      convergence_(settings.tolerance, settings.absolute_tolerance, settings.tolerance_scale) {
  cost_.models.assign(models_.size(), 0.0);
  cost_.side_by_side = settings_.load_models_side_by_side && models_.size() > 1;
  std::vector<std::string> names;
  const char* what = settings_.measure == ConvergenceMeasureKind::interface ? " loads" : " quantities";
  between_passes_.reserve(models_.size());
  for (const auto& m : models_) {
    std::optional<FuelBetweenPasses> between;
    if (settings_.fuel_in_iterations == FuelInIterations::rigid_inertia && m.subcycled()) {
      if (!m.at_rest.known())
        throw InputError(settings_.fuel_in_iterations_where, "[coupling] fuel_in_iterations",
                         "\"rigid_inertia\" needs the fuel's mass at rest, which " + m.who() +
                             " does not report (Fuel::mass_at_rest); use \"full\"");
      between.emplace(m.at_rest, m.gravity);
    }
    const bool loads_measured = between || settings_.measure == ConvergenceMeasureKind::interface;
    names.push_back(std::string(role_name(m.role)) + " " + m.name + (loads_measured ? " loads" : what));
    between_passes_.push_back(std::move(between));
  }
  convergence_.name_model_quantities(names);
}

void Scheduler::initialize() {
  // The load models see the initial motion, the structure answers with accelerations consistent
  // with their loads; loads that depend on acceleration (added mass, fuel inertia) then differ, so
  // the exchange is repeated until the initial accelerations settle. A prescribed structure's
  // initial motion is already complete.
  Motion m0 = structure_->initial_motion();
  const int rounds = structure_->prescribed() || models_.empty() ? 1 : 20;
  for (int round = 1; round <= rounds; ++round) {
    Loads total;
    committed_ = CommittedState{};
    for (std::size_t i = 0; i < models_.size(); ++i) {
      auto& m = models_[i];
      const Loads l = m.model->initialize(m0);
      if (!l.finite()) throw Unstable(m.who() + " gave non-finite initial loads: " + describe(l));
      committed_.model_loads.push_back(l);
      committed_.model_quantities.push_back(measured_quantities(i, l));
      total += l;
    }
    const Motion next = structure_->initialize(total);
    if (!next.finite()) throw Unstable("structure plugin '" + structure_name_ + "' gave a non-finite initial motion");
    const double change = std::abs(next.ax - m0.ax) + std::abs(next.ay - m0.ay) + std::abs(next.alpha - m0.alpha);
    const double size = std::abs(next.ax) + std::abs(next.ay) + std::abs(next.alpha);
    committed_.motion = next;
    m0 = next;
    if (change <= 1e-12 * size || change == 0) break;
  }
}

void Scheduler::resume(const CommittedState& state) {
  if (state.model_loads.size() != models_.size())
    throw InputError("restart file has loads for " + std::to_string(state.model_loads.size()) +
                     " load models, the case has " + std::to_string(models_.size()));
  committed_ = state;
  committed_.model_quantities.clear();
  for (std::size_t i = 0; i < models_.size(); ++i)
    committed_.model_quantities.push_back(measured_quantities(i, state.model_loads[i]));
  relaxation_.set_carried(state.relaxation);
  relaxation_.load_columns(state.relaxation_columns);
  // A restart file without the estimates (written by a run of fuel_in_iterations = "full")
  // starts them afresh: a pass at each of the next two steps' first iterations. A case that
  // estimates no fuel (a run of "full" going on from one of "rigid_inertia") has no use for them:
  // they only shorten the iterations, and the committed state is whole without them.
  if (state.fuel_estimates.empty() || !has_estimates()) return;
  // Each fuel's estimate has the same size: today's, or that of a file from before the quadratic
  // extrapolation.
  const auto estimated = std::size_t(
      std::count_if(between_passes_.begin(), between_passes_.end(), [](const auto& b) { return b.has_value(); }));
  const std::size_t n = state.fuel_estimates.size() == estimated * FuelBetweenPasses::kStateSizeLinear
                            ? FuelBetweenPasses::kStateSizeLinear
                            : FuelBetweenPasses::kStateSize;
  std::size_t at = 0;
  for (auto& b : between_passes_) {
    if (!b) continue;
    if (at + n > state.fuel_estimates.size() ||
        !b->set_state(
            std::vector<double>(state.fuel_estimates.begin() + long(at), state.fuel_estimates.begin() + long(at + n))))
      throw InputError("the restart file's fuel estimates (/fuel_estimates) do not fit the case's fuels");
    at += n;
  }
  if (at != state.fuel_estimates.size())
    throw InputError("the restart file's fuel estimates (/fuel_estimates) do not fit the case's fuels");
}

std::vector<double> Scheduler::measured_quantities(std::size_t i, const Loads& loads) const {
  // A fuel estimated between its passes is measured by its loads: what a pass must confirm is the
  // estimate the structure moved under (its own quantities do not change between passes).
  if (between_passes_[i] || settings_.measure == ConvergenceMeasureKind::interface)
    return {loads.fx, loads.fy, loads.mz};
  return models_[i].model->convergence_quantities();
}

bool Scheduler::has_estimates() const {
  return std::any_of(between_passes_.begin(), between_passes_.end(), [](const auto& b) { return b.has_value(); });
}

Loads Scheduler::total_loads() const {
  Loads total;
  for (const auto& l : committed_.model_loads) total += l;
  return total;
}

int Scheduler::fuel_substeps(double dt) const {
  if (settings_.fuel_substeps) return static_cast<int>(*settings_.fuel_substeps);
  int n = 1;
  for (const auto& m : models_) {
    if (!m.subcycled()) continue;
    const double limit = settings_.fuel_dt_safety * m.model->stable_dt();
    if (std::isfinite(limit) && limit > 0) n = std::max(n, static_cast<int>(std::ceil(dt / limit - 1e-12)));
  }
  return n;
}

void Scheduler::check_time_step(double dt, const SourceLocation& where, const std::string& key) const {
  auto refuse = [&](const std::string& who, double limit, double used) {
    std::ostringstream s;
    s << who << " allows a time step of at most " << limit << " s at the initial state, but the case uses " << used
      << " s; reduce the time step";
    throw InputError(where, key, s.str());
  };
  if (dt > structure_->stable_dt()) refuse("structure plugin '" + structure_name_ + "'", structure_->stable_dt(), dt);
  const int substeps = fuel_substeps(dt);
  for (const auto& m : models_) {
    const double used = m.subcycled() ? dt / substeps : dt;
    if (used > m.model->stable_dt()) {
      if (m.subcycled())
        refuse(m.who() + " (with " + std::to_string(substeps) +
                   " substeps; raise [coupling] fuel_substeps or set it to \"auto\")",
               m.model->stable_dt(), used);
      refuse(m.who(), m.model->stable_dt(), used);
    }
  }
}

Motion Scheduler::predict(double dt) {
  if (settings_.predictor != Predictor::structure)
    return extrapolate_motion(committed_.motion, dt, settings_.predictor);
  // A trial of the structure like those of the iterations: the first iteration's advance replaces it.
  const Loads loads = extrapolate_loads(total_loads(), committed_.previous_loads);
  const auto start = std::chrono::steady_clock::now();
  const Motion guess = attributed_to("structure", [&] { return structure_->advance(committed_.t, dt, loads); });
  cost_.structure += seconds_since(start);
  if (!guess.finite())
    throw RunStopped("structure", "structure plugin '" + structure_name_ +
                                      "' gave a non-finite motion at t = " + std::to_string(committed_.t + dt) +
                                      " under the predicted loads " + describe(loads));
  return guess;
}

Motion Scheduler::trial(const Motion& guess, Iteration& iteration, StepInProgress& step) {
  const double t = step.t, dt = step.dt;
  const std::vector<bool>& passes = iteration.passes;
  std::vector<Loads>& loads = step.loads;
  Loads& total = iteration.total;
  advance_load_models(iteration.steps, loads, passes);
  bool fuel_passed = false;
  for (std::size_t i = 0; i < models_.size(); ++i) {
    auto& m = models_[i];
    if (!passes[i]) loads[i] = between_passes_[i]->loads(guess);
    if (!loads[i].finite())
      throw RunStopped(role_name(m.role), m.who() + " gave non-finite loads at t = " + std::to_string(t + dt) + " (" +
                                              describe(loads[i]) + ")");
    if (passes[i]) {
      fuel_passed = fuel_passed || m.subcycled();
      if (between_passes_[i]) between_passes_[i]->passed(guess, loads[i]);
    }
    total += loads[i];
    // The motion measure holds the step by the structure's answer against its guess alone: the
    // models' quantities are neither gathered nor compared.
    if (settings_.measure == ConvergenceMeasureKind::motion) continue;
    auto q = measured_quantities(i, loads[i]);
    iteration.quantity_changes.push_back({difference(q, step.previous_quantities[i], m.who()),
                                          difference(q, committed_.model_quantities[i], m.who()), bool(passes[i])});
    step.previous_quantities[i] = std::move(q);
  }
  if (fuel_passed) ++step.report.fuel_passes;
  const auto structure_start = std::chrono::steady_clock::now();
  const Motion answer = attributed_to("structure", [&] { return structure_->advance(t, dt, total); });
  cost_.structure += seconds_since(structure_start);
  if (!answer.finite())
    throw RunStopped("structure", "structure plugin '" + structure_name_ + "' gave a non-finite motion at t = " +
                                      std::to_string(t + dt) + " under loads " + describe(total));
  return answer;
}

void Scheduler::commit_step(double t_end, const Motion& result, const std::vector<Loads>& loads,
                            std::vector<std::vector<double>> quantities) {
  for (auto& m : models_) attributed_to(role_name(m.role), [&] { m.model->commit(); });
  attributed_to("structure", [&] { structure_->commit(); });
  committed_.step += 1;
  committed_.t = t_end;
  committed_.motion = result;
  committed_.previous_loads = total_loads();
  committed_.model_loads = loads;
  committed_.model_quantities = std::move(quantities);
  committed_.relaxation = relaxation_.carried();
  committed_.relaxation_columns = relaxation_.saved_columns();
  committed_.fuel_estimates.clear();
  for (const auto& b : between_passes_)
    if (b) {
      const auto v = b->state();
      committed_.fuel_estimates.insert(committed_.fuel_estimates.end(), v.begin(), v.end());
    }
}

StepReport Scheduler::step(double dt) {
  const auto step_start = std::chrono::steady_clock::now();
  StepInProgress in_progress{committed_.t, dt, std::vector<Loads>(models_.size()), committed_.model_quantities, {}};
  StepReport& report = in_progress.report;
  std::vector<Loads>& loads = in_progress.loads;
  std::vector<std::vector<double>>& previous_quantities = in_progress.previous_quantities;
  report.fuel_substeps = fuel_substeps(dt);
  const double t = committed_.t;
  const bool iterate = !models_.empty() && !structure_->prescribed();

  relaxation_.restart();
  convergence_.restart(committed_.motion);
  // Without iterations the load models see the end-of-step motion at once: a prescribed structure
  // knows it without loads; a structure alone needs no guess.
  Motion guess = iterate                    ? predict(dt)
                 : structure_->prescribed() ? structure_->advance(t, dt, Loads{})
                                            : committed_.motion;
  Motion result;

  // With fuel_in_iterations = "rigid_inertia" a fuel passes in the step's first iteration and then
  // only to confirm what the others converged on (fuel_between_passes.hpp); every other model, and
  // every model otherwise, passes in every iteration.
  bool confirming = false;
  // Once the iterations on the estimate reach their cap, the step is taken again from its first
  // guess with every model passing in every iteration (as fuel_in_iterations = "full" does): an
  // estimate that does not converge (violent slams) must not leave a step unconverged that the
  // passes would converge.
  bool every_pass = false;
  int cap = settings_.max_iterations;
  const Motion first_guess = guess;
  // A trial that a plugin refuses (its Unstable: a pitch out of the linear model's range, a
  // negative density) at a guess the iterations made is not the step's answer: an estimate
  // between passes or the columns kept from earlier steps led the iterations away from it (a
  // slam's loads jump between iterates). The step is then taken again once from its first guess,
  // with every fuel pass and without what earlier steps taught the relaxation; a second refusal,
  // or one at the first guess with every model passing, stops the run as before.
  std::string refused;    // the first refusal's message (report.after_refusal: the step was taken again)
  int attempt_start = 1;  // the iteration the current attempt at the step started with
  auto take_again = [&](int k) {
    every_pass = true;
    cap = k + settings_.max_iterations;
    attempt_start = k + 1;
    guess = first_guess;
    convergence_.restart(committed_.motion);
    previous_quantities = committed_.model_quantities;
  };
  for (std::size_t i = 0; i < models_.size(); ++i)
    if (between_passes_[i]) between_passes_[i]->start_step(committed_.motion, committed_.model_loads[i]);
  // The fuel's estimates as the step starts: a step taken again after a refusal drops the passes
  // of the refused attempt, whose wild guesses would weigh most in their fit.
  std::vector<std::optional<FuelBetweenPasses>> estimates_at_start;
  if (has_estimates()) estimates_at_start = between_passes_;
  for (int k = 1;; ++k) {
    const bool confirm = confirming;
    confirming = false;
    Iteration iteration;
    iteration.passes.resize(models_.size());
    bool all_passed = true;
    for (std::size_t i = 0; i < models_.size(); ++i) {
      iteration.passes[i] = every_pass || confirm || !between_passes_[i] || !between_passes_[i]->response_fitted() ||
                            (k == 1 && !between_passes_[i]->estimates_before_pass());
      all_passed = all_passed && iteration.passes[i];
      iteration.steps.push_back(
          Step{t, dt, committed_.motion, guess, models_[i].subcycled() ? report.fuel_substeps : 1});
    }
    try {
      result = trial(guess, iteration, in_progress);
    } catch (const RunStopped& e) {
      if (report.after_refusal)
        throw RunStopped(e.by(), std::string(e.what()) + " (in step " + std::to_string(committed_.step + 1) +
                                     " taken again after an earlier trial was refused: " + refused + ")");
      if (!iterate || (k == attempt_start && all_passed)) throw;
      refused = e.what();
      log_.warn("step " + std::to_string(committed_.step + 1) + " iteration " + std::to_string(k) + ": " + refused +
                "; the step again from its first guess with every fuel pass, without what earlier steps taught " +
                "the relaxation");
      ++steps_after_refusal_;
      report.after_refusal = true;
      relaxation_.discard_earlier_steps();
      if (!estimates_at_start.empty()) between_passes_ = estimates_at_start;
      for (auto& m : models_) m.model->discard_trials();
      take_again(k);
      continue;
    }
    report.iterations = k;
    if (!iterate) break;

    convergence_.record(guess, result, iteration.quantity_changes);
    report.residual = convergence_.residual();
    log_.debug("step " + std::to_string(committed_.step + 1) + " iteration " + std::to_string(k) +
               (all_passed ? "" : " (fuel estimated)") + ": residual " + std::to_string(report.residual) + " (" +
               convergence_.worst_group() + ")");
    // A step ends on an iteration in which every model passed, so that what is committed is the
    // plugins' own answer to the last guess: converging on the estimate calls for a pass at the
    // same guess; so does reaching the iteration cap on it.
    if (convergence_.converged() || k >= cap) {
      if (!all_passed) {
        confirming = true;
        continue;
      }
      if (convergence_.converged()) break;
      if (!every_pass && has_estimates()) {
        log_.debug("step " + std::to_string(committed_.step + 1) + ": the iterations on the fuel's estimate did not " +
                   "converge in " + std::to_string(k) + "; the step again with every fuel pass");
        ++steps_with_every_pass_;
        report.every_pass = true;
        // The step's secants are of the estimated problem, which misled the iterations: dropped.
        relaxation_.discard_step();
        take_again(k);
        continue;
      }
      report.converged = false;
      ++not_converged_;
      std::ostringstream s;
      s << "step " << committed_.step + 1 << " (t = " << t + dt << " s) did not converge in " << k
        << " iterations: residual " << report.residual << " (" << convergence_.worst_group() << "), tolerance "
        << settings_.tolerance;
      if (settings_.fail_on_max_iterations)
        throw RunStopped("coupling", s.str() + "; [coupling] on_max_iterations = \"error\"");
      log_.warn(s.str());
      break;
    }
    // A pass that did not confirm the estimate moved it: the iterations go on from here.
    if (confirm) relaxation_.forget_previous();
    guess = relaxation_.next(guess, result);
  }

  if (iterate) relaxation_.end_step();
  commit_step(t + dt, result, loads, std::move(previous_quantities));
  cost_.total += seconds_since(step_start);
  return report;
}

}  // namespace sloshwing

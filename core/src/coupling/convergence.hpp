#pragma once
// The convergence measure of the paper (Hall et al. 2015, section 4.1): a step has converged when
// the change of each interface quantity from one iteration to the next has fallen `tolerance`
// times below its change in the first iteration (1e-3: "three orders of magnitude"). Quantities
// are measured in groups of one kind each (displacement, rotation, their rates, and each load
// model's own quantities such as the SPH density), so that units never mix in one norm. A change
// below `absolute_tolerance` counts as converged, so that a step without motion ends at once.
//
// The paper's first iteration starts from the committed state, so its change is the quantity's
// change over the step. A predictor's first guess starts next to the answer instead, and the
// first iteration's change is then the predictor's error: the better the predictor, the tighter
// the measure, and a perfect one would ask for iterations down to the absolute floor. So by
// default (ToleranceScale::step) each group's tolerance is a fraction of its change over the step:
// the motion's from the committed motion to the first iteration's answer, a load model's from its
// committed quantities to its first own answer in the step. For a model that answers in every
// iteration that is its first iteration's change, as in the paper; for a fuel estimated between
// its passes (fuel_between_passes.hpp) it is its first pass's, the estimate's change standing in
// until then. ToleranceScale::first_iteration keeps the change in the first iteration.
#include "case/run_settings.hpp"

#include <sloshwing/motion.hpp>

#include <string>
#include <vector>

namespace sloshwing {

// One load model's quantities in an iteration.
struct QuantityChange {
  std::vector<double> since_previous;   // since the previous iteration (since the committed step in the first)
  std::vector<double> since_committed;  // since the committed step: the step's change so far
  bool own_answer = true;               // false: estimated between the model's passes
};

class ConvergenceMeasure {
 public:
  ConvergenceMeasure(double tolerance, double absolute_tolerance, ToleranceScale scale = ToleranceScale::step)
      : tolerance_(tolerance), absolute_(absolute_tolerance), scale_kind_(scale) {}

  // Names of the load models' quantities in the log, in order ("fuel fuel_sph quantities").
  void name_model_quantities(std::vector<std::string> names) { model_names_ = std::move(names); }
  // Start a new time step from the committed motion.
  void restart(const Motion& committed);
  // Record one iteration: the structure's answer `result` to the motion `guess`, and the changes
  // of the load models' own quantities (one per model).
  void record(const Motion& guess, const Motion& result, const std::vector<QuantityChange>& quantities);

  bool converged() const;
  // The largest change ratio (change / its scale) over the groups of the last iteration; groups
  // whose change is below the absolute tolerance count as 0.
  double residual() const;
  // The group that limits convergence, for the log.
  std::string worst_group() const;

 private:
  double tolerance_, absolute_;
  ToleranceScale scale_kind_;
  Motion committed_;
  // Per group: the scale of the tolerance, whether it is final (a model's own answer set it), and
  // the last iteration's change.
  std::vector<double> scale_, last_;
  std::vector<bool> scale_final_;
  std::vector<std::string> names_, model_names_;
};

}  // namespace sloshwing

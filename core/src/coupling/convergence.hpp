#pragma once
// The convergence measure of the paper (Hall et al. 2015, section 4.1): a step has converged when
// the change of each interface quantity from one iteration to the next has fallen `tolerance`
// times below its change in the first iteration (1e-3: "three orders of magnitude"). Quantities
// are measured in groups of one kind each (displacement, rotation, their rates, and each load
// model's own quantities such as the SPH density), so that units never mix in one norm. A change
// below `absolute_tolerance` counts as converged, so that a step without motion ends at once.
#include <sloshwing/motion.hpp>

#include <string>
#include <vector>

namespace sloshwing {

class ConvergenceMeasure {
 public:
  ConvergenceMeasure(double tolerance, double absolute_tolerance)
      : tolerance_(tolerance), absolute_(absolute_tolerance) {}

  // Names of the load models' quantities in the log, in order ("fuel fuel_sph quantities").
  void name_model_quantities(std::vector<std::string> names) { model_names_ = std::move(names); }
  // Start a new time step.
  void restart();
  // Record one iteration: the change of the structural motion (result - guess) and the changes of
  // the load models' own quantities since the previous iteration (one vector per model).
  void record(const Motion& guess, const Motion& result, const std::vector<std::vector<double>>& quantity_changes);

  bool converged() const;
  // The largest change ratio (change / first change) over the groups of the last iteration; groups
  // whose change is below the absolute tolerance count as 0.
  double residual() const;
  // The group that limits convergence, for the log.
  std::string worst_group() const;

 private:
  double tolerance_, absolute_;
  std::vector<double> first_, last_;
  std::vector<std::string> names_, model_names_;
};

}  // namespace sloshwing

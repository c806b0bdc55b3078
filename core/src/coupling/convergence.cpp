#include "coupling/convergence.hpp"

#include "coupling/motion_groups.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing {
namespace {
double norm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}
}  // namespace

void ConvergenceMeasure::restart() {
  first_.clear();
  last_.clear();
}

void ConvergenceMeasure::record(const Motion& g, const Motion& r,
                                const std::vector<std::vector<double>>& quantity_changes) {
  std::array<double, Motion::size> change{};
  const auto a = r.as_array(), b = g.as_array();
  for (int i = 0; i < Motion::size; ++i) change[i] = a[i] - b[i];
  const auto groups = motion_group_norms(change);
  std::vector<double> changes(groups.begin(), groups.begin() + converged_motion_groups);
  names_.assign(motion_group_names.begin(), motion_group_names.begin() + converged_motion_groups);
  for (std::size_t i = 0; i < quantity_changes.size(); ++i) {
    changes.push_back(norm(quantity_changes[i]));
    names_.push_back(i < model_names_.size() ? model_names_[i] : "load model " + std::to_string(i + 1) + " quantities");
  }
  if (first_.empty()) first_ = changes;
  last_ = changes;
}

bool ConvergenceMeasure::converged() const {
  if (last_.empty()) return false;
  for (std::size_t i = 0; i < last_.size(); ++i)
    if (last_[i] > absolute_ && last_[i] > tolerance_ * first_[i]) return false;
  // A first iteration converges only through the absolute floor: its ratio is 1 by definition.
  return true;
}

double ConvergenceMeasure::residual() const {
  double worst = 0;
  for (std::size_t i = 0; i < last_.size(); ++i) {
    if (last_[i] <= absolute_) continue;
    worst = std::max(worst, first_[i] > 0 ? last_[i] / first_[i] : INFINITY);
  }
  return worst;
}

std::string ConvergenceMeasure::worst_group() const {
  double worst = -1;
  std::string name;
  for (std::size_t i = 0; i < last_.size(); ++i) {
    const double ratio = last_[i] <= absolute_ ? 0 : (first_[i] > 0 ? last_[i] / first_[i] : INFINITY);
    if (ratio > worst) {
      worst = ratio;
      name = names_[i];
    }
  }
  return name;
}

}  // namespace sloshwing

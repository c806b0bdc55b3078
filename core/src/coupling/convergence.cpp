#include "coupling/convergence.hpp"

#include "coupling/motion_groups.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sloshwing {
namespace {
double norm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

std::vector<double> motion_changes(const Motion& from, const Motion& to) {
  std::array<double, Motion::size> change{};
  const auto a = to.as_array(), b = from.as_array();
  for (int i = 0; i < Motion::size; ++i) change[i] = a[i] - b[i];
  const auto groups = motion_group_norms(change);
  return std::vector<double>(groups.begin(), groups.begin() + converged_motion_groups);
}
}  // namespace

void ConvergenceMeasure::restart(const Motion& committed) {
  committed_ = committed;
  scale_.clear();
  last_.clear();
  scale_final_.clear();
}

void ConvergenceMeasure::record(const Motion& g, const Motion& r, const std::vector<QuantityChange>& quantities) {
  const bool by_step = scale_kind_ == ToleranceScale::step;
  std::vector<double> changes = motion_changes(g, r);
  std::vector<double> steps = by_step ? motion_changes(committed_, r) : changes;
  std::vector<bool> final(changes.size(), true);
  names_.assign(motion_group_names.begin(), motion_group_names.begin() + converged_motion_groups);
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    changes.push_back(norm(quantities[i].since_previous));
    steps.push_back(by_step ? norm(quantities[i].since_committed) : changes.back());
    final.push_back(!by_step || quantities[i].own_answer);
    names_.push_back(i < model_names_.size() ? model_names_[i] : "load model " + std::to_string(i + 1) + " quantities");
  }
  if (scale_.empty()) {
    scale_ = steps;
    scale_final_ = final;
  } else {
    if (steps.size() != scale_.size())
      throw std::logic_error("ConvergenceMeasure::record: " + std::to_string(quantities.size()) +
                             " load models' quantities in an iteration after a first with " +
                             std::to_string(scale_.size() - converged_motion_groups));
    for (std::size_t i = 0; i < scale_.size(); ++i)
      if (!scale_final_[i] && final[i]) {
        scale_[i] = steps[i];
        scale_final_[i] = true;
      }
  }
  last_ = changes;
}

bool ConvergenceMeasure::converged() const {
  if (last_.empty()) return false;
  for (std::size_t i = 0; i < last_.size(); ++i)
    if (last_[i] > absolute_ && last_[i] > tolerance_ * scale_[i]) return false;
  // A first iteration with load models measured converges only through the absolute floor: their
  // change in it is their change over the step. Without them (the motion measure) it converges
  // when the first guess was already within the tolerance of the structure's answer.
  return true;
}

double ConvergenceMeasure::residual() const {
  double worst = 0;
  for (std::size_t i = 0; i < last_.size(); ++i) {
    if (last_[i] <= absolute_) continue;
    worst = std::max(worst, scale_[i] > 0 ? last_[i] / scale_[i] : INFINITY);
  }
  return worst;
}

std::string ConvergenceMeasure::worst_group() const {
  double worst = -1;
  std::string name;
  for (std::size_t i = 0; i < last_.size(); ++i) {
    const double ratio = last_[i] <= absolute_ ? 0 : (scale_[i] > 0 ? last_[i] / scale_[i] : INFINITY);
    if (ratio > worst) {
      worst = ratio;
      name = names_[i];
    }
  }
  return name;
}

}  // namespace sloshwing

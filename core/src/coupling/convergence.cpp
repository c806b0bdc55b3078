#include "coupling/convergence.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing {
namespace {
double norm(std::initializer_list<double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}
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
  std::vector<double> changes{norm({r.x - g.x, r.y - g.y}), std::abs(r.theta - g.theta),
                              norm({r.vx - g.vx, r.vy - g.vy}), std::abs(r.omega - g.omega)};
  names_ = {"displacement", "rotation", "velocity", "angular velocity"};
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
    if (ratio > worst) { worst = ratio; name = names_[i]; }
  }
  return name;
}

}  // namespace sloshwing

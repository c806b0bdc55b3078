#include "coupling/relaxation.hpp"

#include "coupling/motion_groups.hpp"

#include <sloshwing/errors.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace sloshwing {
namespace {

double dot(const Relaxation::Vector& a, const Relaxation::Vector& b) {
  double s = 0;
  for (int i = 0; i < Motion::size; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

void Relaxation::restart() {
  have_previous_ = false;
  omega_ = carry_over_ && kind_ == RelaxationKind::aitken && carried_ > 0 ? carried_ : factor_;
  columns_this_step_ = 0;
  // Columns of earlier steps beyond those kept are dropped.
  while (static_cast<int>(columns_per_step_.size()) > reuse_steps_) {
    for (int k = 0; k < columns_per_step_.back(); ++k) {
      v_.pop_back();
      w_.pop_back();
    }
    columns_per_step_.pop_back();
  }
}

Relaxation::Vector Relaxation::scaled(const Vector& v) const {
  Vector s;
  for (int i = 0; i < Motion::size; ++i) s[i] = v[i] * scale_[i];
  return s;
}

Motion Relaxation::next(const Motion& guess, const Motion& result) {
  if (kind_ == RelaxationKind::none) return result;
  const Vector g = guess.as_array(), r = result.as_array();
  Vector residual{};
  for (int i = 0; i < Motion::size; ++i) residual[i] = r[i] - g[i];
  if (!have_previous_) {
    // The step's first residual fixes each group's scale.
    const auto norms = motion_group_norms(residual);
    for (int i = 0; i < Motion::size; ++i) {
      const double n = norms[motion_group_of[i]];
      scale_[i] = scaled_ && n > 0 && std::isfinite(1 / n) ? 1 / n : 1.0;
    }
  }
  Vector out = g;
  if (kind_ == RelaxationKind::iqn_ils) {
    out = quasi_newton(g, r, residual);
  } else {
    if (kind_ == RelaxationKind::aitken) update_aitken_factor(residual);
    for (int i = 0; i < Motion::size; ++i) out[i] += omega_ * residual[i];
  }
  previous_residual_ = residual;
  previous_result_ = r;
  have_previous_ = true;
  return Motion::from_array(out);
}

void Relaxation::update_aitken_factor(const Vector& residual) {
  if (have_previous_) {
    // omega_k = -omega_{k-1} * r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2, on scaled residuals.
    const Vector now = scaled(residual), before = scaled(previous_residual_);
    Vector d;
    for (int i = 0; i < Motion::size; ++i) d[i] = now[i] - before[i];
    const double numerator = dot(before, d), denominator = dot(d, d);
    if (denominator > 0 && std::isfinite(numerator / denominator)) omega_ = -omega_ * numerator / denominator;
  }
}

Relaxation::Vector Relaxation::quasi_newton(const Vector& guess, const Vector& result, const Vector& residual) {
  if (have_previous_) {
    Vector dv, dw;
    for (int i = 0; i < Motion::size; ++i) {
      dv[i] = residual[i] - previous_residual_[i];
      dw[i] = result[i] - previous_result_[i];
    }
    v_.push_front(dv);
    w_.push_front(dw);
    ++columns_this_step_;
  }
  if (v_.empty()) {  // nothing learnt yet: a constant relaxation step
    Vector out = guess;
    for (int i = 0; i < Motion::size; ++i) out[i] += factor_ * residual[i];
    return out;
  }
  // Least squares V c = -r by a column-pivoted QR, which also drops columns that add nothing new
  // (linearly dependent on newer ones): the next guess is the result plus W c.
  const int n = static_cast<int>(std::min<std::size_t>(v_.size(), Motion::size));
  Eigen::Matrix<double, Motion::size, Eigen::Dynamic> V(Motion::size, n), W(Motion::size, n);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < Motion::size; ++i) {
      V(i, k) = v_[k][i] * scale_[i];  // this step's scales, for the columns of earlier steps too
      W(i, k) = w_[k][i];
    }
  Eigen::Matrix<double, Motion::size, 1> r;
  const Vector now = scaled(residual);
  for (int i = 0; i < Motion::size; ++i) r(i) = -now[i];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
  qr.setThreshold(1e-10);
  const Eigen::VectorXd c = qr.solve(r);
  const Eigen::VectorXd step = W * c;
  Vector out = result;
  for (int i = 0; i < Motion::size; ++i) out[i] += std::isfinite(step(i)) ? step(i) : 0.0;
  return out;
}

std::vector<double> Relaxation::saved_columns() const {
  if (columns_per_step_.empty()) return {};
  std::vector<double> flat{double(columns_per_step_.size())};
  for (int n : columns_per_step_) flat.push_back(n);
  for (std::size_t k = 0; k < v_.size(); ++k) {
    flat.insert(flat.end(), v_[k].begin(), v_[k].end());
    flat.insert(flat.end(), w_[k].begin(), w_[k].end());
  }
  return flat;
}

void Relaxation::load_columns(const std::vector<double>& flat) {
  v_.clear();
  w_.clear();
  columns_per_step_.clear();
  columns_this_step_ = 0;
  if (flat.empty()) return;
  auto malformed = [] { throw InputError("the restart file's IQN-ILS columns (/relaxation_columns) are malformed"); };
  const auto steps = static_cast<std::size_t>(flat[0]);
  if (!(flat[0] >= 1) || flat.size() < 1 + steps) malformed();
  std::size_t columns = 0;
  for (std::size_t i = 0; i < steps; ++i) {
    const int n = static_cast<int>(flat[1 + i]);
    if (n < 1) malformed();
    columns_per_step_.push_back(n);
    columns += std::size_t(n);
  }
  if (flat.size() != 1 + steps + columns * 2 * Motion::size) malformed();
  std::size_t at = 1 + steps;
  for (std::size_t k = 0; k < columns; ++k) {
    Vector v, w;
    for (auto& x : v) x = flat[at++];
    for (auto& x : w) x = flat[at++];
    v_.push_back(v);
    w_.push_back(w);
  }
}

void Relaxation::end_step() {
  if (kind_ == RelaxationKind::iqn_ils) {
    if (reuse_steps_ > 0 && columns_this_step_ > 0) columns_per_step_.push_front(columns_this_step_);
    else {
      for (int k = 0; k < columns_this_step_; ++k) {
        v_.pop_front();
        w_.pop_front();
      }
    }
    columns_this_step_ = 0;
    return;
  }
  // Only a factor that Aitken's rule produced this step carries over; a non-positive or
  // non-finite one (a step that oscillated) restarts from the case's.
  if (kind_ != RelaxationKind::aitken || !carry_over_ || !have_previous_) return;
  carried_ = std::isfinite(omega_) && omega_ > 0 ? std::min(omega_, 1.0) : 0.0;
}

}  // namespace sloshwing

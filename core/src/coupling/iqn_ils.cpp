#include "coupling/iqn_ils.hpp"

#include <sloshwing/errors.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace sloshwing {

void IqnIls::restart() {
  have_previous_ = false;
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

MotionVector IqnIls::next(const MotionVector& guess, const MotionVector& result, const MotionVector& residual,
                          const MotionVector& scale, bool) {
  if (have_previous_) {
    MotionVector dv, dw;
    for (int i = 0; i < Motion::size; ++i) {
      dv[i] = residual[i] - previous_residual_[i];
      dw[i] = result[i] - previous_result_[i];
    }
    v_.push_front(dv);
    w_.push_front(dw);
    ++columns_this_step_;
  }
  previous_residual_ = residual;
  previous_result_ = result;
  have_previous_ = true;
  if (v_.empty()) {  // nothing learnt yet: a constant relaxation step
    MotionVector out = guess;
    for (int i = 0; i < Motion::size; ++i) out[i] += factor_ * residual[i];
    return out;
  }
  // Least squares V c = -r by a column-pivoted QR, which also drops columns that add nothing new
  // (linearly dependent on newer ones): the next guess is the result plus W c.
  const int n = static_cast<int>(std::min<std::size_t>(v_.size(), Motion::size));
  Eigen::Matrix<double, Motion::size, Eigen::Dynamic> V(Motion::size, n), W(Motion::size, n);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < Motion::size; ++i) {
      V(i, k) = v_[k][i] * scale[i];  // this step's scales, for the columns of earlier steps too
      W(i, k) = w_[k][i];
    }
  Eigen::Matrix<double, Motion::size, 1> r;
  const MotionVector now = scaled(residual, scale);
  for (int i = 0; i < Motion::size; ++i) r(i) = -now[i];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
  qr.setThreshold(1e-10);
  const Eigen::VectorXd c = qr.solve(r);
  const Eigen::VectorXd step = W * c;
  MotionVector out = result;
  for (int i = 0; i < Motion::size; ++i) out[i] += std::isfinite(step(i)) ? step(i) : 0.0;
  return out;
}

void IqnIls::discard_step() {
  for (int k = 0; k < columns_this_step_; ++k) {
    v_.pop_front();
    w_.pop_front();
  }
  restart();
}

void IqnIls::discard_earlier_steps() {
  v_.clear();
  w_.clear();
  columns_per_step_.clear();
  restart();
}

void IqnIls::end_step() {
  if (reuse_steps_ > 0 && columns_this_step_ > 0) {
    columns_per_step_.push_front(columns_this_step_);
  } else {
    for (int k = 0; k < columns_this_step_; ++k) {
      v_.pop_front();
      w_.pop_front();
    }
  }
  columns_this_step_ = 0;
}

std::vector<double> IqnIls::carried_columns() const {
  if (columns_per_step_.empty()) return {};
  std::vector<double> flat{double(columns_per_step_.size())};
  for (int n : columns_per_step_) flat.push_back(n);
  for (std::size_t k = 0; k < v_.size(); ++k) {
    flat.insert(flat.end(), v_[k].begin(), v_[k].end());
    flat.insert(flat.end(), w_[k].begin(), w_[k].end());
  }
  return flat;
}

void IqnIls::set_carried_columns(const std::vector<double>& flat) {
  v_.clear();
  w_.clear();
  columns_per_step_.clear();
  columns_this_step_ = 0;
  if (flat.empty()) return;
  auto malformed = [] { throw InputError("the restart file's IQN-ILS columns (/relaxation_columns) are malformed"); };
  // A count is a whole number from 1 to what the vector can hold, checked before it is cast.
  auto count = [&](double v) {
    if (!(v >= 1 && v <= double(flat.size())) || v != std::floor(v)) malformed();
    return static_cast<std::size_t>(v);
  };
  const std::size_t steps = count(flat[0]);
  if (flat.size() < 1 + steps) malformed();
  std::size_t columns = 0;
  for (std::size_t i = 0; i < steps; ++i) {
    const int n = static_cast<int>(count(flat[1 + i]));
    columns_per_step_.push_back(n);
    columns += std::size_t(n);
  }
  if (flat.size() != 1 + steps + columns * 2 * Motion::size) malformed();
  std::size_t at = 1 + steps;
  for (std::size_t k = 0; k < columns; ++k) {
    MotionVector v, w;
    for (auto& x : v) x = flat[at++];
    for (auto& x : w) x = flat[at++];
    v_.push_back(v);
    w_.push_back(w);
  }
}

}  // namespace sloshwing

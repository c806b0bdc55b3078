#pragma once
// The Wendland (1995) quintic kernel in two dimensions, the paper's Eq. 14:
//   W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1),  q = r / h,  zero for q >= 2 (support 2h).
// Its gradient with respect to x_i is  grad_i W_ij = x_ij F(r),  x_ij = x_i - x_j, with
//   F(r) = (dW/dr) / r = -5 * 7 / (4 pi h^2) (1 - q/2)^3 / h^2,
// which has no 1/r singularity, so pair loops never divide by the distance.
#include <cmath>
#include <numbers>

namespace sloshwing::fuel_sph {

class WendlandKernel {
 public:
  WendlandKernel() = default;
  explicit WendlandKernel(double h)
      : h_(h), inv_h_(1.0 / h), alpha_(7.0 / (4.0 * std::numbers::pi * h * h)), support_sq_(4.0 * h * h) {}

  double h() const { return h_; }
  double inverse_h() const { return inv_h_; }
  // The constants of value() and gradient_factor() for loops that inline them:
  // W = normalisation() s^4 (2q + 1) and F = gradient_constant() s^3 with s = 1 - q/2.
  double normalisation() const { return alpha_; }
  double gradient_constant() const { return -5.0 * alpha_ * inv_h_ * inv_h_; }
  double support() const { return 2.0 * h_; }
  // Pairs with r^2 below this interact.
  double support_squared() const { return support_sq_; }

  double value(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q, s2 = s * s;
    return alpha_ * s2 * s2 * (2.0 * q + 1.0);
  }
  // F(r): grad_i W_ij = (x_i - x_j) * F(|x_i - x_j|). Negative inside the support.
  double gradient_factor(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * alpha_ * s * s * s * inv_h_ * inv_h_;
  }

 private:
  double h_ = 1, inv_h_ = 1, alpha_ = 0, support_sq_ = 4;
};

}  // namespace sloshwing::fuel_sph

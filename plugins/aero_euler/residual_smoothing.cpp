#include "residual_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing::aero_euler {
namespace {

constexpr int smoothing_block = 16;  // columns swept together along j, for contiguous memory access

double coefficient(double n, double psi, double ratio_other) {
  const double a = n / (1 + psi * ratio_other);
  return std::max(0.0, 0.25 * (a * a - 1));
}

}  // namespace

ResidualSmoother::ResidualSmoother(int ni, int nj, SmoothingCoefficients k) : ni_(ni), nj_(nj), k_(k) {
  const std::size_t n = static_cast<std::size_t>(ni) * nj;
  for (auto* v : {&eps_i_, &eps_j_, &cp_i_, &inv_i_, &z_i_, &cp_j_, &inv_j_}) v->assign(n, 0.0);
  denominator_i_.assign(nj, 1.0);
}

void ResidualSmoother::set_coefficients(const std::vector<double>& lambda_i, const std::vector<double>& lambda_j) {
#pragma omp parallel
  set_coefficients_in_team(lambda_i, lambda_j);
}

void ResidualSmoother::set_coefficients_in_team(const std::vector<double>& lambda_i,
                                                const std::vector<double>& lambda_j) {
  if (!active()) return;
  const std::size_t n = eps_i_.size();
#pragma omp for schedule(static)
  for (std::size_t c = 0; c < n; ++c) {
    eps_i_[c] = coefficient(k_.cfl_ratio, k_.psi, lambda_j[c] / lambda_i[c]);
    eps_j_[c] = coefficient(k_.cfl_ratio, k_.psi, lambda_i[c] / lambda_j[c]);
  }
  // The two factorisations write different arrays: one barrier after both.
  factor_i();
  factor_j();
#pragma omp barrier
}

void ResidualSmoother::smooth(std::vector<Conserved>& R) {
#pragma omp parallel
  smooth_in_team(R);
}

void ResidualSmoother::smooth_in_team(std::vector<Conserved>& R) {
  if (!active()) return;
  smooth_i(R);
  smooth_j(R);
}

// Cyclic system of row j, corners -e[0] (top right) and -e[n-1] (bottom left): A y = r is solved as
// A' y = r with A' = A - u v^T, u = (gamma, 0 .. 0, -e[n-1]), v = (1, 0 .. 0, -e[0] / gamma), plus
// the Sherman-Morrison correction along z = A'^-1 u.
void ResidualSmoother::factor_i() {
  const int n = ni_;
#pragma omp for schedule(static) nowait
  for (int j = 0; j < nj_; ++j) {
    const std::size_t base = static_cast<std::size_t>(n) * j;
    const double* e = eps_i_.data() + base;
    double *cp = cp_i_.data() + base, *inv = inv_i_.data() + base, *z = z_i_.data() + base;
    const double gamma = -(1 + 2 * e[0]), top = -e[0], bottom = -e[n - 1];
    for (int i = 0; i < n; ++i) {
      double b = 1 + 2 * e[i];
      if (i == 0) b -= gamma;
      if (i == n - 1) b -= bottom * top / gamma;
      const double den = i == 0 ? b : b + e[i] * cp[i - 1];  // b - a cp, a = -e
      inv[i] = 1 / den;
      cp[i] = -e[i] * inv[i];
    }
    for (int i = 0; i < n; ++i) {
      const double u = i == 0 ? gamma : i == n - 1 ? bottom : 0.0;
      z[i] = (u + (i > 0 ? e[i] * z[i - 1] : 0.0)) * inv[i];
    }
    for (int i = n - 2; i >= 0; --i) z[i] -= cp[i] * z[i + 1];
    denominator_i_[j] = 1 + z[0] + top * z[n - 1] / gamma;
  }
}

void ResidualSmoother::factor_j() {
  const std::size_t ni = static_cast<std::size_t>(ni_);
  // Columns swept together, as in smooth_j: one column at a time strides through memory.
#pragma omp for schedule(static) nowait
  for (int i0 = 0; i0 < ni_; i0 += smoothing_block) {
    const int i1 = std::min(ni_, i0 + smoothing_block);
    for (int j = 0; j < nj_; ++j)
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = i + ni * j;
        const double e = eps_j_[c];
        const double b = (j == 0 || j == nj_ - 1) ? 1 + e : 1 + 2 * e;  // zero-gradient ends
        const double den = j == 0 ? b : b + e * cp_j_[c - ni];
        inv_j_[c] = 1 / den;
        cp_j_[c] = -e * inv_j_[c];
      }
  }
}

void ResidualSmoother::smooth_i(std::vector<Conserved>& R) {
  const int n = ni_;
#pragma omp for schedule(static)
  for (int j = 0; j < nj_; ++j) {
    const std::size_t base = static_cast<std::size_t>(n) * j;
    Conserved* r = R.data() + base;
    const double *e = eps_i_.data() + base, *cp = cp_i_.data() + base, *inv = inv_i_.data() + base;
    const double* z = z_i_.data() + base;
    for (int k = 0; k < 4; ++k) r[0][k] *= inv[0];
    for (int i = 1; i < n; ++i)
      for (int k = 0; k < 4; ++k) r[i][k] = (r[i][k] + e[i] * r[i - 1][k]) * inv[i];
    for (int i = n - 2; i >= 0; --i)
      for (int k = 0; k < 4; ++k) r[i][k] -= cp[i] * r[i + 1][k];
    const double top_over_gamma = e[0] / (1 + 2 * e[0]);  // top / gamma
    Conserved f;
    for (int k = 0; k < 4; ++k) f[k] = (r[0][k] + top_over_gamma * r[n - 1][k]) / denominator_i_[j];
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 4; ++k) r[i][k] -= f[k] * z[i];
  }
}

void ResidualSmoother::smooth_j(std::vector<Conserved>& R) {
  const std::size_t ni = static_cast<std::size_t>(ni_);
#pragma omp for schedule(static)
  for (int i0 = 0; i0 < ni_; i0 += smoothing_block) {
    const int i1 = std::min(ni_, i0 + smoothing_block);
    for (int i = i0; i < i1; ++i)
      for (int k = 0; k < 4; ++k) R[i][k] *= inv_j_[i];
    for (int j = 1; j < nj_; ++j)
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = i + ni * j;
        const double e = eps_j_[c];
        for (int k = 0; k < 4; ++k) R[c][k] = (R[c][k] + e * R[c - ni][k]) * inv_j_[c];
      }
    for (int j = nj_ - 2; j >= 0; --j)
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = i + ni * j;
        for (int k = 0; k < 4; ++k) R[c][k] -= cp_j_[c] * R[c + ni][k];
      }
  }
}

}  // namespace sloshwing::aero_euler

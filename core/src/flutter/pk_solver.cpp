#include "flutter/pk_solver.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sloshwing::flutter {
namespace {

using Roots = std::array<std::complex<double>, 2 * mode_count>;

// The roots of M p^2 + C p + K_eff = 0 as eigenvalues of the first-order form in (q, q').
Roots quadratic_roots(const Eigen::Matrix2d& mass, const Eigen::Matrix2d& damping,
                      const Eigen::Matrix2cd& effective_stiffness) {
  const Eigen::Matrix2d mass_inverse = mass.inverse();
  Eigen::Matrix4cd state = Eigen::Matrix4cd::Zero();
  state.topRightCorner<2, 2>() = Eigen::Matrix2cd::Identity();
  state.bottomLeftCorner<2, 2>() = -mass_inverse.cast<std::complex<double>>() * effective_stiffness;
  state.bottomRightCorner<2, 2>() = (-mass_inverse * damping).cast<std::complex<double>>();
  const Eigen::ComplexEigenSolver<Eigen::Matrix4cd> solver(state, false);
  Roots roots;
  for (int i = 0; i < 2 * mode_count; ++i) roots[i] = solver.eigenvalues()(i);
  return roots;
}

// Roots come in conjugate pairs only approximately (Q(k) is complex), and a real root carries
// round-off in its imaginary part: "upper half-plane" allows for that.
bool in_upper_half_plane(std::complex<double> p) { return p.imag() >= -1e-9 * (1.0 + std::abs(p)); }

std::complex<double> nearest_upper_root(const Roots& roots, std::complex<double> target) {
  std::complex<double> best = roots[0];
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& r : roots)
    if (in_upper_half_plane(r) && std::abs(r - target) < best_distance) {
      best = r;
      best_distance = std::abs(r - target);
    }
  return best;
}

constexpr int max_iterations = 200;
constexpr double root_tolerance = 1e-12;  // relative change of p between iterations

}  // namespace

Roots aeroelastic_roots(const TypicalSection& section, const AeroOptions& aero, double speed_index, double k) {
  const StructuralMatrices s = structural_matrices(section);
  const Eigen::Matrix2cd effective =
      s.stiffness.cast<std::complex<double>>() - aerodynamic_stiffness(section, aero, speed_index, k);
  return quadratic_roots(s.mass, s.damping, effective);
}

Eigen::Matrix2cd flutter_matrix(const TypicalSection& section, const AeroOptions& aero, double speed_index, double k,
                                std::complex<double> p) {
  const StructuralMatrices s = structural_matrices(section);
  const Eigen::Matrix2cd structure = (p * p) * s.mass.cast<std::complex<double>>() +
                                     p * s.damping.cast<std::complex<double>>() +
                                     s.stiffness.cast<std::complex<double>>();
  return structure - aerodynamic_stiffness(section, aero, speed_index, k);
}

ModeRoots wind_off_modes(const TypicalSection& section) {
  const StructuralMatrices s = structural_matrices(section);
  if (s.damping.isZero()) {
    // Undamped, the roots are +-i w exactly; the symmetric solver gives them without the round-off
    // real parts of the general one, so that the sweep starts at zero damping, not at +-1e-17.
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(s.stiffness, s.mass);
    const Eigen::Vector2d w_sq = modes.eigenvalues().cwiseMax(0.0);  // ascending
    return ModeRoots{ModeRoot{{0.0, std::sqrt(w_sq(0))}}, ModeRoot{{0.0, std::sqrt(w_sq(1))}}};
  }
  Roots roots = quadratic_roots(s.mass, s.damping, s.stiffness.cast<std::complex<double>>());
  // The upper root of each pair (both roots of an overdamped mode are real), lowest frequency first.
  std::sort(roots.begin(), roots.end(), [](auto x, auto y) { return x.imag() > y.imag(); });
  ModeRoots modes{ModeRoot{roots[1]}, ModeRoot{roots[0]}};
  return modes;
}

ModeRoot converge_mode(const TypicalSection& section, const AeroOptions& aero, double speed_index,
                       std::complex<double> guess) {
  if (!(speed_index > 0)) throw std::invalid_argument("converge_mode needs a speed index > 0");
  ModeRoot root{guess, false};
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const double k = std::max(root.p.imag(), 0.0) / speed_index;
    const std::complex<double> next = nearest_upper_root(aeroelastic_roots(section, aero, speed_index, k), root.p);
    const bool settled = std::abs(next - root.p) <= root_tolerance * (1.0 + std::abs(next));
    root.p = next;
    if (settled) {
      root.converged = true;
      break;
    }
  }
  return root;
}

PkResult solve_pk(const TypicalSection& section, const AeroOptions& aero, const std::vector<double>& speeds) {
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!std::isfinite(speeds[i]) || speeds[i] < 0)
      throw std::invalid_argument("speed indices must be finite and >= 0");
    if (i > 0 && !(speeds[i] > speeds[i - 1])) throw std::invalid_argument("speed indices must be ascending");
  }
  PkResult result;
  result.speeds = speeds;
  const ModeRoots wind_off = wind_off_modes(section);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double v = speeds[i];
    if (v == 0) {
      result.roots.push_back(wind_off);
      continue;
    }
    ModeRoots here;
    for (int m = 0; m < mode_count; ++m) {
      std::complex<double> guess = i == 0 ? wind_off[m].p : result.roots[i - 1][m].p;
      // Along a branch the root moves smoothly with V, so extrapolating the last two (airborne)
      // speeds starts each mode closer to its own root than to its neighbour's.
      if (i >= 2 && speeds[i - 2] > 0) {
        const double v1 = speeds[i - 1], v0 = speeds[i - 2];
        const auto p1 = result.roots[i - 1][m].p, p0 = result.roots[i - 2][m].p;
        guess = p1 + (p1 - p0) * ((v - v1) / (v1 - v0));
      }
      here[m] = converge_mode(section, aero, v, guess);
    }
    result.roots.push_back(here);
  }
  return result;
}

std::vector<double> speed_range(double v_min, double v_max, int points) {
  if (points < 2 || !(v_max > v_min)) throw std::invalid_argument("speed_range needs points >= 2 and v_max > v_min");
  std::vector<double> speeds(points);
  for (int i = 0; i < points; ++i) speeds[i] = v_min + (v_max - v_min) * i / (points - 1);
  speeds.back() = v_max;
  return speeds;
}

}  // namespace sloshwing::flutter

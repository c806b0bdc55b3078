#pragma once
// The motion's components in groups of one kind, so that no norm mixes units: x y | theta | vx vy
// | omega | ax ay | alpha. The convergence measure compares the first four (the paper's pose and
// velocity); the relaxation scales its residuals by all six.
#include <sloshwing/motion.hpp>

#include <array>
#include <cmath>

namespace sloshwing {

inline constexpr int motion_group_count = 6;
inline constexpr std::array<int, Motion::size> motion_group_of{0, 0, 1, 2, 2, 3, 4, 4, 5};
inline constexpr std::array<const char*, motion_group_count> motion_group_names{
    "displacement", "rotation", "velocity", "angular velocity", "acceleration", "angular acceleration"};
// The groups the convergence measure compares: displacement, rotation and their rates.
inline constexpr int converged_motion_groups = 4;

// The Euclidean norm of each group of a vector of motion components, summed in component order.
inline std::array<double, motion_group_count> motion_group_norms(const std::array<double, Motion::size>& v) {
  std::array<double, motion_group_count> squares{};
  for (int i = 0; i < Motion::size; ++i) squares[motion_group_of[i]] += v[i] * v[i];
  for (double& s : squares) s = std::sqrt(s);
  return squares;
}

}  // namespace sloshwing

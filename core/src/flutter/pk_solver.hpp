#pragma once
// The p-k method (Hassig, J. Aircraft 8(11), 1971) for the typical section of typical_section.hpp
// with Theodorsen's loads of aerodynamic_matrix.hpp.
//
// Motion ~ exp(p tau), tau = w_a t. For a root p, Im p = w / w_a is the frequency ratio and
// k = w b / U = Im p / V the reduced frequency, V = U / (b w_a). At each speed index V, and for each
// mode, the aerodynamic matrix is evaluated at a trial k, the roots of
//
//   det[p^2 M + p C + f_s K - f_s V^2 / (mu pi) Q(k)] = 0
//
// are found, the one nearest the mode's previous root is taken, and k is set to its Im p / V until
// it no longer changes. Q(k) is the true load only for undamped harmonic motion, so a root's damping
// is an estimate away from zero damping but exact where it crosses zero: the flutter speed is that
// of the aerodynamic model itself (the k method finds the same point).
//
// V = 0 is the structure alone, without air. As V -> 0+ the roots tend instead to those of the
// structure carrying the air's apparent mass (f_s/mu)[1 -a; -a 1/8 + a^2] (for Isogai's case A,
// mu = 60, 0.5 to 0.9% lower in frequency), so a sweep from V = 0 shows that step at its first point.
#include "flutter/aerodynamic_matrix.hpp"
#include "flutter/typical_section.hpp"

#include <array>
#include <complex>
#include <vector>

namespace sloshwing::flutter {

inline constexpr int mode_count = 2;

struct ModeRoot {
  std::complex<double> p;  // per unit tau = w_a t
  bool converged = true;   // the k iteration met its tolerance

  double frequency_ratio() const { return p.imag(); }  // w / w_a
  // zeta = -Re p / |p|, positive while the mode decays (the damping ratio, not the k method's g).
  double damping_ratio() const { return std::abs(p) > 0 ? 0.0 - p.real() / std::abs(p) : 0.0; }  // never -0
  double reduced_frequency(double speed_index) const { return p.imag() / speed_index; }
};

using ModeRoots = std::array<ModeRoot, mode_count>;

struct PkResult {
  std::vector<double> speeds;    // V = U / (b w_a), ascending
  std::vector<ModeRoots> roots;  // roots[i][m]: mode m at speeds[i], followed by continuity
};

// The four roots of det[p^2 M + p C + f_s K - f_s V^2/(mu pi) Q(k)] = 0 at fixed k.
std::array<std::complex<double>, 2 * mode_count> aeroelastic_roots(const TypicalSection& section,
                                                                   const AeroOptions& aero, double speed_index,
                                                                   double k);

// The matrix of that determinant at one p, to check a root: it is singular at every p-k root.
Eigen::Matrix2cd flutter_matrix(const TypicalSection& section, const AeroOptions& aero, double speed_index, double k,
                                std::complex<double> p);

// The structure alone (V = 0), with Im p >= 0, lowest frequency first.
ModeRoots wind_off_modes(const TypicalSection& section);

// The p-k root at speed index V > 0 of the mode whose root at a nearby speed is `guess`.
ModeRoot converge_mode(const TypicalSection& section, const AeroOptions& aero, double speed_index,
                       std::complex<double> guess);

// Both modes at each speed (ascending, >= 0), each started from its root at the previous speeds.
// Throws std::invalid_argument for speeds that are negative, not finite or not ascending.
PkResult solve_pk(const TypicalSection& section, const AeroOptions& aero, const std::vector<double>& speeds);

// `points` evenly spaced speed indices from v_min to v_max inclusive (points >= 2).
std::vector<double> speed_range(double v_min, double v_max, int points);

}  // namespace sloshwing::flutter

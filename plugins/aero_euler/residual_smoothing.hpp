#pragma once
// Implicit residual smoothing: replaces the increment R by R~ with
//   (1 - delta_i eps_i delta_i)(1 - delta_j eps_j delta_j) R~ = R,
// delta the difference along each grid direction, one tridiagonal system per grid line. It widens
// the stable pseudo-time step of the Runge-Kutta scheme and changes nothing at convergence.
//
// The coefficients vary from cell to cell (Martinelli & Jameson 1988; Swanson & Turkel 1992):
//   eps_i = max(0, [(N / (1 + psi lambda_j / lambda_i))^2 - 1] / 4),  and i <-> j,
// N the ratio of the CFL number to the largest one the scheme takes unsmoothed. A constant
// coefficient smooths the long direction of the stretched cells as much as the short one, which on
// this grid (cells growing by 10-30 % per layer) destabilises the scheme; with these, each direction
// is smoothed as much as its own share of the time step needs.
//
// The i direction is periodic (a cyclic tridiagonal system, by the Sherman-Morrison correction);
// the j direction ends with zero-gradient rows at the wall and the far field.
//
// The coefficients change once per pseudo-time step and the smoothing runs at each of its stages,
// so the Thomas factors (and the correction vector of the cyclic systems) are computed with the
// coefficients, and a smoothing is only the substitutions, the four components of a cell together.
#include "gas.hpp"

#include <vector>

namespace sloshwing::aero_euler {

struct SmoothingCoefficients {
  double cfl_ratio = 2.0;  // N: CFL over the unsmoothed limit; <= 1 switches the smoothing off
  double psi = 0.125;      // weight of the other direction
};

class ResidualSmoother {
 public:
  ResidualSmoother() = default;
  ResidualSmoother(int ni, int nj, SmoothingCoefficients k);

  bool active() const { return k_.cfl_ratio > 1; }
  // The coefficients from the spectral radii of each cell (i-direction, j-direction).
  void set_coefficients(const std::vector<double>& lambda_i, const std::vector<double>& lambda_j);
  void smooth(std::vector<Conserved>& R);
  // The same as parts of a parallel region that the caller has opened (every thread of it calls
  // them; JstScheme's *_in_team, the same contract). When the smoothing is active both end with a
  // barrier (the coefficients are ready, the residual is smoothed); when it is not they return at
  // once, without one, and the caller waits where it must.
  void set_coefficients_in_team(const std::vector<double>& lambda_i, const std::vector<double>& lambda_j);
  void smooth_in_team(std::vector<Conserved>& R);

  const std::vector<double>& eps_i() const { return eps_i_; }
  const std::vector<double>& eps_j() const { return eps_j_; }

 private:
  void factor_i();
  void factor_j();
  void smooth_i(std::vector<Conserved>& R);
  void smooth_j(std::vector<Conserved>& R);

  int ni_ = 0, nj_ = 0;
  SmoothingCoefficients k_;
  std::vector<double> eps_i_, eps_j_;
  // i lines (row j at [ni j, ni (j + 1))): Thomas factors of the modified cyclic matrix, the
  // Sherman-Morrison vector, and per row the correction's denominator.
  std::vector<double> cp_i_, inv_i_, z_i_, denominator_i_;
  // j lines, stored like the cells (i + ni j) so that the sweeps run along rows.
  std::vector<double> cp_j_, inv_j_;
};

}  // namespace sloshwing::aero_euler

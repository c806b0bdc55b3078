#pragma once
// The spatial discretisation: cell-centred finite volumes with the Jameson-Schmidt-Turkel scheme.
//
// Convective flux at a face: the mean of the ALE fluxes of the two cells (central, second order).
// Dissipative flux, per direction, between cells L and R (LL, RR the next ones out):
//   d = lambda [eps2 (U_R - U_L) - eps4 (U_RR - 3 U_R + 3 U_L - U_LL)],
//   eps2 = kappa2 max(nu_L, nu_R),  eps4 = max(0, kappa4 - eps2),
// with the pressure sensor nu = |p+ - 2p + p-| / (p+ + 2p + p-) along that direction, which switches
// from fourth differences (background, smooth flow) to second differences at shocks, raised near
// vacuum (DissipationSettings::vacuum_fraction). lambda is the
// face mean of the cells' spectral radii (|u_rel . S| + c |S| of a direction's two faces) with the directional scaling of
// Martinelli: lambda_i (1 + (lambda_j / lambda_i)^(2/3)), so that the long thin cells near the wall
// are not over-damped along their length nor under-damped across it.
//
// Residual of a cell: the sum over its faces of (convective - dissipative) flux, outward. The face
// fluxes are computed once per face and gathered per cell, so the threads never write to the same
// place and the sums are formed in the same order whatever their number.
//
// Boundaries carry no dissipation: a slip wall passes no mass, and the far field is set by its
// characteristic state. Fourth differences next to a boundary use a linear extrapolation there.
#include "boundary_conditions.hpp"
#include "gas.hpp"
#include "grid_metrics.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace sloshwing::aero_euler {

struct DissipationSettings {
  double kappa2 = 0.5;
  double kappa4 = 1.0 / 64;
  // >= 0: second differences only, eps2 fixed at this value, no sensor: the robust, first-order
  // dissipation of the coarse grids of multigrid, whose forcing keeps the fine grid's accuracy.
  double constant_eps2 = -1;
  // Below this fraction of the free stream's pressure or density a cell's sensor rises linearly to
  // 1 at vacuum, so that second differences of strength kappa2 damp it whatever the pressure's
  // curvature: a central scheme in a strong expansion (an aerofoil pitched far beyond its stall,
  // where the flow expands round a shock's foot) can otherwise drive a cell to negative pressure.
  // Transonic flows over an aerofoil stay above it (M 0.825: p / p_inf >= 0.35 at Cp = -1.4), so
  // it changes nothing there. 0: off.
  double vacuum_fraction = 0.1;
};

// What closes the grid at j = 0. The aerofoil is a slip wall; a far-field condition there turns the
// grid into a body-free domain, where the free stream is an exact solution on any moving grid
// (the free-stream preservation test).
enum class InnerBoundary { slip_wall, far_field };

class JstScheme {
 public:
  JstScheme(const BodyMetrics& metrics, DissipationSettings dissipation, double mach, InnerBoundary inner);

  // The face vectors and grid velocities of a pose (kept here: the cells point at their faces).
  void set_geometry(const MovingGeometry& geometry);

  // Primitive variables of U. Returns the lowest index of a cell with a non-finite state or a
  // non-positive density or pressure, or -1 when all are physical.
  long update_primitives(const std::vector<Conserved>& U);
  // The primitives of cell c alone, from its state u; false when u is not physical (as above).
  bool set_primitive(std::size_t c, const Conserved& u) {
    Primitive& w = prim_[c];
    w = primitive(u);
    return u[0] > 0 && w.p > 0 && std::isfinite(u[0]) && std::isfinite(u[1]) && std::isfinite(u[2]) &&
           std::isfinite(u[3]);
  }
  // Spectral radii per cell and direction, from the current primitives.
  void update_spectral_radii();
  // Cell sums of the convective fluxes (needs the primitives).
  void convective_residual(const std::vector<Conserved>& U, std::vector<Conserved>& Q);
  // Cell sums of the dissipative fluxes (needs the primitives and the spectral radii).
  void dissipative_residual(const std::vector<Conserved>& U, std::vector<Conserved>& D);

  // The same in two parts, for a caller that assembles its residual in one pass over the cells:
  // the face fluxes (each face once), then per cell the sum of its faces.
  void convective_fluxes(const std::vector<Conserved>& U);
  void dissipative_fluxes(const std::vector<Conserved>& U);

  // The three above as parts of a parallel region that the caller has opened: every thread of it
  // calls them, and they share the cells out as the versions above do (the same static schedule,
  // so the same results on any number of threads). They end without a barrier: the caller waits
  // (`#pragma omp barrier`) before it reads what they wrote. A pseudo-time step runs all its
  // stages in one region so that its threads meet at about four barriers a stage instead of
  // starting and joining six regions (PseudoTimeSolver::step).
  void update_spectral_radii_in_team();
  void convective_fluxes_in_team(const std::vector<Conserved>& U);
  void dissipative_fluxes_in_team(const std::vector<Conserved>& U);
  Conserved convective_sum(int i, int j) const { return face_sum(flux_i_, flux_j_, i, j); }
  Conserved dissipative_sum(int i, int j) const { return face_sum(dissipation_i_, dissipation_j_, i, j); }

  const std::vector<Primitive>& primitives() const { return prim_; }
  const std::vector<double>& radius_i() const { return lambda_i_; }
  const std::vector<double>& radius_j() const { return lambda_j_; }
  // Wall pressure at wall face i from the current primitives (slip wall only).
  double wall_pressure_at(int i) const;
  const BodyMetrics& metrics() const { return m_; }
  const MovingGeometry& geometry() const { return geometry_; }
  const Primitive& free_stream_state() const { return inf_; }
  InnerBoundary inner_boundary() const { return inner_; }

 private:
  Conserved far_field_flux(const MovingFace& f, std::size_t interior) const;
  // 0 above DissipationSettings::vacuum_fraction of the free stream, rising to 1 at vacuum.
  double vacuum_sensor(const Primitive& w) const;
  // Outward sum over the faces of cell (i, j): east - west + north - south.
  Conserved face_sum(const std::vector<Conserved>& fi, const std::vector<Conserved>& fj, int i, int j) const {
    const int ni = m_.ni;
    const Conserved& east = fi[(i + 1 == ni ? 0 : i + 1) + ni * j];
    const Conserved& west = fi[i + ni * j];
    const Conserved& north = fj[i + ni * (j + 1)];
    const Conserved& south = fj[i + ni * j];
    Conserved o;
    for (int k = 0; k < 4; ++k) o[k] = (east[k] - west[k]) + (north[k] - south[k]);
    return o;
  }
  void gather(const std::vector<Conserved>& fi, const std::vector<Conserved>& fj, std::vector<Conserved>& out) const;

  const BodyMetrics& m_;
  DissipationSettings d_;
  Primitive inf_;
  InnerBoundary inner_;
  MovingGeometry geometry_;
  // Per cell: its west, east, south and north faces and their lengths, for the radii.
  std::vector<std::array<const MovingFace*, 4>> cell_faces_;
  std::vector<double> face_length_;
  std::vector<Primitive> prim_;
  std::vector<double> lambda_i_, lambda_j_, scaled_i_, scaled_j_, sensor_i_, sensor_j_;
  std::vector<Conserved> flux_i_, flux_j_, dissipation_i_, dissipation_j_;  // per face
};

}  // namespace sloshwing::aero_euler

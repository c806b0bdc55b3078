#include "jst_scheme.hpp"

#include "cube_root.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing::aero_euler {
namespace {

Conserved mean(const Conserved& a, const Conserved& b) {
  return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]), 0.5 * (a[3] + b[3])};
}

// The blended second/fourth-difference flux between L and R.
Conserved dissipation(const Conserved& ll, const Conserved& l, const Conserved& r, const Conserved& rr, double lambda,
                      double eps2, double eps4) {
  Conserved d;
  for (int k = 0; k < 4; ++k) d[k] = lambda * (eps2 * (r[k] - l[k]) - eps4 * (rr[k] - 3 * r[k] + 3 * l[k] - ll[k]));
  return d;
}

Conserved extrapolated(const Conserved& near, const Conserved& far) {
  return {2 * near[0] - far[0], 2 * near[1] - far[1], 2 * near[2] - far[2], 2 * near[3] - far[3]};
}

double sensor(double minus, double centre, double plus) {
  return std::abs(plus - 2 * centre + minus) / (plus + 2 * centre + minus);
}

}  // namespace

JstScheme::JstScheme(const BodyMetrics& metrics, DissipationSettings dissipation, double mach, InnerBoundary inner)
    : m_(metrics), d_(dissipation), inf_(free_stream(mach)), inner_(inner) {
  const std::size_t n = m_.cell_count();
  for (auto* v : {&lambda_i_, &lambda_j_, &scaled_i_, &scaled_j_, &sensor_i_, &sensor_j_}) v->assign(n, 0.0);
  cell_faces_.resize(n);
  face_length_.resize(4 * n);
  prim_.resize(n);
  for (auto* f : {&flux_i_, &dissipation_i_}) f->resize(m_.i_faces.size());
  for (auto* f : {&flux_j_, &dissipation_j_}) f->resize(m_.j_faces.size());
}

void JstScheme::set_geometry(const MovingGeometry& geometry) {
  geometry_ = geometry;
  const int ni = m_.ni, nj = m_.nj;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const std::size_t c = m_.cell(i, j);
      cell_faces_[c] = {&geometry_.i_faces[i + ni * j], &geometry_.i_faces[(i + 1) % ni + ni * j],
                        &geometry_.j_faces[i + ni * j], &geometry_.j_faces[i + ni * (j + 1)]};
      for (int k = 0; k < 4; ++k) {
        const MovingFace& f = *cell_faces_[c][k];
        face_length_[4 * c + k] = std::hypot(f.sx, f.sy);
      }
    }
}

long JstScheme::update_primitives(const std::vector<Conserved>& U) {
  const long n = static_cast<long>(m_.cell_count());
  long first_bad = n;
#pragma omp parallel for schedule(static) reduction(min : first_bad)
  for (long c = 0; c < n; ++c)
    if (!set_primitive(static_cast<std::size_t>(c), U[static_cast<std::size_t>(c)]) && c < first_bad) first_bad = c;
  return first_bad < n ? first_bad : -1;  // the lowest index, whatever the number of threads
}

void JstScheme::update_spectral_radii() {
#pragma omp parallel
  update_spectral_radii_in_team();
}

void JstScheme::update_spectral_radii_in_team() {
  const int ni = m_.ni, nj = m_.nj;
#pragma omp for schedule(static) nowait
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const std::size_t c = m_.cell(i, j);
      const Primitive& w = prim_[c];
      const double a = sound_speed(w);
      // Mean of the radii of the two faces of each direction (not the radius of their mean vector,
      // which is too small for the wedge-shaped cells at the trailing edge).
      double radius[4];
      for (int k = 0; k < 4; ++k) {
        const MovingFace& f = *cell_faces_[c][k];
        radius[k] = std::abs(w.u * f.sx + w.v * f.sy - f.vg) + a * face_length_[4 * c + k];
      }
      const double li = 0.5 * (radius[0] + radius[1]), lj = 0.5 * (radius[2] + radius[3]);
      lambda_i_[c] = li;
      lambda_j_[c] = lj;
      // (lj / li)^(2/3) and its reciprocal (li / lj)^(2/3), from one cube root.
      const double q = cube_root((lj * lj) / (li * li));
      scaled_i_[c] = li * (1 + q);
      scaled_j_[c] = lj * (1 + 1 / q);
      // Near vacuum the first-order dissipation takes over whatever the pressure's curvature says.
      const double vacuum = vacuum_sensor(w);
      sensor_i_[c] = std::max(vacuum, sensor(prim_[m_.cell(i - 1, j)].p, w.p, prim_[m_.cell(i + 1, j)].p));
      // Next to the boundaries the ghost pressure is the linear extrapolation: no second difference.
      sensor_j_[c] = std::max(
          vacuum, (j == 0 || j == nj - 1) ? 0.0 : sensor(prim_[m_.cell(i, j - 1)].p, w.p, prim_[m_.cell(i, j + 1)].p));
    }
}

double JstScheme::vacuum_sensor(const Primitive& w) const {
  if (!(d_.vacuum_fraction > 0)) return 0.0;
  const double floor_p = d_.vacuum_fraction * inf_.p, floor_rho = d_.vacuum_fraction * inf_.rho;
  const double depth = std::max((floor_p - w.p) / floor_p, (floor_rho - w.rho) / floor_rho);
  return std::clamp(depth, 0.0, 1.0);
}

Conserved JstScheme::far_field_flux(const MovingFace& f, std::size_t interior) const {
  const double len = std::hypot(f.sx, f.sy);
  const Primitive b = far_field_state(prim_[interior], inf_, f.sx / len, f.sy / len, f.vg / len);
  return ale_flux(b, conserved(b)[3], f.sx, f.sy, f.vg);
}

double JstScheme::wall_pressure_at(int i) const {
  return wall_pressure(prim_[m_.cell(i, 0)].p, prim_[m_.cell(i, 1)].p, m_.wall_weight[i]);
}

void JstScheme::convective_fluxes(const std::vector<Conserved>& U) {
#pragma omp parallel
  convective_fluxes_in_team(U);
}

void JstScheme::convective_fluxes_in_team(const std::vector<Conserved>& U) {
  const int ni = m_.ni, nj = m_.nj;
  // The two loops write different arrays, so the threads go on to the j-faces without waiting
  // for each other.
#pragma omp for schedule(static) nowait
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const MovingFace& f = geometry_.i_faces[i + ni * j];
      const std::size_t l = m_.cell(i - 1, j), r = m_.cell(i, j);
      flux_i_[i + ni * j] =
          mean(ale_flux(prim_[l], U[l][3], f.sx, f.sy, f.vg), ale_flux(prim_[r], U[r][3], f.sx, f.sy, f.vg));
    }
#pragma omp for schedule(static) nowait
  for (int j = 0; j <= nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const MovingFace& f = geometry_.j_faces[i + ni * j];
      Conserved& out = flux_j_[i + ni * j];
      if (j == 0 && inner_ == InnerBoundary::slip_wall) {
        out = wall_flux(wall_pressure_at(i), f.sx, f.sy, f.vg);
      } else if (j == 0) {
        // The domain's outward normal here is -S; the face flux is along +S.
        const Conserved o = far_field_flux({-f.sx, -f.sy, -f.vg}, m_.cell(i, 0));
        out = {-o[0], -o[1], -o[2], -o[3]};
      } else if (j == nj) {
        out = far_field_flux(f, m_.cell(i, nj - 1));
      } else {
        const std::size_t l = m_.cell(i, j - 1), r = m_.cell(i, j);
        out = mean(ale_flux(prim_[l], U[l][3], f.sx, f.sy, f.vg), ale_flux(prim_[r], U[r][3], f.sx, f.sy, f.vg));
      }
    }
}

void JstScheme::gather(const std::vector<Conserved>& fi, const std::vector<Conserved>& fj,
                       std::vector<Conserved>& out) const {
  const int ni = m_.ni, nj = m_.nj;
  out.resize(m_.cell_count());
#pragma omp parallel for schedule(static)
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) out[m_.cell(i, j)] = face_sum(fi, fj, i, j);
}

void JstScheme::convective_residual(const std::vector<Conserved>& U, std::vector<Conserved>& Q) {
  convective_fluxes(U);
  gather(flux_i_, flux_j_, Q);
}

void JstScheme::dissipative_residual(const std::vector<Conserved>& U, std::vector<Conserved>& D) {
  dissipative_fluxes(U);
  gather(dissipation_i_, dissipation_j_, D);
}

void JstScheme::dissipative_fluxes(const std::vector<Conserved>& U) {
#pragma omp parallel
  dissipative_fluxes_in_team(U);
}

void JstScheme::dissipative_fluxes_in_team(const std::vector<Conserved>& U) {
  const int ni = m_.ni, nj = m_.nj;
  const double k2 = d_.kappa2, k4 = d_.kappa4;
  const bool constant = d_.constant_eps2 >= 0;
#pragma omp for schedule(static) nowait
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const std::size_t ll = m_.cell(i - 2, j), l = m_.cell(i - 1, j), r = m_.cell(i, j), rr = m_.cell(i + 1, j);
      const double eps2 = constant ? d_.constant_eps2 : k2 * std::max(sensor_i_[l], sensor_i_[r]);
      const double eps4 = constant ? 0.0 : std::max(0.0, k4 - eps2);
      dissipation_i_[i + ni * j] =
          dissipation(U[ll], U[l], U[r], U[rr], 0.5 * (scaled_i_[l] + scaled_i_[r]), eps2, eps4);
    }
#pragma omp for schedule(static) nowait
  for (int j = 0; j <= nj; ++j)
    for (int i = 0; i < ni; ++i) {
      Conserved& out = dissipation_j_[i + ni * j];
      if (j == 0 || j == nj) {
        out = {0, 0, 0, 0};
        continue;
      }
      const std::size_t l = m_.cell(i, j - 1), r = m_.cell(i, j);
      const Conserved ll = j >= 2 ? U[m_.cell(i, j - 2)] : extrapolated(U[l], U[r]);
      const Conserved rr = j + 1 <= nj - 1 ? U[m_.cell(i, j + 1)] : extrapolated(U[r], U[l]);
      const double eps2 = constant ? d_.constant_eps2 : k2 * std::max(sensor_j_[l], sensor_j_[r]);
      const double eps4 = constant ? 0.0 : std::max(0.0, k4 - eps2);
      out = dissipation(ll, U[l], U[r], rr, 0.5 * (scaled_j_[l] + scaled_j_[r]), eps2, eps4);
    }
}

}  // namespace sloshwing::aero_euler

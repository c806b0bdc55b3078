#include "coupling/fuel_between_passes.hpp"

#include <sloshwing/toolkit/rigid_fuel_loads.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace sloshwing {
namespace {
// The fit's sums are multiplied by this before each new pair of passes is added: the response
// changes with the slosh, so the fit follows the last ten or so pairs.
constexpr double kForget = 0.9;
// Weight of the rigid response in the fit, against pairs scaled to unit weight.
constexpr double kRidge = 1e-9;

std::array<double, 3> components(const Loads& l) { return {l.fx, l.fy, l.mz}; }

// Extrapolations to the next step, as weights of the last three committed steps, the newest first.
constexpr std::array<double, 3> kLinear{2, -1, 0}, kQuadratic{3, -3, 1};

// The weighted sum of the committed loads' components (weights of zero skipped).
std::array<double, 3> extrapolated(const std::array<double, 3>& w, const Loads (&loads)[3]) {
  std::array<double, 3> f{};
  for (int k = 0; k < 3; ++k) {
    if (w[k] == 0) continue;
    const auto fk = components(loads[k]);
    for (int c = 0; c < 3; ++c) f[c] += w[k] * fk[c];
  }
  return f;
}
}  // namespace

void FuelBetweenPasses::start_step(const Motion& committed, const Loads& committed_loads) {
  // The step's load is that of its last pass, made at the last guess of the end motion, which the
  // committed motion differs from by up to the coupling tolerance: the pair extrapolated is that
  // guess and its load.
  const Motion newest = passes_this_step_ > 0 ? pass_end_ : committed;
  if (committed_seen_ >= 3) {
    const auto f = components(committed_loads), linear_f = extrapolated(kLinear, committed_loads_),
               quadratic_f = extrapolated(kQuadratic, committed_loads_);
    double linear = 0, quadratic = 0;
    for (int c = 0; c < 3; ++c) {
      linear += std::pow(f[c] - linear_f[c], 2);
      quadratic += std::pow(f[c] - quadratic_f[c], 2);
    }
    if (std::isfinite(linear) && std::isfinite(quadratic)) {
      linear_miss_ = kForget * linear_miss_ + linear;
      quadratic_miss_ = kForget * quadratic_miss_ + quadratic;
    }
  }
  for (int k = 2; k > 0; --k) {
    committed_motion_[k] = committed_motion_[k - 1];
    committed_loads_[k] = committed_loads_[k - 1];
  }
  committed_motion_[0] = newest;
  committed_loads_[0] = committed_loads;
  passes_this_step_ = 0;
  secant_load_ = {};
  secant_weight_ = {};
  // Scored on at least one step before it is used.
  quadratic_ = committed_seen_ >= 3 && quadratic_miss_ < linear_miss_;
  committed_seen_ = std::min(committed_seen_ + 1, 3);
  if (!estimates_before_pass()) return;
  const std::array<double, 3>& w = quadratic_ ? kQuadratic : kLinear;
  std::array<double, Motion::size> m{};
  for (int k = 0; k < 3; ++k) {
    if (w[k] == 0) continue;
    const auto mk = committed_motion_[k].as_array();
    for (int i = 0; i < Motion::size; ++i) m[i] += w[k] * mk[i];
  }
  const auto f = extrapolated(w, committed_loads_);
  pass_loads_ = {f[0], f[1], f[2]};
  pass_rigid_ = rigid_fuel_loads(fuel_, Motion::from_array(m), gravity_);
}

void FuelBetweenPasses::passed(const Motion& end, const Loads& loads) {
  const Loads rigid = rigid_fuel_loads(fuel_, end, gravity_);
  if (passes_this_step_ > 0) {
    const auto f = components(loads), f0 = components(pass_loads_), r = components(rigid), r0 = components(pass_rigid_);
    std::array<double, 3> df{}, dr{};
    bool finite = true;
    for (int c = 0; c < 3; ++c) {
      df[c] = f[c] - f0[c];
      dr[c] = r[c] - r0[c];
      finite = finite && std::isfinite(df[c]) && std::isfinite(dr[c]);
    }
    if (finite) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          fitted_cross_[a][b] = kForget * fitted_cross_[a][b] + df[a] * dr[b];
          fitted_square_[a][b] = kForget * fitted_square_[a][b] + dr[a] * dr[b];
        }
      fit();
      correct_along(df, dr);
    }
  }
  ++passes_this_step_;
  pass_loads_ = loads;
  pass_rigid_ = rigid;
  pass_end_ = end;
}

void FuelBetweenPasses::fit() {
  // B = C A^-1 over the features scaled to unit weight, with a small ridge towards the rigid
  // response (B = I) where the pairs carry no information (a component the motion never changed).
  Eigen::Matrix3d a, c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a(i, j) = fitted_square_[i][j];
      c(i, j) = fitted_cross_[i][j];
    }
  Eigen::Vector3d scale;
  for (int i = 0; i < 3; ++i) scale(i) = a(i, i) > 0 ? 1 / std::sqrt(a(i, i)) : 1.0;
  const Eigen::Matrix3d as = scale.asDiagonal() * a * scale.asDiagonal() + kRidge * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d cs = c * scale.asDiagonal() + kRidge * Eigen::Matrix3d(scale.cwiseInverse().asDiagonal());
  const Eigen::Matrix3d b = cs * as.inverse() * scale.asDiagonal();
  if (!b.allFinite()) return;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) response_[i][j] = b(i, j);
}

void FuelBetweenPasses::correct_along(const std::array<double, 3>& df, const std::array<double, 3>& dr) {
  // Broyden's update of B along dr, in the fit's metric (each component over its weighted spread),
  // so that B dr + secant_load (w . dr) = df exactly: what the last pair saw is then what the
  // estimate answers along it.
  const auto fitted = response_to(dr);
  std::array<double, 3> w{};
  double norm = 0;
  for (int c = 0; c < 3; ++c) {
    const double spread = fitted_square_[c][c];
    w[c] = dr[c] / (spread > 0 ? spread : 1.0);
    norm += w[c] * dr[c];
  }
  if (!(norm > 0) || !std::isfinite(norm)) return;
  for (int c = 0; c < 3; ++c) {
    secant_load_[c] = (df[c] - fitted[c]) / norm;
    secant_weight_[c] = w[c];
  }
}

std::array<double, 3> FuelBetweenPasses::response_to(const std::array<double, 3>& rigid_change) const {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i] += response_[i][j] * rigid_change[j];
  return out;
}

Loads FuelBetweenPasses::loads(const Motion& end) const {
  const auto rigid = components(rigid_fuel_loads(fuel_, end, gravity_)), rigid0 = components(pass_rigid_);
  const std::array<double, 3> dr{rigid[0] - rigid0[0], rigid[1] - rigid0[1], rigid[2] - rigid0[2]};
  auto change = response_to(dr);
  const double along = secant_weight_[0] * dr[0] + secant_weight_[1] * dr[1] + secant_weight_[2] * dr[2];
  for (int c = 0; c < 3; ++c) change[c] += secant_load_[c] * along;
  return {pass_loads_.fx + change[0], pass_loads_.fy + change[1], pass_loads_.mz + change[2]};
}

std::vector<double> FuelBetweenPasses::state() const {
  std::vector<double> v{double(committed_seen_), double(passes_this_step_ > 0 ? 1 : 0)};
  for (const Motion& m : {committed_motion_[0], committed_motion_[1], pass_end_}) {
    const auto a = m.as_array();
    v.insert(v.end(), a.begin(), a.end());
  }
  for (const Loads& l : committed_loads_) {
    const auto f = components(l);
    v.insert(v.end(), f.begin(), f.end());
  }
  v.push_back(linear_miss_);
  v.push_back(quadratic_miss_);
  for (const auto& row : fitted_cross_) v.insert(v.end(), row.begin(), row.end());
  for (const auto& row : fitted_square_) v.insert(v.end(), row.begin(), row.end());
  return v;
}

bool FuelBetweenPasses::set_state(const std::vector<double>& v) {
  const bool linear_only = v.size() == kStateSizeLinear;
  if (!(linear_only || v.size() == kStateSize)) return false;
  const double seen_max = linear_only ? 2 : 3;
  if (!(v[0] >= 0 && v[0] <= seen_max && v[0] == std::floor(v[0])) || !(v[1] == 0 || v[1] == 1)) return false;
  for (double x : v)
    if (!std::isfinite(x)) return false;
  // A state from before the quadratic extrapolation kept one committed step: it restores that one.
  committed_seen_ = linear_only ? std::min(static_cast<int>(v[0]), 1) : static_cast<int>(v[0]);
  passes_this_step_ = static_cast<int>(v[1]);
  std::size_t at = 2;
  std::vector<Motion*> motions{&committed_motion_[0]};
  if (!linear_only) motions.push_back(&committed_motion_[1]);
  motions.push_back(&pass_end_);
  for (Motion* m : motions) {
    std::array<double, Motion::size> a{};
    std::copy(v.begin() + long(at), v.begin() + long(at + Motion::size), a.begin());
    *m = Motion::from_array(a);
    at += Motion::size;
  }
  for (int k = 0; k < (linear_only ? 1 : 3); ++k, at += 3) committed_loads_[k] = {v[at], v[at + 1], v[at + 2]};
  linear_miss_ = linear_only ? 0 : v[at++];
  quadratic_miss_ = linear_only ? 0 : v[at++];
  for (auto& row : fitted_cross_)
    for (auto& x : row) x = v[at++];
  for (auto& row : fitted_square_)
    for (auto& x : row) x = v[at++];
  fit();
  return true;
}

}  // namespace sloshwing

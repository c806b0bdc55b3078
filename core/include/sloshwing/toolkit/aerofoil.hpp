#pragma once
// Toolkit (not part of the versioned interface): the NACA 64A010 section, shared by the Euler
// plugin (its grid) and the tank reader (tanks inside or under the aerofoil).
// The NACA 64A010 section as a smooth function y_t(x) (half thickness against chordwise position,
// both in chords, leading edge at x = 0, trailing edge at x = 1, closed).
//
// Ordinates: the NACA 64A010 table of Abbott & von Doenhoff, Theory of Wing Sections, Appendix I,
// as recomputed by R. Carmichael (Public Domain Aeronautical Software, naca456) with the
// construction of Ladson & Brooks, NASA TM X-3069; leading-edge radius 0.735 % chord.
//
// Interpolation: a cubic spline of y_t in s = sqrt(x). Near the leading edge y_t ~ sqrt(2 r x),
// which is linear in s, so the spline resolves the nose with the table's stations and the slope
// dy/ds(0) = sqrt(2 r) (clamped). The 6A-series aft part is nearly straight, so the trailing-edge
// end is clamped to the slope of the last table interval.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshwing {

class SymmetricAerofoil {
 public:
  // Stations x_k and half thicknesses y_k in chords, x_0 = 0 ... x_n = 1, and the nose radius.
  SymmetricAerofoil(std::vector<double> x, std::vector<double> y, double leading_edge_radius, std::string name);

  static SymmetricAerofoil naca64a010();

  double half_thickness(double x) const;  // x in [0, 1]; 0 outside
  const std::string& name() const { return name_; }
  double leading_edge_radius() const { return radius_; }

 private:
  std::vector<double> s_, y_, m_;  // knots in sqrt(x), values, second derivatives in s
  double radius_;
  std::string name_;
};

inline SymmetricAerofoil::SymmetricAerofoil(std::vector<double> x, std::vector<double> y, double leading_edge_radius,
                                            std::string name)
    : radius_(leading_edge_radius), name_(std::move(name)) {
  const std::size_t n = x.size();
  if (n < 4 || y.size() != n || x.front() != 0.0 || x.back() != 1.0)
    throw std::invalid_argument("aerofoil table: stations must run from 0 to 1 with matching ordinates");
  s_.resize(n);
  for (std::size_t k = 0; k < n; ++k) s_[k] = std::sqrt(x[k]);
  y_ = std::move(y);

  // Clamped cubic spline in s: solve the tridiagonal system for the second derivatives m_k.
  const double slope0 = std::sqrt(2.0 * radius_);
  const double slope_x_te = (y_[n - 1] - y_[n - 2]) / (x[n - 1] - x[n - 2]);
  const double slope1 = 2.0 * s_[n - 1] * slope_x_te;  // dy/ds = 2 s dy/dx
  std::vector<double> h(n - 1), a(n), b(n), c(n), r(n);
  for (std::size_t k = 0; k + 1 < n; ++k) h[k] = s_[k + 1] - s_[k];
  b[0] = h[0] / 3;
  c[0] = h[0] / 6;
  r[0] = (y_[1] - y_[0]) / h[0] - slope0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    a[k] = h[k - 1] / 6;
    b[k] = (h[k - 1] + h[k]) / 3;
    c[k] = h[k] / 6;
    r[k] = (y_[k + 1] - y_[k]) / h[k] - (y_[k] - y_[k - 1]) / h[k - 1];
  }
  a[n - 1] = h[n - 2] / 6;
  b[n - 1] = h[n - 2] / 3;
  r[n - 1] = slope1 - (y_[n - 1] - y_[n - 2]) / h[n - 2];
  for (std::size_t k = 1; k < n; ++k) {  // Thomas algorithm
    const double w = a[k] / b[k - 1];
    b[k] -= w * c[k - 1];
    r[k] -= w * r[k - 1];
  }
  m_.assign(n, 0.0);
  m_[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) m_[k] = (r[k] - c[k] * m_[k + 1]) / b[k];
}

inline double SymmetricAerofoil::half_thickness(double x) const {
  if (!(x > 0.0) || !(x < 1.0)) return 0.0;
  const double s = std::sqrt(x);
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin(), 1) - 1, s_.size() - 2);
  const double h = s_[k + 1] - s_[k], A = (s_[k + 1] - s) / h, B = (s - s_[k]) / h;
  return A * y_[k] + B * y_[k + 1] + ((A * A * A - A) * m_[k] + (B * B * B - B) * m_[k + 1]) * h * h / 6.0;
}

inline SymmetricAerofoil SymmetricAerofoil::naca64a010() {
  // Stations and half thicknesses in per cent chord.
  static const double x_pc[] = {0,  0.5, 0.75, 1.25, 2.5, 5,  7.5, 10, 15, 20, 25, 30, 35,
                                40, 45,  50,   55,   60,  65, 70,  75, 80, 85, 90, 95, 100};
  static const double y_pc[] = {0,      0.8148, 0.9803, 1.2351, 1.6938, 2.3307, 2.8075, 3.2010, 3.8152,
                                4.2731, 4.6073, 4.8361, 4.9672, 4.9946, 4.8920, 4.6822, 4.3855, 4.0198,
                                3.5954, 3.1228, 2.6192, 2.1010, 1.5817, 1.0620, 0.5393, 0};
  std::vector<double> x, y;
  for (std::size_t k = 0; k < std::size(x_pc); ++k) {
    x.push_back(x_pc[k] / 100);
    y.push_back(y_pc[k] / 100);
  }
  return SymmetricAerofoil(std::move(x), std::move(y), 0.735 / 100, "NACA 64A010");
}

}  // namespace sloshwing

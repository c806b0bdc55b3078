#pragma once
// Cube root of a positive finite number, inlined for the loop that takes one per cell (the
// directional scaling of the dissipation), where the libm call took 5 % of a pseudo-iteration.
// A first guess from the exponent divided by three (within 3.2 % over 1e-30 to 1e30), then three
// Halley steps, each of which triples the number of correct digits: to within a few units in the
// last place (tests/unit/euler_flux_test.cpp).
#include <cstdint>
#include <cstring>

namespace sloshwing::aero_euler {

inline double cube_root(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int step = 0; step < 3; ++step) {
    const double y3 = y * y * y;
    y *= (y3 + 2 * x) / (2 * y3 + x);
  }
  return y;
}

}  // namespace sloshwing::aero_euler

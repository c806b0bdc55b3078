#include "flutter/flutter_point.hpp"

#include <algorithm>
#include <cmath>

namespace sloshwing::flutter {
namespace {

struct Bracket {
  double v_stable, v_unstable;
  std::complex<double> p_stable, p_unstable;
};

std::optional<Bracket> first_crossing(const PkResult& sweep, int mode) {
  for (std::size_t i = 1; i < sweep.speeds.size(); ++i) {
    const ModeRoot& before = sweep.roots[i - 1][mode];
    const ModeRoot& after = sweep.roots[i][mode];
    if (sweep.speeds[i - 1] > 0 && before.damping_ratio() > 0 && after.damping_ratio() <= 0)
      return Bracket{sweep.speeds[i - 1], sweep.speeds[i], before.p, after.p};
  }
  return std::nullopt;
}

ModeRoot refine(const TypicalSection& section, const AeroOptions& aero, Bracket b, double tolerance, double& v) {
  ModeRoot root{b.p_stable};
  while (b.v_unstable - b.v_stable > tolerance) {
    const double mid = 0.5 * (b.v_stable + b.v_unstable);
    // Start from the root interpolated between the bracket's ends, so that the iteration stays on
    // the branch being refined even when the other mode is near.
    const double t = (mid - b.v_stable) / (b.v_unstable - b.v_stable);
    root = converge_mode(section, aero, mid, b.p_stable + t * (b.p_unstable - b.p_stable));
    if (root.damping_ratio() > 0) {
      b.v_stable = mid;
      b.p_stable = root.p;
    } else {
      b.v_unstable = mid;
      b.p_unstable = root.p;
    }
  }
  v = 0.5 * (b.v_stable + b.v_unstable);
  return converge_mode(section, aero, v, 0.5 * (b.p_stable + b.p_unstable));
}

}  // namespace

std::optional<FlutterPoint> find_flutter(const TypicalSection& section, const AeroOptions& aero, const PkResult& sweep,
                                         double tolerance) {
  std::optional<FlutterPoint> lowest;
  for (int m = 0; m < mode_count; ++m) {
    const auto bracket = first_crossing(sweep, m);
    if (!bracket || (lowest && bracket->v_stable >= lowest->speed_index)) continue;
    double v = 0;
    const ModeRoot root = refine(section, aero, *bracket, tolerance, v);
    if (lowest && v >= lowest->speed_index) continue;
    FlutterPoint point;
    point.speed_index = v;
    point.flutter_speed_index = v / std::sqrt(section.mass_ratio());
    point.frequency_ratio = std::max(root.frequency_ratio(), 0.0);
    point.reduced_frequency = point.frequency_ratio / v;
    point.mode = m;
    lowest = point;
  }
  return lowest;
}

std::vector<double> default_speeds(const TypicalSection& section) {
  return speed_range(0, 3.0 * std::sqrt(section.mass_ratio()), 201);
}

std::optional<FlutterPoint> find_flutter(const TypicalSection& section, const AeroOptions& aero) {
  return find_flutter(section, aero, solve_pk(section, aero, default_speeds(section)));
}

}  // namespace sloshwing::flutter

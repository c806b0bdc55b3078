#pragma once
// Records of the linear Isogai section either side of its flutter speed, for the tests of the
// study scripts that read records (onset_ladder.py, attractor_study.py). Isogai case A on
// aero_linear (cases/isogai_linear_flutter.toml, R.T. Jones's indicial function), whose
// time-marched boundary matches the p-k flutter speed on Jones's C(k) within 0.3 %
// (TimeMarchingBoundary): 20 periods 1.5 % below it decay, and 1.5 % above it the pitch grows until
// the section leaves the linear model's range (a stopped run, exit 3).
#include "flutter/flutter_point.hpp"
#include "test_support.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

namespace sloshwing::test {

struct FlutterSides {
  double flutter_speed = 0;  // V_f of the p-k flutter point on Jones's C(k)
  std::string below, above;  // 1.5 % below and above it, as "%g" prints them (and the scripts)
};

inline FlutterSides linear_section_flutter_sides() {
  using namespace sloshwing::flutter;
  const TypicalSection s = section_of({60, 1.8, 3.48, 1.0}, -2.0);
  FlutterSides sides;
  sides.flutter_speed = find_flutter(s, AeroOptions{TheodorsenModel::jones}).value().flutter_speed_index;
  char text[32];
  std::snprintf(text, sizeof text, "%g", 0.985 * sides.flutter_speed);
  sides.below = text;
  std::snprintf(text, sizeof text, "%g", 1.015 * sides.flutter_speed);
  sides.above = text;
  return sides;
}

// 20 periods of the linear section at V_f `vf` into `out`, without VTK, with further `--set`s.
inline CommandResult run_linear_section(const std::filesystem::path& out, const std::string& vf,
                                        const std::string& more_sets = "") {
  return run_sloshwing("run " + quote(std::string(SLOSHWING_SOURCE_DIR) + "/cases/isogai_linear_flutter.toml") +
                       " -q --no-progress --out " + quote(out.string()) +
                       " --set simulation.vtk_every=0 --set simulation.periods=20 --set structure.speed_index=" + vf +
                       more_sets);
}

}  // namespace sloshwing::test

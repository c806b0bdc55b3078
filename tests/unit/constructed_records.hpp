#pragma once
// Records with a known answer for the classifier's tests: a signal sampled on a uniform grid, and
// a history file holding one.
#include "io/history_file.hpp"
#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing::test {

struct SampledRecord {
  std::vector<double> t, y;
};

// signal(t) at t = 0, dt, 2 dt, ... below `duration`.
inline SampledRecord sampled(const std::function<double(double)>& signal, double duration, double dt = 0.02) {
  SampledRecord r;
  for (double s = 0; s < duration; s += dt) {
    r.t.push_back(s);
    r.y.push_back(signal(s));
  }
  return r;
}

// A history.h5 in the scratch directory whose structure/alpha is envelope(t) sin(3 t), sampled
// every 0.02 s below `duration`, with the reference period 2 pi / 3 (the oscillation's; none when
// `with_period` is false), and marked stopped by `stop` when there is one.
inline std::filesystem::path history_of_pitch(const std::string& name, const std::function<double(double)>& envelope,
                                              double duration = 200, bool with_period = true,
                                              const std::optional<io::StopRecord>& stop = std::nullopt) {
  const auto file = scratch_dir() / (name + ".h5");
  io::RunInfo info;
  info.reference_period = with_period ? 2 * std::numbers::pi / 3 : NAN;
  auto h = io::HistoryFile::create(file, info);
  for (long k = 0; double(k) * 0.02 < duration; ++k) {
    io::HistoryRow row;
    row.step = k;
    row.t = 0.02 * double(k);
    row.scalars["structure"]["alpha"] = envelope(row.t) * std::sin(3 * row.t);
    h.append(row);
  }
  if (stop) h.mark_stopped(*stop);
  return file;
}

}  // namespace sloshwing::test

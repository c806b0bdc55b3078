#pragma once
// Records with a known answer for the classifier's tests: a signal sampled on a uniform grid.
#include <functional>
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

}  // namespace sloshwing::test

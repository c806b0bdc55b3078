#pragma once
// loads = "step_centred": a coupled step's load at its end, from the mean of its substeps' wall
// loads (which does not sample the fuel's ringing at one substep) carried forward along the line
// through the previous step's mean.
//
// The mean of the loads at the ends of substeps 1..n of a step [t, t + dt] stands for the time
// t + tau dt, tau = (n + 1) / (2 n): the middle of the step for many substeps, its end for one.
// Carried to t + dt on the line through the previous step's mean, it is exact on a load linear
// in time; on a sinusoid sampled N times a period it keeps a phase error of order (2 pi / N)^2
// and overshoots the amplitude by about (2 pi / N)^2 / 3, where the mean alone lags by pi / N.
#include <sloshwing/motion.hpp>

#include <optional>

namespace sloshwing::fuel_sph {

// A step's mean substep load and how long before the step's end it stands: (1 - tau) dt.
struct StepMean {
  Loads loads;
  double age = 0;  // [s]
};

// The mean of a step of length dt over n substeps, and its age at the step's end.
inline StepMean step_mean(const Loads& sum, int n, double dt) {
  const double tau = (n + 1.0) / (2.0 * n);
  return {Loads{sum.fx / n, sum.fy / n, sum.mz / n}, (1 - tau) * dt};
}

// The load at the step's end from this step's mean and the previous step's; without a previous
// one (the first step after the state was built), from the load at the step's start instead,
// which stands at age dt.
inline Loads centred_load(const StepMean& now, const std::optional<StepMean>& previous, const Loads& start, double dt) {
  const Loads& m = now.loads;
  const Loads& p = previous ? previous->loads : start;
  const double then = previous ? previous->age + dt : dt;  // the earlier point's age at this step's end
  const double gap = then - now.age;                       // > 0: the two points' distance in time
  const double w = now.age / gap;                          // how far past the mean the end lies
  return {m.fx + w * (m.fx - p.fx), m.fy + w * (m.fy - p.fy), m.mz + w * (m.mz - p.mz)};
}

}  // namespace sloshwing::fuel_sph

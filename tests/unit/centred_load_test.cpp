// loads = "step_centred" (plugins/fuel_sph/centred_load.hpp): the step's mean substep load
// carried to the step's end. Exact on a load linear in time, with one substep or many and with
// steps of different length; on a sinusoid sampled 40 times a period its phase error is of order
// (w dt)^2 where the plain mean lags by w dt / 2, and it overshoots the amplitude by (w dt)^2 / 3.
#include "fuel_sph/centred_load.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <optional>

namespace {

using namespace sloshwing;
using namespace sloshwing::fuel_sph;

// The substep loads of a step [t, t + dt] split in n, as the solver sums them: f at the ends of
// substeps 1..n, in all three components.
StepMean mean_of(const std::function<double(double)>& f, double t, double dt, int n) {
  Loads sum;
  for (int k = 1; k <= n; ++k) {
    const double v = f(t + k * dt / n);
    sum += Loads{v, 2 * v, -v};
  }
  return step_mean(sum, n, dt);
}

TEST(CentredLoad, IsExactOnALoadLinearInTime) {
  const auto f = [](double t) { return 3.0 - 7.0 * t; };
  for (int n : {1, 2, 7, 100}) {
    // The first step after a start: from the load at its start.
    const double dt = 0.02;
    const StepMean first = mean_of(f, 0.0, dt, n);
    const Loads a = centred_load(first, std::nullopt, Loads{f(0.0), 2 * f(0.0), -f(0.0)}, dt);
    EXPECT_NEAR(a.fx, f(dt), 1e-12) << n << " substeps";
    EXPECT_NEAR(a.fy, 2 * f(dt), 1e-12) << n << " substeps";
    EXPECT_NEAR(a.mz, -f(dt), 1e-12) << n << " substeps";
    // The next, a longer step with other substeps: from the previous step's mean.
    const double dt2 = 0.03;
    const StepMean second = mean_of(f, dt, dt2, n + 3);
    const Loads b = centred_load(second, first, a, dt2);
    EXPECT_NEAR(b.fx, f(dt + dt2), 1e-12) << n << " substeps";
  }
}

TEST(CentredLoad, FollowsASinusoidWhereThePlainMeanLags) {
  // 40 steps a period, 50 substeps a step; the load's phasor read at the step ends over a period.
  const double w = 2 * std::numbers::pi, dt = 1.0 / 40;
  const int n = 50;
  const auto f = [&](double t) { return std::sin(w * t); };
  std::optional<StepMean> previous;
  Loads last{f(0), 2 * f(0), -f(0)};
  std::complex<double> centred = 0, plain = 0;
  const int steps = 400;
  for (int s = 0; s < steps; ++s) {
    const double t = s * dt;
    const StepMean m = mean_of(f, t, dt, n);
    last = centred_load(m, previous, last, dt);
    previous = m;
    if (s >= steps - 40) {  // the last period: sin w t_end = Im e^{i w t_end}
      const std::complex<double> e = std::exp(std::complex<double>(0, -w * (t + dt)));
      centred += last.fx * e;
      plain += m.loads.fx * e;
    }
  }
  // A unit sinusoid's phasor over a whole period of samples is -i N / 2.
  const std::complex<double> unit(0, -20.0);
  const double x = w * dt;
  EXPECT_NEAR(std::arg(plain / unit), -x / 2 * (1 - 1.0 / n), 1e-3);  // the mean lags (1 - tau) dt
  EXPECT_NEAR(std::arg(centred / unit), 0.0, x * x / 10);
  EXPECT_NEAR(std::abs(centred / unit), 1 + x * x / 3, x * x / 10);
}

}  // namespace

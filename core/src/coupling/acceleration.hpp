#pragma once
// One interface for the ways a coupling iteration's next guess is made from the current guess and
// the structure's answer to it (relaxation.hpp names them and scales their residuals): none,
// constant under-relaxation, Aitken's dynamic factor, IQN-ILS. Each carries what it learnt from one
// step to the next itself, and hands it to restart files: Aitken its last factor, IQN-ILS the
// columns of the steps it keeps.
#include "case/run_settings.hpp"

#include <sloshwing/motion.hpp>

#include <array>
#include <memory>
#include <vector>

namespace sloshwing {

using MotionVector = std::array<double, Motion::size>;

class Acceleration {
 public:
  virtual ~Acceleration() = default;
  // A new time step starts; its first iteration comes next.
  virtual void restart() {}
  // The next guess from the guess g, the structure's result r, the residual r - g, the step's
  // group scales (relaxation.hpp) and whether this is the step's first iteration.
  virtual MotionVector next(const MotionVector& g, const MotionVector& r, const MotionVector& residual,
                            const MotionVector& scale, bool first) = 0;
  // The fixed-point function has changed by an offset since the last call (a fuel's pass moved
  // the estimate its load had between passes): the next call takes no difference with the one
  // before it, while what was learnt of the function's slope (IQN-ILS's columns, Aitken's
  // factor) stands.
  virtual void forget_previous() {}
  // The step is taken again from its first iteration: what this step's iterations taught is
  // dropped (that of earlier steps stands).
  virtual void discard_step() { restart(); }
  // The step is taken again from its first iteration after a trial the plugins refused, and what
  // earlier steps taught is dropped as well (IQN-ILS's kept columns, Aitken's carried factor): it
  // led the iterations there.
  virtual void discard_earlier_steps() { discard_step(); }
  // The step has converged (or reached its cap) and is committed.
  virtual void end_step() {}
  // The relaxation factor of the last iteration (1 where there is none).
  virtual double omega() const { return 1; }

  // What the next step starts from, for restart files: a factor (0: none) and columns (empty: none).
  virtual double carried_factor() const { return 0; }
  virtual void set_carried_factor(double) {}
  virtual std::vector<double> carried_columns() const { return {}; }
  virtual void set_carried_columns(const std::vector<double>&) {}
};

// The case's acceleration ([coupling] relaxation and its keys).
std::unique_ptr<Acceleration> make_acceleration(const CouplingSettings& settings);

// Dot product of two motion vectors, summed in component order.
double dot(const MotionVector& a, const MotionVector& b);
// v scaled component by component.
MotionVector scaled(const MotionVector& v, const MotionVector& scale);

}  // namespace sloshwing

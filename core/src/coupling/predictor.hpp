#pragma once
// The first guess of a coupled step's end motion, before any load model has seen the step.
//
// A motion extrapolation (constant, linear, quadratic) carries the committed motion on at its own
// rates; its error grows with every frequency of the motion above the step's. The structure
// predictor instead asks the structure where it goes under the loads extrapolated linearly from
// the last two steps: the structure's own dynamics (mass, stiffness, the fuel it carries) are then
// exact in the guess, and only the change of the loads over the step is guessed. For a section
// with a mass ratio of 60 the first guess of the pitch rate is then within about 0.3 % of the
// converged one instead of 10-50 %, so the second coupling iteration starts next to the answer
// and the load models' inner iterations there are few (isogai_flutter: 58 pseudo-time iterations
// per step instead of 83). With SPH fuel it does worse: the fuel's loads carry the weakly
// compressible fluid's acoustic noise, which the linear extrapolation amplifies, and the fuelled
// scenes took 4.55 coupling iterations per step against 3.9 with the quadratic extrapolation of
// the motion. So the quadratic extrapolation is the default and the aerodynamic cases ask for
// the structure predictor.
#include "case/run_settings.hpp"

#include <sloshwing/motion.hpp>

#include <optional>

namespace sloshwing {

// The committed motion carried on over dt: at rest (constant), at its rates (linear) or at its
// rates and accelerations (quadratic). Not for Predictor::structure.
Motion extrapolate_motion(const Motion& committed, double dt, Predictor kind);

// The loads at the end of the coming step: linear in time through the committed loads and those
// of the step before (equal steps), or the committed loads when there is no step before.
Loads extrapolate_loads(const Loads& committed, const std::optional<Loads>& before);

}  // namespace sloshwing

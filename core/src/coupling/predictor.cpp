#include "coupling/predictor.hpp"

#include <stdexcept>

namespace sloshwing {

Motion extrapolate_motion(const Motion& c, double dt, Predictor kind) {
  Motion p = c;
  switch (kind) {
    case Predictor::constant: p.ax = p.ay = p.alpha = 0; return p;
    case Predictor::linear:
      p.x += dt * c.vx;
      p.y += dt * c.vy;
      p.theta += dt * c.omega;
      return p;
    case Predictor::quadratic: {
      const double k = 0.5 * dt * dt;
      p.x += dt * c.vx + k * c.ax;
      p.y += dt * c.vy + k * c.ay;
      p.theta += dt * c.omega + k * c.alpha;
      p.vx += dt * c.ax;
      p.vy += dt * c.ay;
      p.omega += dt * c.alpha;
      return p;
    }
    case Predictor::structure: break;
  }
  throw std::logic_error("extrapolate_motion: the structure predictor needs the structure");
}

Loads extrapolate_loads(const Loads& committed, const std::optional<Loads>& before) {
  if (!before) return committed;
  return {2 * committed.fx - before->fx, 2 * committed.fy - before->fy, 2 * committed.mz - before->mz};
}

}  // namespace sloshwing

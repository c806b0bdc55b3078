#include "coupling/acceleration.hpp"

#include "coupling/aitken.hpp"
#include "coupling/iqn_ils.hpp"

namespace sloshwing {
namespace {

// The structure's answer as the next guess.
class NoRelaxation : public Acceleration {
 public:
  MotionVector next(const MotionVector&, const MotionVector& r, const MotionVector&, const MotionVector&,
                    bool) override {
    return r;
  }
};

// guess + omega (result - guess), omega fixed.
class ConstantRelaxation : public Acceleration {
 public:
  explicit ConstantRelaxation(double omega) : omega_(omega) {}
  MotionVector next(const MotionVector& g, const MotionVector&, const MotionVector& residual, const MotionVector&,
                    bool) override {
    MotionVector out = g;
    for (int i = 0; i < Motion::size; ++i) out[i] += omega_ * residual[i];
    return out;
  }
  double omega() const override { return omega_; }

 private:
  double omega_;
};

}  // namespace

std::unique_ptr<Acceleration> make_acceleration(const CouplingSettings& s) {
  switch (s.relaxation) {
    case RelaxationKind::none: return std::make_unique<NoRelaxation>();
    case RelaxationKind::constant: return std::make_unique<ConstantRelaxation>(s.relaxation_factor);
    case RelaxationKind::aitken: return std::make_unique<Aitken>(s.relaxation_factor, s.aitken_carry_over);
    case RelaxationKind::iqn_ils:
      return std::make_unique<IqnIls>(s.relaxation_factor, static_cast<int>(s.iqn_reuse_steps));
  }
  return std::make_unique<NoRelaxation>();
}

double dot(const MotionVector& a, const MotionVector& b) {
  double s = 0;
  for (int i = 0; i < Motion::size; ++i) s += a[i] * b[i];
  return s;
}

MotionVector scaled(const MotionVector& v, const MotionVector& scale) {
  MotionVector s;
  for (int i = 0; i < Motion::size; ++i) s[i] = v[i] * scale[i];
  return s;
}

}  // namespace sloshwing

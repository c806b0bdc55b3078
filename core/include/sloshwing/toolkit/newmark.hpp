#pragma once
// Newmark-beta time integration of a small linear system  M q'' + C q' + K q = f(t).
// With gamma = 1/2, beta = 1/4 (average acceleration) it is second order, unconditionally stable
// and, without damping, conserves the discrete energy 1/2 q'^T M q' + 1/2 q^T K q exactly, which
// matters for aeroelastic stability predictions (energy lost acts as damping, energy gained as
// negative damping). A step is a pure function of the committed state, as the coupling interface
// requires of trial steps.
#include <sloshwing/state.hpp>

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshwing {

template <int N>
class NewmarkLinear {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;
  struct State {
    Vector q = Vector::Zero(), v = Vector::Zero(), a = Vector::Zero();
  };

  NewmarkLinear() = default;
  NewmarkLinear(const Matrix& mass, const Matrix& damping, const Matrix& stiffness, double gamma = 0.5,
                double beta = 0.25)
      : M_(mass), C_(damping), K_(stiffness), gamma_(gamma), beta_(beta) {}

  // The acceleration consistent with the equations of motion at (q, v) under force f.
  Vector acceleration(const Vector& q, const Vector& v, const Vector& f) const {
    return M_.ldlt().solve(f - C_ * v - K_ * q);
  }

  // State at t + dt from state s at t, with force f_end at t + dt.
  State step(const State& s, double dt, const Vector& f_end) const {
    const double b = beta_, g = gamma_;
    // Predictors: the parts of q and v at t + dt that do not depend on the new acceleration.
    const Vector q_pred = s.q + dt * s.v + (0.5 - b) * dt * dt * s.a;
    const Vector v_pred = s.v + (1.0 - g) * dt * s.a;
    const Matrix lhs = M_ + g * dt * C_ + b * dt * dt * K_;
    State n;
    n.a = lhs.ldlt().solve(f_end - C_ * v_pred - K_ * q_pred);
    n.q = q_pred + b * dt * dt * n.a;
    n.v = v_pred + g * dt * n.a;
    return n;
  }

  double energy(const State& s) const { return 0.5 * s.v.dot(M_ * s.v) + 0.5 * s.q.dot(K_ * s.q); }

  // A state in a plugin's restart record: arrays `prefix`q, `prefix`v and `prefix`a of N values
  // each, so that a structure built on this integrator saves and loads its committed state in one
  // line (the prefix keeps two integrators of one plugin apart). load() names the missing or
  // mis-sized array.
  static void save(StateStore& store, const State& s, const std::string& prefix = "") {
    auto values = [](const Vector& x) { return std::vector<double>(x.data(), x.data() + N); };
    store.put(prefix + "q", values(s.q));
    store.put(prefix + "v", values(s.v));
    store.put(prefix + "a", values(s.a));
  }
  static State load(const StateStore& store, const std::string& prefix = "") {
    auto vector = [&](const char* name) {
      return Vector(Eigen::Map<const Vector>(store.get(prefix + name, N).data()));
    };
    return State{vector("q"), vector("v"), vector("a")};
  }

  const Matrix& mass() const { return M_; }
  const Matrix& stiffness() const { return K_; }

 private:
  Matrix M_ = Matrix::Identity(), C_ = Matrix::Zero(), K_ = Matrix::Zero();
  double gamma_ = 0.5, beta_ = 0.25;
};

}  // namespace sloshwing

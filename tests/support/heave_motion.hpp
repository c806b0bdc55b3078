#pragma once
// The test structures that heave on one spring: their Newmark state as the body's vertical motion.
#include <sloshwing/motion.hpp>
#include <sloshwing/toolkit/newmark.hpp>

namespace sloshwing::test {

inline Motion heave_motion(const NewmarkLinear<1>::State& s) {
  Motion m;
  m.y = s.q(0);
  m.vy = s.v(0);
  m.ay = s.a(0);
  return m;
}

}  // namespace sloshwing::test

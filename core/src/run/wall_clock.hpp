#pragma once
// Wall-clock time of what the code does (runs, steps, each model's share), on the steady clock.
#include <chrono>

namespace sloshwing {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sloshwing

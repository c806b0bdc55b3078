#pragma once
// An unstable stop together with the part of the coupled run that raised it, so that the run can
// record who stopped it (io::StopRecord in the history) and a stopped run is reported as stopped
// rather than read as a response that grew.
#include <sloshwing/errors.hpp>

#include <string>
#include <utility>

namespace sloshwing {

class RunStopped : public Unstable {
 public:
  // by: "structure", "aerodynamics" or "fuel" (the plugin of that role), or "coupling" (the
  // scheduler's own checks: iterations that did not converge).
  RunStopped(std::string by, const std::string& what) : Unstable(what), by_(std::move(by)) {}
  const std::string& by() const { return by_; }

 private:
  std::string by_;
};

// Calls f(); an Unstable it throws that names no culprit yet is thrown again as stopped by `by`.
template <class F>
decltype(auto) attributed_to(const std::string& by, F&& f) {
  try {
    return f();
  } catch (const RunStopped&) { throw; } catch (const Unstable& e) {
    throw RunStopped(by, e.what());
  }
}

}  // namespace sloshwing

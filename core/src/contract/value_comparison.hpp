#pragma once
// What `sloshwing contract` compares: the values a plugin shows of its committed state (its
// scalars, the motion or loads it hands the coupling), by name, and the tolerance each check
// allows.
#include <sloshwing/motion.hpp>
#include <sloshwing/output.hpp>

#include <map>
#include <set>
#include <string>

namespace sloshwing::contract {

struct Tolerance {
  double relative = 0, absolute = 0;
};
// A trial repeated from the same committed state does the same arithmetic on the same numbers, so
// it gives the same bits; 1e-12 only spares a plugin whose sums run in some arbitrary order.
inline constexpr Tolerance same_trial{1e-12, 0.0};
// A restarted run, or one whose uncommitted trials were thrown away, goes on from bit-for-bit the
// same committed state: the same arithmetic again. The absolute floor spares values that are zero
// up to round-off (a moment of 1e-17 N m on a symmetric body).
inline constexpr Tolerance same_run{1e-12, 1e-14};
// On another number of threads a plugin may reduce its sums (a residual norm, a total force) in
// another order, which changes their last bits, and a few steps of a coupled run may grow that by
// some orders; 1e-9 of the value is far above such round-off and far below anything physical.
inline constexpr Tolerance other_threads{1e-9, 1e-14};

bool agree(double a, double b, Tolerance tol);

// %.17g: every bit of a double.
std::string number(double v);

// What one plugin shows of the committed state, by name: its scalars and what it hands the coupling.
using Values = std::map<std::string, double>;

// Collects a plugin's scalars; the names of those it reports as work counts (ScalarSink::add_work)
// also go to `work`, when given.
class ValueCollector final : public ScalarSink {
 public:
  explicit ValueCollector(Values& values, std::set<std::string>* work = nullptr) : values_(values), work_(work) {}
  void add(const std::string& name, double value) override { values_[name] = value; }
  void add_work(const std::string& name, double value) override {
    values_[name] = value;
    if (work_) work_->insert(name);
  }

 private:
  Values& values_;
  std::set<std::string>* work_;
};

// `v` without the names in `left_out`.
Values without(Values v, const std::set<std::string>& left_out);

Values motion_values(const Motion& m);
Values load_values(const Loads& l);

// The first value in which `got` differs from `expected` beyond `tol`, described with the runs'
// labels ("cl: restored 0.1, uninterrupted 0.2, relative difference 0.5"); empty when they agree.
std::string first_difference(const Values& expected, const Values& got, Tolerance tol,
                             const std::string& expected_label, const std::string& got_label);

}  // namespace sloshwing::contract

#include "contract/value_comparison.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace sloshwing::contract {

bool agree(double a, double b, Tolerance tol) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(a - b) <= std::max(tol.absolute, tol.relative * std::max(std::abs(a), std::abs(b)));
}

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

Values motion_values(const Motion& m) {
  static constexpr std::array<const char*, Motion::size> names{"x",     "y",  "theta", "vx",   "vy",
                                                               "omega", "ax", "ay",    "alpha"};
  const auto a = m.as_array();
  Values v;
  for (std::size_t i = 0; i < names.size(); ++i) v[std::string("motion.") + names[i]] = a[i];
  return v;
}

Values load_values(const Loads& l) { return {{"loads.fx", l.fx}, {"loads.fy", l.fy}, {"loads.mz", l.mz}}; }

std::string first_difference(const Values& expected, const Values& got, Tolerance tol,
                             const std::string& expected_label, const std::string& got_label) {
  for (const auto& [name, value] : expected) {
    const auto it = got.find(name);
    if (it == got.end())
      return name + ": given by the " + expected_label + " run, missing from the " + got_label + " one";
    if (agree(value, it->second, tol)) continue;
    const double scale = std::max(std::abs(value), std::abs(it->second));
    return name + ": " + got_label + " " + number(it->second) + ", " + expected_label + " " + number(value) +
           ", relative difference " + number(scale > 0 ? std::abs(it->second - value) / scale : NAN);
  }
  for (const auto& [name, value] : got)
    if (!expected.count(name))
      return name + " = " + number(value) + ": given by the " + got_label + " run only, not by the " + expected_label +
             " one";
  return {};
}

Values without(Values v, const std::set<std::string>& left_out) {
  for (const auto& name : left_out) v.erase(name);
  return v;
}

}  // namespace sloshwing::contract

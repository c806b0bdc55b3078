#include "sweep/sweep_grid.hpp"

#include <sloshwing/errors.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace sloshwing::sweep {
namespace {

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, c);) parts.push_back(part);
  return parts;
}

double parse_number(const std::string& text, const SourceLocation& where, const std::string& key) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) { used = 0; }
  if (used != text.size() || !std::isfinite(v))
    throw InputError(where, key, "'" + text + "' is not a finite number (expected start:stop:count)");
  return v;
}

}  // namespace

std::string format_value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return buffer;
}

SweepAxis parse_vary(const std::string& spec) {
  const SourceLocation where{"--vary " + spec, 0};
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw InputError(where, "", "expected table.key=start:stop:count or table.key=v1,v2,...");
  SweepAxis axis;
  axis.key = spec.substr(0, eq);
  if (axis.key.find('.') == std::string::npos)
    throw InputError(where, axis.key, "name the table too, e.g. structure.speed_index");
  const std::string range = spec.substr(eq + 1);
  const auto colon = split(range, ':');
  if (colon.size() == 3) {
    const double start = parse_number(colon[0], where, axis.key), stop = parse_number(colon[1], where, axis.key);
    const double count = parse_number(colon[2], where, axis.key);
    if (count < 1 || count != std::floor(count) || count > 100000)
      throw InputError(where, axis.key, "the count must be a whole number from 1 to 100000");
    const int n = int(count);
    for (int i = 0; i < n; ++i)
      axis.values.push_back(format_value(n == 1 ? start : start + (stop - start) * double(i) / double(n - 1)));
    return axis;
  }
  if (colon.size() != 1) throw InputError(where, axis.key, "expected start:stop:count");
  for (const auto& v : split(range, ','))
    if (!v.empty()) axis.values.push_back(v);
  if (axis.values.empty()) throw InputError(where, axis.key, "no values");
  return axis;
}

std::vector<SweepPoint> cartesian_grid(const std::vector<SweepAxis>& axes) {
  std::vector<SweepPoint> points;
  if (axes.empty()) return points;
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  for (std::size_t i = 0; i < total; ++i) {
    SweepPoint p;
    p.index = int(i);
    std::size_t rest = i;
    std::vector<std::pair<std::string, std::string>> reversed;
    for (std::size_t k = axes.size(); k-- > 0;) {
      const auto& a = axes[k];
      reversed.emplace_back(a.key, a.values[rest % a.values.size()]);
      rest /= a.values.size();
    }
    p.assignments.assign(reversed.rbegin(), reversed.rend());
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace sloshwing::sweep

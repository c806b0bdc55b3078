#pragma once
// A plugin's state for restart files: named arrays of doubles and integers. The core stores them
// in the restart file exactly (bit for bit) and hands them back to load_state().
#include <sloshwing/errors.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sloshwing {

class StateStore {
 public:
  void put(const std::string& name, std::vector<double> values) { reals_[name] = std::move(values); }
  void put_integers(const std::string& name, std::vector<std::int64_t> values) { integers_[name] = std::move(values); }

  const std::vector<double>& get(const std::string& name) const {
    auto it = reals_.find(name);
    if (it == reals_.end()) throw InputError("restart state has no array '" + name + "'");
    return it->second;
  }
  const std::vector<std::int64_t>& get_integers(const std::string& name) const {
    auto it = integers_.find(name);
    if (it == integers_.end()) throw InputError("restart state has no integer array '" + name + "'");
    return it->second;
  }
  // Whether an array of doubles of this name was stored: state added in a later version of a
  // plugin, which an older restart file lacks.
  bool has(const std::string& name) const { return reals_.count(name) > 0; }
  // get(name) that also checks the length, for fixed-size state.
  const std::vector<double>& get(const std::string& name, std::size_t expected_size) const {
    const auto& v = get(name);
    if (v.size() != expected_size)
      throw InputError("restart state array '" + name + "' has " + std::to_string(v.size()) + " values, expected " +
                       std::to_string(expected_size));
    return v;
  }

  const std::map<std::string, std::vector<double>>& reals() const { return reals_; }
  const std::map<std::string, std::vector<std::int64_t>>& integers() const { return integers_; }

 private:
  std::map<std::string, std::vector<double>> reals_;
  std::map<std::string, std::vector<std::int64_t>> integers_;
};

}  // namespace sloshwing

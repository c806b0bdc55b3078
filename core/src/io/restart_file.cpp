#include "restart_file.hpp"

#include "hdf5_handle.hpp"

#include <sloshwing/errors.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace sloshwing::io {

namespace {

std::vector<double> loads_vector(const Loads& l) { return {l.fx, l.fy, l.mz}; }

void check_name(const std::string& kind, const std::string& name, const std::filesystem::path& path) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::runtime_error("restart file '" + path.string() + "': " + kind + " '" + name +
                             "' cannot be stored (it must be non-empty, not '.', without '/')");
}

// Pushes a closed file's data to disk, so that the rename below never publishes a file whose
// contents are still only in the page cache. Best effort for the directory.
void sync_to_disk(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw std::system_error(err, std::generic_category(), "cannot sync restart file '" + file.string() + "'");
  }
  ::close(fd);
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void write_contents(hid_t file, const RestartData& data, const std::filesystem::path& path) {
  {
    Handle root = open_group(file, "/");
    write_string_attribute(root.get(), "format", restart_format);
    write_string_attribute(root.get(), "case_text", data.case_text);
  }
  write_scalar(file, "step", static_cast<std::int64_t>(data.step));
  write_scalar(file, "t", data.t);
  const auto m = data.motion.as_array();
  write_vector(file, "motion", std::vector<double>(m.begin(), m.end()));
  write_vector(file, "loads", loads_vector(data.loads));
  write_scalar(file, "relaxation", data.relaxation);
  if (data.previous_loads) write_vector(file, "previous_loads", loads_vector(*data.previous_loads));
  if (!data.relaxation_columns.empty()) write_vector(file, "relaxation_columns", data.relaxation_columns);
  if (!data.fuel_estimates.empty()) write_vector(file, "fuel_estimates", data.fuel_estimates);
  {
    Handle g = create_group(file, "role_loads");
    for (const auto& [role, l] : data.role_loads) {
      check_name("load role", role, path);
      write_vector(g.get(), role, loads_vector(l));
    }
  }
  {
    Handle g = create_group(file, "plugins");
    for (const auto& [role, name] : data.plugins) write_string_attribute(g.get(), role, name);
  }
  Handle states = create_group(file, "states");
  for (const auto& [role, store] : data.states) {
    check_name("state role", role, path);
    Handle r = create_group(states.get(), role);
    Handle reals = create_group(r.get(), "reals");
    for (const auto& [name, values] : store.reals()) {
      check_name("state array", name, path);
      write_vector(reals.get(), name, values);
    }
    Handle integers = create_group(r.get(), "integers");
    for (const auto& [name, values] : store.integers()) {
      check_name("state integer array", name, path);
      write_vector(integers.get(), name, values);
    }
  }
}

Loads read_loads(hid_t loc, const std::string& name, const std::filesystem::path& path) {
  const auto v = read_doubles(loc, name);
  if (v.size() != 3)
    throw Hdf5Error("restart file '" + path.string() + "': dataset '" + name + "' has " + std::to_string(v.size()) +
                    " values, expected 3 (fx fy mz)");
  return {v[0], v[1], v[2]};
}

}  // namespace

void write_restart(const std::filesystem::path& path, const RestartData& data) {
  silence_hdf5_errors();
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  try {
    Handle file = create_file(tmp);
    write_contents(file.get(), data, path);
    file.close("/", tmp.string());  // every other handle is closed, so this writes and closes the file
    sync_to_disk(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
      throw std::runtime_error("cannot rename restart file '" + tmp.string() + "' to '" + path.string() +
                               "': " + ec.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

namespace {

RestartData read_restart_contents(const std::filesystem::path& path) {
  const std::string where = "restart file '" + path.string() + "'";
  Handle file = open_file(path, false);
  const hid_t f = file.get();
  RestartData data;
  {
    Handle root = open_group(f, "/");
    if (!attribute_exists(root.get(), "format"))
      throw InputError(where + " is not a sloshwing restart file (it has no attribute 'format' on '/')");
    const std::string format = read_string_attribute(root.get(), "format");
    if (format != restart_format)
      throw InputError(where + " is not a sloshwing restart file: its format is '" + format + "', expected '" +
                       restart_format + "'");
    data.case_text = read_string_attribute(root.get(), "case_text");
  }
  data.step = static_cast<long>(read_int64_scalar(f, "step"));
  data.t = read_double_scalar(f, "t");
  {
    const auto m = read_doubles(f, "motion");
    if (m.size() != Motion::size)
      throw Hdf5Error(where + ": dataset '/motion' has " + std::to_string(m.size()) + " values, expected 9");
    std::array<double, Motion::size> a{};
    std::copy(m.begin(), m.end(), a.begin());
    data.motion = Motion::from_array(a);
  }
  data.loads = read_loads(f, "loads", path);
  if (link_exists(f, "relaxation")) data.relaxation = read_double_scalar(f, "relaxation");
  if (link_exists(f, "previous_loads")) data.previous_loads = read_loads(f, "previous_loads", path);
  if (link_exists(f, "relaxation_columns")) data.relaxation_columns = read_doubles(f, "relaxation_columns");
  if (link_exists(f, "fuel_estimates")) data.fuel_estimates = read_doubles(f, "fuel_estimates");
  {
    Handle g = open_group(f, "role_loads");
    for (const auto& role : child_names(g.get())) data.role_loads[role] = read_loads(g.get(), role, path);
  }
  {
    Handle g = open_group(f, "plugins");
    for (const auto& role : attribute_names(g.get())) data.plugins[role] = read_string_attribute(g.get(), role);
  }
  Handle states = open_group(f, "states");
  for (const auto& role : child_names(states.get())) {
    Handle r = open_group(states.get(), role);
    StateStore& store = data.states[role];
    Handle reals = open_group(r.get(), "reals");
    for (const auto& name : child_names(reals.get())) store.put(name, read_doubles(reals.get(), name));
    Handle integers = open_group(r.get(), "integers");
    for (const auto& name : child_names(integers.get())) store.put_integers(name, read_int64s(integers.get(), name));
  }
  return data;
}

}  // namespace

RestartData read_restart(const std::filesystem::path& path) {
  return read_user_file(path, "restart file", [&] { return read_restart_contents(path); });
}

void check_restart_plugins(const RestartData& data, const std::map<std::string, std::string>& current,
                           const std::filesystem::path& path) {
  const std::string where = "restart file '" + path.string() + "'";
  for (const auto& [role, name] : data.plugins) {
    auto it = current.find(role);
    if (it == current.end())
      throw InputError(where + " was written with plugin '" + name + "' as role '" + role +
                       "', which the case does not have");
    if (it->second != name)
      throw InputError(where + " was written with plugin '" + name + "' as role '" + role + "', but the case uses '" +
                       it->second + "'");
  }
  for (const auto& [role, name] : current)
    if (!data.plugins.count(role))
      throw InputError(where + " has no plugin for role '" + role + "' (the case uses '" + name + "')");
}

}  // namespace sloshwing::io

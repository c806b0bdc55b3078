#pragma once
// Finds plugins by name on a search path and makes their objects. A plugin is a shared library
// libsloshwing_<name>.so exporting the four functions of SLOSHWING_PLUGIN (handshake, create,
// destroy, keys); its handshake is checked before any of its C++ code runs, and every object it
// makes holds the library loaded until the object is gone.
#include <sloshwing/plugin.hpp>

#include <sloshwing/keys.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing {

struct PluginInfo {
  std::string name;
  Role role = Role::structure;
  std::string version;
  std::filesystem::path path;
  std::string problem;  // why it cannot be used; empty when it can
};

class PluginLoader {
 public:
  explicit PluginLoader(std::vector<std::filesystem::path> search_path);

  // The standard search path, in order: the case file's plugin_path, $SLOSHWING_PLUGIN_PATH, the
  // build tree (next to the executable) and the install tree.
  static std::vector<std::filesystem::path> standard_search_path(const std::vector<std::filesystem::path>& first);

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  // Every library on the search path that looks like a plugin, with its handshake read.
  std::vector<PluginInfo> discover() const;

  // Makes plugin `name`, which must have role `role`. Throws PluginError with what was searched
  // and what was found.
  std::shared_ptr<Plugin> create(const std::string& name, Role role) const;

  // The keys a plugin that discover() found declares (its class's static keys(),
  // sloshwing/keys.hpp); empty when it declares none. Throws PluginError when it cannot be used.
  static std::optional<KeyList> keys(const PluginInfo& plugin);

 private:
  std::vector<std::filesystem::path> search_path_;
};

// The file name a plugin called `name` has.
std::string plugin_file_name(const std::string& name);

}  // namespace sloshwing

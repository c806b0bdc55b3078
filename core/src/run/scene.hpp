#pragma once
// A scene: the case file read, its settings validated, and the plugins it names loaded and
// configured. `sloshwing check` stops here; `sloshwing run` goes on to run it.
#include "case/case_file.hpp"
#include "case/run_settings.hpp"
#include "coupling/scheduler.hpp"
#include "plugins/plugin_loader.hpp"
#include "run/logging.hpp"

#include <sloshwing/mass.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sloshwing {

struct SceneOptions {
  std::filesystem::path case_path;
  std::vector<std::string> overrides;              // "table.key=value"
  std::vector<std::filesystem::path> plugin_path;  // searched before all others
  double memory_limit_gb = 0;                      // --memory-limit; 0: the case's, else the machine's
};

struct LoadedPlugin {
  Role role;
  std::string name;
  PluginInfo info;
  std::shared_ptr<Plugin> object;
  // "fuel plugin 'fuel_sph'", for messages.
  std::string who() const { return std::string(role_name(role)) + " plugin '" + name + "'"; }
};

struct Scene {
  CaseFile case_file;
  RunSettings settings;
  std::vector<std::unique_ptr<PluginLog>> logs;  // outlive the plugins that point at them
  std::vector<LoadedPlugin> plugins;             // structure first
  std::vector<MassProperties> fuel_at_rest;      // per fuel plugin, as handed to the structure

  std::shared_ptr<Structure> structure() const;
  std::vector<CoupledLoadModel> load_models() const;
  const LoadedPlugin* plugin(Role role) const;

  ~Scene();  // plugins go before their logs
};

// Reads the case, applies overrides, loads and configures every plugin it names and rejects keys
// no one asked for. Throws InputError or PluginError.
std::unique_ptr<Scene> load_scene(const SceneOptions& options);

// The case's structure alone, configured (nothing initialised, no fuel handed to it), for tools
// that ask a structure about itself: `sloshwing flutter` (Structure::linear_section). The case
// needs no [simulation] table. Throws InputError or PluginError.
std::unique_ptr<Scene> load_structure(CaseFile case_file, const std::vector<std::filesystem::path>& plugin_path);

// Where cached files (grids, tables) go: $SLOSHWING_CACHE_DIR, else $XDG_CACHE_HOME/sloshwing,
// else ~/.cache/sloshwing.
std::filesystem::path cache_directory();

}  // namespace sloshwing

#include "run/scene.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>

namespace sloshwing {

Scene::~Scene() { plugins.clear(); }

std::shared_ptr<Structure> Scene::structure() const {
  return std::dynamic_pointer_cast<Structure>(plugins.front().object);
}

std::vector<CoupledLoadModel> Scene::load_models() const {
  std::vector<CoupledLoadModel> models;
  std::size_t fuels = 0;
  for (const auto& p : plugins) {
    if (p.role == Role::structure) continue;
    CoupledLoadModel m{p.role, p.name, std::dynamic_pointer_cast<LoadModel>(p.object)};
    if (p.role == Role::fuel && fuels < fuel_at_rest.size()) m.at_rest = fuel_at_rest[fuels++];
    m.gravity = settings.reference.gravity;
    models.push_back(std::move(m));
  }
  return models;
}

const LoadedPlugin* Scene::plugin(Role role) const {
  for (const auto& p : plugins)
    if (p.role == role) return &p;
  return nullptr;
}

std::filesystem::path cache_directory() {
  if (const char* d = std::getenv("SLOSHWING_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::filesystem::path(d) / "sloshwing";
  if (const char* d = std::getenv("HOME"); d && *d) return std::filesystem::path(d) / ".cache" / "sloshwing";
  return std::filesystem::temp_directory_path() / "sloshwing-cache";
}

namespace {

// Every fuel plugin's fuel at rest goes to the structure (Structure::carry_fuel) before anything
// is initialised; a fuel plugin that does not report it is passed on as unknown (NaN mass).
void hand_fuel_to_structure(Scene& scene) {
  std::vector<MassProperties> fuel;
  for (const auto& p : scene.plugins) {
    if (p.role != Role::fuel) continue;
    try {
      fuel.push_back(std::dynamic_pointer_cast<Fuel>(p.object)->mass_at_rest());
    } catch (const NotProvided&) { fuel.push_back(MassProperties{NAN, 0, 0, 0, 0}); }
  }
  scene.fuel_at_rest = fuel;
  const LoadedPlugin& s = scene.plugins.front();
  try {
    scene.structure()->carry_fuel(fuel);
  } catch (const InputError& e) {
    throw InputError(e);  // a core-made copy, as in configure
  } catch (const std::exception& e) {
    throw PluginError("structure plugin '" + s.name + "' (" + s.info.path.string() +
                      ") failed in carry_fuel: " + e.what());
  }
}

// A plugin that declares its keys (keys.hpp) must have read no other: its list is what
// `sloshwing plugins --keys` and the tables of docs/case-files.md show, so a key missing from it is a defect of
// the plugin, reported as a plugin error naming it, rather than left to drift.
void check_keys_declared(const PluginInfo& plugin, const RoleSelection& selection, const std::string& who) {
  const std::optional<KeyList> declared = PluginLoader::keys(plugin);
  if (!declared) return;
  std::set<std::string> names;
  for (const KeyInfo& k : *declared) {
    names.insert(k.name);
    for (auto dot = k.name.find('.'); dot != std::string::npos; dot = k.name.find('.', dot + 1))
      names.insert(k.name.substr(0, dot));  // the sub-tables it lies in
  }
  for (const std::string& key : selection.table->asked_keys())
    if (key != "plugin" && key != selection.plugin && !names.count(key))
      throw PluginError(who + " read the key '" + key + "', which its key list (keys()) does not declare");
}

// Loads the plugin a role table names, configures it and rejects the keys it did not ask for.
void add_plugin(Scene& scene, const PluginLoader& loader, const std::map<std::string, PluginInfo>& infos,
                const RoleSelection& selection, const ReferenceScales& reference, double memory_limit_bytes) {
  const std::string role = role_name(selection.role);
  std::shared_ptr<Plugin> object;
  try {
    object = loader.create(selection.plugin, selection.role);
  } catch (const PluginError& e) {
    // Name the case-file line that asked for the plugin.
    throw InputError(selection.table->where("plugin"), "[" + role + "] plugin", e.what());
  }
  const auto info = infos.find(selection.plugin);
  const PluginInfo found = info == infos.end() ? PluginInfo{} : info->second;
  scene.logs.push_back(std::make_unique<PluginLog>(role + " " + selection.plugin));
  Context context;
  context.plugin_name = selection.plugin;
  context.reference = reference;
  context.log = scene.logs.back().get();
  context.cache_dir = cache_directory().string();
  context.case_dir = scene.case_file.directory().string();
  context.memory_limit_bytes = memory_limit_bytes;
  const std::string who = role + " plugin '" + selection.plugin + "' (" + found.path.string() + ")";
  // The plugin's own sub-table (Params::model_table), made here when the case has none.
  if (!selection.table->has(selection.plugin)) {
    const SourceLocation& where = selection.table->where();
    scene.case_file.root.table_for_update(role, where).table_for_update(selection.plugin, where);
  }
  try {
    object->configure(*selection.table, context);
  } catch (const InputError& e) {
    throw InputError(e);  // a core-made copy: the plugin's object must not outlive its library
  } catch (const std::exception& e) { throw PluginError(who + " failed in configure: " + e.what()); } catch (...) {
    throw PluginError(who + " failed in configure (unknown exception)");
  }
  // The sub-tables of the role's other plugins hold their settings for a swap of the plugin line.
  for (const auto& [key, entry] : selection.table->entries())
    if (const auto other = infos.find(key); other != infos.end() && key != selection.plugin &&
                                            other->second.role == selection.role &&
                                            std::holds_alternative<std::shared_ptr<Params>>(entry.value))
      selection.table->set_aside(key);
  selection.table->reject_unused(who);
  check_keys_declared(found, selection, who);
  scene.plugins.push_back({selection.role, selection.plugin, found, object});
}

PluginLoader loader_for(std::vector<std::filesystem::path> first, const std::vector<std::filesystem::path>& from_case,
                        std::map<std::string, PluginInfo>& infos) {
  first.insert(first.end(), from_case.begin(), from_case.end());
  PluginLoader loader(PluginLoader::standard_search_path(first));
  for (const auto& info : loader.discover()) infos[info.name] = info;
  return loader;
}

}  // namespace

std::unique_ptr<Scene> load_scene(const SceneOptions& options) {
  auto scene = std::make_unique<Scene>();
  scene->case_file = read_case_file(options.case_path);
  for (const auto& o : options.overrides) apply_override(scene->case_file, o);
  scene->settings = read_run_settings(scene->case_file);
  // The plugins' memory limit (Context::memory_limit_bytes): the command line's wins over the case's.
  const double limit_gb =
      options.memory_limit_gb > 0 ? options.memory_limit_gb : scene->settings.simulation.memory_limit_gb;
  const double limit_bytes = limit_gb * 1024.0 * 1024.0 * 1024.0;  // 0: none given, the machine's (memory_limit.hpp)

  std::map<std::string, PluginInfo> infos;
  const PluginLoader loader = loader_for(options.plugin_path, scene->settings.plugin_path, infos);
  for (const auto& selection : scene->settings.roles)
    add_plugin(*scene, loader, infos, selection, scene->settings.reference, limit_bytes);
  hand_fuel_to_structure(*scene);
  return scene;
}

std::unique_ptr<Scene> load_structure(CaseFile case_file, const std::vector<std::filesystem::path>& plugin_path) {
  auto scene = std::make_unique<Scene>();
  scene->case_file = std::move(case_file);
  const CaseFile& c = scene->case_file;
  scene->settings.reference = read_reference(c.table("reference"), c);
  scene->settings.roles = {read_roles(c).front()};
  scene->settings.plugin_path = read_plugin_path(c);
  std::map<std::string, PluginInfo> infos;
  const PluginLoader loader = loader_for(plugin_path, scene->settings.plugin_path, infos);
  add_plugin(*scene, loader, infos, scene->settings.roles.front(), scene->settings.reference, 0);
  return scene;
}

}  // namespace sloshwing

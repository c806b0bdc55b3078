#include "plugins/plugin_loader.hpp"

#include <sloshwing/export.hpp>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <set>

namespace sloshwing {
namespace {

namespace fs = std::filesystem;
using Library = boost::dll::shared_library;
using HandshakeFn = const sloshwing_handshake*();
using CreateFn = Plugin*();
using DestroyFn = void(Plugin*);

constexpr const char* prefix = "libsloshwing_";
constexpr const char* suffix = ".so";

bool valid_name(const std::string& name) {
  static const std::regex pattern("[a-z][a-z0-9_]*");
  return std::regex_match(name, pattern);
}

// What is wrong with a handshake, or "" if the plugin is compatible with this core.
std::string handshake_problem(const sloshwing_handshake& h, const std::string& expected_name) {
  const sloshwing_handshake ours = make_handshake(Role::structure, "", "");
  auto mismatch = [](const std::string& what, const std::string& theirs, const std::string& mine) {
    return what + " differs: plugin has " + theirs + ", this core has " + mine +
           "; rebuild the plugin against this SDK";
  };
  if (h.sdk_major != ours.sdk_major || h.sdk_minor != ours.sdk_minor)
    return mismatch("SDK version", std::to_string(h.sdk_major) + "." + std::to_string(h.sdk_minor),
                    std::to_string(ours.sdk_major) + "." + std::to_string(ours.sdk_minor));
  if (h.sizeof_motion != ours.sizeof_motion || h.alignof_motion != ours.alignof_motion ||
      h.sizeof_loads != ours.sizeof_loads || h.alignof_loads != ours.alignof_loads ||
      h.sizeof_step != ours.sizeof_step || h.sizeof_params != ours.sizeof_params)
    return mismatch("layout of the exchanged structs", "a different layout", "the SDK's");
  if (!h.compiler || std::string(h.compiler) != ours.compiler)
    return mismatch("compiler", h.compiler ? h.compiler : "(none)", ours.compiler);
  if (h.role < 0 || h.role > 2) return "handshake names an unknown role " + std::to_string(h.role);
  if (!h.name || expected_name != h.name)
    return std::string("handshake names plugin '") + (h.name ? h.name : "") + "' but the file is for '" +
           expected_name + "'";
  return "";
}

std::string name_from_file(const fs::path& p) {
  const std::string f = p.filename().string();
  if (f.rfind(prefix, 0) != 0 || f.size() <= std::string(prefix).size() + 3 || f.compare(f.size() - 3, 3, suffix) != 0)
    return "";
  return f.substr(std::string(prefix).size(), f.size() - std::string(prefix).size() - 3);
}

struct Opened {
  std::shared_ptr<Library> library;
  PluginInfo info;
};

Opened open(const fs::path& path, const std::string& name) {
  Opened o;
  o.info.name = name;
  o.info.path = path;
  try {
    o.library = std::make_shared<Library>(boost::dll::fs::path(path.string()),
                                          boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    o.info.problem = std::string("cannot be loaded: ") + e.what();
    return o;
  }
  if (!o.library->has("sloshwing_plugin_handshake") || !o.library->has("sloshwing_plugin_create") ||
      !o.library->has("sloshwing_plugin_destroy")) {
    o.info.problem = "is not a sloshwing plugin (no SLOSHWING_PLUGIN exports)";
    return o;
  }
  const sloshwing_handshake* h = o.library->get<HandshakeFn>("sloshwing_plugin_handshake")();
  if (!h) {
    o.info.problem = "handshake returned nothing";
    return o;
  }
  o.info.problem = handshake_problem(*h, name);
  if (o.info.problem.empty()) {
    o.info.role = static_cast<Role>(h->role);
    o.info.version = h->version ? h->version : "";
  }
  return o;
}

}  // namespace

std::string plugin_file_name(const std::string& name) { return prefix + name + suffix; }

PluginLoader::PluginLoader(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {}

std::vector<fs::path> PluginLoader::standard_search_path(const std::vector<fs::path>& first) {
  std::vector<fs::path> path = first;
  if (const char* env = std::getenv("SLOSHWING_PLUGIN_PATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      const auto end = s.find(':', start);
      const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!part.empty()) path.push_back(fs::absolute(part));
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  const fs::path exe_dir = fs::path(boost::dll::program_location().string()).parent_path();
  path.push_back(exe_dir.parent_path() / "plugins");                        // build tree: bin/ and plugins/
  path.push_back(exe_dir.parent_path() / "lib" / "sloshwing" / "plugins");  // install tree
  // Keep the first of duplicate directories so that the order stays the user's.
  std::vector<fs::path> unique;
  std::set<fs::path> seen;
  for (auto& p : path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(p, ec);
    if (ec) canonical = p;
    if (seen.insert(canonical).second) unique.push_back(canonical);
  }
  return unique;
}

std::vector<PluginInfo> PluginLoader::discover() const {
  std::vector<PluginInfo> found;
  std::set<std::string> names;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string name = name_from_file(file);
      if (name.empty() || !names.insert(name).second) continue;  // an earlier directory wins
      found.push_back(open(file, name).info);
    }
  }
  return found;
}

std::shared_ptr<Plugin> PluginLoader::create(const std::string& name, Role role) const {
  if (!valid_name(name))
    throw PluginError("'" + name +
                      "' is not a plugin name: a name is lower-case letters, digits and '_' "
                      "(not a path; put directories on the plugin search path instead)");
  fs::path file;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (fs::exists(dir / plugin_file_name(name), ec)) {
      file = dir / plugin_file_name(name);
      break;
    }
  }
  if (file.empty()) {
    std::vector<std::string> dirs, available, names;
    for (const auto& d : search_path_) dirs.push_back(d.string());
    for (const auto& info : discover()) {
      names.push_back(info.name);
      if (info.problem.empty() && info.role == role) available.push_back(info.name);
    }
    throw PluginError("plugin '" + name + "' not found" + detail::did_you_mean(name, names) +
                      ". Searched: " + detail::join(dirs) + ". Available " + role_name(role) +
                      " plugins: " + (available.empty() ? "none" : detail::join(available)));
  }
  Opened o = open(file, name);
  // "plugin 'foo' (/dir/libsloshwing_foo.so)": every failure from here on names the file, so that
  // a user with two builds on the search path knows which one failed.
  const std::string who = "plugin '" + name + "' (" + file.string() + ")";
  if (!o.info.problem.empty()) throw PluginError(who + " " + o.info.problem);
  if (o.info.role != role)
    throw PluginError(who + " is a " + role_name(o.info.role) + " plugin, but the case uses it as " + role_name(role));

  auto create_fn = o.library->get<CreateFn>("sloshwing_plugin_create");
  auto destroy_fn = o.library->get<DestroyFn>("sloshwing_plugin_destroy");
  Plugin* raw = nullptr;
  try {
    raw = create_fn();
  } catch (const std::exception& e) { throw PluginError(who + " failed to start: " + e.what()); } catch (...) {
    throw PluginError(who + " failed to start (unknown exception)");
  }
  if (!raw) throw PluginError(who + " made no object");
  // The deleter owns the library: the object's code stays mapped until the object is destroyed.
  std::shared_ptr<Library> library = o.library;
  std::shared_ptr<Plugin> object(raw, [library, destroy_fn](Plugin* p) { destroy_fn(p); });
  const bool role_ok = (role == Role::structure && dynamic_cast<Structure*>(raw)) ||
                       (role == Role::aerodynamics && dynamic_cast<Aerodynamics*>(raw)) ||
                       (role == Role::fuel && dynamic_cast<Fuel*>(raw));
  if (!role_ok) throw PluginError(who + " made an object that is not a " + std::string(role_name(role)));
  return object;
}

std::optional<KeyList> PluginLoader::keys(const PluginInfo& plugin) {
  const std::string who = "plugin '" + plugin.name + "' (" + plugin.path.string() + ")";
  if (!plugin.problem.empty()) throw PluginError(who + " " + plugin.problem);
  Opened o = open(plugin.path, plugin.name);
  if (!o.info.problem.empty()) throw PluginError(who + " " + o.info.problem);
  if (!o.library->has("sloshwing_plugin_keys")) return std::nullopt;  // built before keys were declared
  using KeysFn = bool(KeyList*);
  KeyList list;
  if (!o.library->get<KeysFn>("sloshwing_plugin_keys")(&list)) return std::nullopt;
  return list;
}

}  // namespace sloshwing

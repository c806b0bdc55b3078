#include "cli/plugin_keys_command.hpp"

#include <sloshwing/detail/suggest.hpp>
#include <sloshwing/errors.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace sloshwing::cli {
namespace {

std::string code(const std::string& s) { return s.empty() ? "" : "`" + s + "`"; }

}  // namespace

std::string keys_markdown(const KeyList& keys) {
  std::string out = "| key | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyInfo& k : keys)
    out += "| " + code(k.name) + " | " + k.type + " | " + (k.default_value.empty() ? "required" : k.default_value) +
           " | " + k.range + " | " + k.unit + " | " + k.doc + " |\n";
  return out;
}

int print_plugin_keys(const PluginLoader& loader, const std::string& name, bool markdown) {
  std::vector<std::string> names;
  for (const PluginInfo& info : loader.discover()) {
    names.push_back(info.name);
    if (info.name != name) continue;
    const auto keys = PluginLoader::keys(info);
    if (!keys) {
      std::printf("plugin '%s' (%s) declares no keys (no static keys() in its class)\n", name.c_str(),
                  info.path.c_str());
      return 2;
    }
    if (markdown) {
      std::fputs(keys_markdown(*keys).c_str(), stdout);
      return 0;
    }
    std::printf("keys of %s plugin '%s' (%s):\n", role_name(info.role), name.c_str(), info.path.c_str());
    std::size_t width = 3;
    for (const KeyInfo& k : *keys) width = std::max(width, k.name.size());
    std::printf("  %-*s  %-10s  %-14s  %-16s  %-7s  %s\n", int(width), "key", "type", "default", "range", "unit",
                "meaning");
    for (const KeyInfo& k : *keys) {
      std::printf("  %-*s  %-10s  %-14s  %-16s  %-7s  %s\n", int(width), k.name.c_str(), k.type.c_str(),
                  k.default_value.empty() ? "required" : k.default_value.c_str(), k.range.c_str(), k.unit.c_str(),
                  k.doc.c_str());
    }
    return 0;
  }
  throw PluginError("plugin '" + name + "' not found" + detail::did_you_mean(name, names) +
                    "; available: " + detail::join(names));
}

}  // namespace sloshwing::cli

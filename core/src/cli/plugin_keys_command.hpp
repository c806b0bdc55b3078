#pragma once
// `sloshwing plugins --keys NAME`: the keys a plugin declares (sloshwing/keys.hpp), as a text
// table or, with --markdown, as the Markdown table docs/case-files.md carries for it (a test compares
// the two, so the documented tables cannot drift from the code).
#include "plugins/plugin_loader.hpp"

#include <sloshwing/keys.hpp>

#include <string>

namespace sloshwing::cli {

// | key | type | default | range | unit | meaning |, one row per key; required keys say so. Keys are
// set as code; defaults as declared (a value or a phrase).
std::string keys_markdown(const KeyList& keys);

// Prints plugin `name`'s keys. Throws PluginError when it is not on the search path; returns 0,
// or 2 when the plugin declares no keys.
int print_plugin_keys(const PluginLoader& loader, const std::string& name, bool markdown);

}  // namespace sloshwing::cli

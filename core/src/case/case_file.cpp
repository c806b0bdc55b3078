#include "case/case_file.hpp"

#include <fstream>
#include <sstream>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

namespace sloshwing {
namespace {

SourceLocation location_of(const toml::node& node, const std::string& file) {
  return SourceLocation{file, static_cast<int>(node.source().begin.line)};
}

Value convert(const toml::node& node, const std::string& key, const std::string& table_name, const std::string& file);

std::shared_ptr<Params> convert_table(const toml::table& table, const std::string& name, const std::string& file) {
  auto params = std::make_shared<Params>(name, location_of(table, file));
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    params->set(k, convert(node, k, name, file), location_of(node, file));
  }
  return params;
}

Value convert(const toml::node& node, const std::string& key, const std::string& table_name, const std::string& file) {
  const std::string label = table_name.empty() ? key : "[" + table_name + "] " + key;
  auto fail = [&](const std::string& what) { return InputError(location_of(node, file), label, what); };
  if (auto v = node.as_boolean()) return v->get();
  if (auto v = node.as_integer()) return static_cast<std::int64_t>(v->get());
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_string()) return v->get();
  if (auto t = node.as_table()) return convert_table(*t, table_name.empty() ? key : table_name + "." + key, file);
  if (auto a = node.as_array()) {
    auto number = [&](const toml::node& n) -> double {
      if (auto i = n.as_integer()) return static_cast<double>(i->get());
      if (auto f = n.as_floating_point()) return f->get();
      throw fail("arrays may hold numbers or arrays of numbers only");
    };
    if (a->empty() || !a->front().is_array()) {
      std::vector<double> out;
      for (const auto& n : *a) out.push_back(number(n));
      return out;
    }
    std::vector<std::vector<double>> rows;
    for (const auto& n : *a) {
      auto row = n.as_array();
      if (!row) throw fail("an array of arrays must hold only arrays");
      std::vector<double> r;
      for (const auto& x : *row) r.push_back(number(x));
      rows.push_back(std::move(r));
    }
    return rows;
  }
  throw fail("dates and times are not valid values here");
}

void check_top_level(const CaseFile& c) {
  const auto& valid = top_level_names();
  for (const auto& [key, entry] : c.root.entries()) {
    bool known = false;
    for (const auto& v : valid) known = known || v == key;
    if (!known)
      throw InputError(entry.where, key,
                       "unknown table or key" + detail::did_you_mean(key, valid) +
                           "; valid top-level names: " + detail::join(valid));
    const bool is_table = std::holds_alternative<std::shared_ptr<Params>>(entry.value);
    if (key != "plugin_path" && !is_table) throw InputError(entry.where, key, "must be a table, written [" + key + "]");
  }
}

}  // namespace

const std::vector<std::string>& top_level_names() {
  static const std::vector<std::string> names{"simulation",   "reference", "coupling",   "structure",
                                              "aerodynamics", "fuel",      "plugin_path"};
  return names;
}

const Params* CaseFile::table(const std::string& name) const {
  auto it = root.entries().find(name);
  if (it == root.entries().end()) return nullptr;
  const auto* p = std::get_if<std::shared_ptr<Params>>(&it->second.value);
  return p ? p->get() : nullptr;
}

std::filesystem::path CaseFile::directory() const {
  auto dir = std::filesystem::absolute(path).parent_path();
  return dir;
}

CaseFile parse_case_text(const std::string& text, const std::string& source_name) {
  CaseFile c;
  c.path = source_name;
  c.text = text;
  try {
    toml::table table = toml::parse(std::string_view(text), std::string_view(source_name));
    c.root = std::move(*convert_table(table, "", source_name));
  } catch (const toml::parse_error& e) {
    throw InputError(SourceLocation{source_name, static_cast<int>(e.source().begin.line)}, "",
                     "syntax error: " + std::string(e.description()));
  }
  check_top_level(c);
  return c;
}

CaseFile read_case_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path) || !in)
    throw InputError(SourceLocation{path.string(), 0}, "", "cannot read the case file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case_text(text.str(), path.string());
}

void apply_override(CaseFile& c, const std::string& assignment) {
  const SourceLocation where{"--set " + assignment, 0};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "", "expected table.key=value");
  const std::string dotted = assignment.substr(0, eq);
  const std::string value_text = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw InputError(where, dotted, "empty name in dotted key");
    parts.push_back(part);
  }
  toml::table parsed;
  const std::string document = "value = " + value_text;
  try {
    parsed = toml::parse(std::string_view(document), std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    throw InputError(where, dotted,
                     "value is not valid TOML (" + std::string(e.description()) +
                         "); strings need quotes, e.g. --set coupling.relaxation='\"aitken\"'");
  }
  Params* table = &c.root;
  std::string name;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    table = &table->table_for_update(parts[i], where);
    name = name.empty() ? parts[i] : name + "." + parts[i];
  }
  const auto* node = parsed.get("value");
  table->set(parts.back(), convert(*node, parts.back(), name, where.file), where);
  check_top_level(c);
  c.overrides.push_back(assignment);
}

}  // namespace sloshwing

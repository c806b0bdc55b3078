#pragma once
// A case file: TOML text turned into Params tables, each value remembering its file and line.
#include <sloshwing/params.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sloshwing {

struct CaseFile {
  std::filesystem::path path;  // as given; "<command line>" style names for in-memory text
  std::string text;            // the whole file, stored in outputs
  // The --set assignments applied to it (apply_override), in order; stored in outputs beside the
  // text, which they change.
  std::vector<std::string> overrides;
  Params root;  // the top level; tables are Params values

  // The top-level table `name`, or nullptr when the case does not have it.
  const Params* table(const std::string& name) const;
  std::filesystem::path directory() const;
};

// Reads and parses a case file; syntax errors and unsupported values become InputError with the
// file and line. Top-level tables other than the known ones are refused with the list of valid ones.
CaseFile read_case_file(const std::filesystem::path& path);
CaseFile parse_case_text(const std::string& text, const std::string& source_name);

// Applies "--set table.key=value" (value in TOML syntax: 0.8, "aitken", [1, 2], true).
void apply_override(CaseFile& case_file, const std::string& assignment);

// The top-level names a case file may use.
const std::vector<std::string>& top_level_names();

}  // namespace sloshwing

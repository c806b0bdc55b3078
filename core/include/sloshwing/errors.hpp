#pragma once
// Errors a plugin or the core throws. The command line maps them to exit codes:
// InputError and PluginError -> 2 (bad input), Unstable -> 3 (the run went unstable),
// anything else -> 1 (internal error). They carry default visibility so that a plugin built with
// hidden symbols still throws a type the core can catch.
#include <stdexcept>
#include <string>

#define SLOSHWING_VISIBLE __attribute__((visibility("default")))

namespace sloshwing {

// Where a value came from: a case file and line, or the command line.
struct SourceLocation {
  std::string file;  // empty when unknown
  int line = 0;      // 0 when unknown

  std::string str() const {
    if (file.empty()) return "<unknown>";
    return line > 0 ? file + ":" + std::to_string(line) : file;
  }
};

// A case file, command line or plugin parameter is wrong. The message names where and which key.
class SLOSHWING_VISIBLE InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& key, const std::string& what)
      : std::runtime_error(where.str() + ": " + (key.empty() ? "" : key + ": ") + what), where_(where), key_(key) {}
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }

 private:
  SourceLocation where_;
  std::string key_;
};

// A plugin cannot be found, loaded or made.
class SLOSHWING_VISIBLE PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The solution went unstable (NaN, negative density, a particle outside its tank, ...).
// The message is the diagnostic shown to the user.
class SLOSHWING_VISIBLE Unstable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An optional operation the plugin does not provide (restart state, natural period, ...).
class SLOSHWING_VISIBLE NotProvided : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace sloshwing

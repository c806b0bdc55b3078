#pragma once
// What the core tells a plugin when it configures it: the case's reference scales, a logger, and
// where it may cache files.
#include <sloshwing/errors.hpp>

#include <cmath>
#include <string>

namespace sloshwing {

// The reference scales a case states once in its [reference] table, so that plugins working in
// non-dimensional form convert at their boundary with the same numbers. NaN means "not given".
struct ReferenceScales {
  double semichord = NAN;    // b [m]
  double density = NAN;      // free-stream density [kg/m^3]
  double speed = NAN;        // free-stream speed U [m/s]; 0 for wind-off cases
  double sound_speed = NAN;  // free-stream speed of sound [m/s]
  double gravity = 9.80665;  // [m/s^2], acting in -y
  // Elastic axis position a: semichords aft of mid-chord (Isogai case A: -2.0). It places the
  // reference point in the section, for every plugin that draws or meshes the aerofoil.
  double elastic_axis = NAN;
  std::string source;  // the case file, for error messages

  // The value, or an InputError saying which plugin needs which [reference] key.
  double require(double value, const char* key, const std::string& who) const {
    if (std::isnan(value))
      throw InputError(SourceLocation{source, 0}, std::string("[reference] ") + key,
                       "required by " + who + " but not given");
    return value;
  }
};

// Messages from a plugin go to the run's log (terminal and log file) with the plugin's name.
class Log {
 public:
  virtual ~Log() = default;
  virtual void debug(const std::string& message) const = 0;
  virtual void info(const std::string& message) const = 0;
  virtual void warn(const std::string& message) const = 0;
};

struct Context {
  std::string plugin_name;  // as named in the case file
  ReferenceScales reference;
  const Log* log = nullptr;  // never null while the plugin lives
  std::string cache_dir;     // a directory for files worth keeping between runs (grids, tables)
  std::string case_dir;      // directory of the case file, for relative paths in parameters
  // What the plugin may plan to allocate [bytes]: `--memory-limit`, else [simulation]
  // memory_limit_gb, else the machine's memory; 0 (a Context made outside the core) means the
  // machine's. Read it through toolkit::memory_limit_bytes(context).
  double memory_limit_bytes = 0;
};

}  // namespace sloshwing

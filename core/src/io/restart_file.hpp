#pragma once
// Restart files: everything needed to continue a run from a committed coupled step, bit for bit.
//
// File layout (HDF5; doubles are IEEE F64LE, integers STD I64LE, strings variable-length UTF-8):
//
//   /                                  attributes: format = "sloshwing-restart-1", case_text
//   /step                              int64 scalar
//   /t                                 float64 scalar
//   /motion                            float64 (9)   x y theta vx vy omega ax ay alpha
//   /loads                             float64 (3)   fx fy mz, committed total loads
//   /previous_loads                    float64 (3)   total loads of the step before (absent at step 0)
//   /role_loads/<role>                 float64 (3)   committed loads per load-model role
//   /relaxation                        float64 scalar the carried Aitken factor (absent in older files)
//   /relaxation_columns                float64 (n)   IQN-ILS columns kept for the next steps, as
//                                                    Relaxation::saved_columns flattens them (absent
//                                                    without any, and in older files)
//   /fuel_estimates                    float64 (n)   the fuels' estimates between passes
//                                                    ([coupling] fuel_in_iterations =
//                                                    "rigid_inertia"; absent otherwise)
//   /plugins                           group; one string attribute per role = plugin name
//   /states/<role>/reals/<name>        float64 (n)   StateStore::put arrays (n may be 0)
//   /states/<role>/integers/<name>     int64   (n)   StateStore::put_integers arrays (n may be 0)
//
// write_restart() writes "<path>.tmp" and renames it to <path> only when complete, so a crash never
// leaves a half-written restart file under the real name.
#include <sloshwing/motion.hpp>
#include <sloshwing/state.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing::io {

inline constexpr const char* restart_format = "sloshwing-restart-1";

struct RestartData {
  long step = 0;
  double t = 0;
  sloshwing::Motion motion;                             // committed structural motion
  sloshwing::Loads loads;                               // committed total loads
  std::map<std::string, sloshwing::Loads> role_loads;   // committed loads per load-model role
  std::map<std::string, sloshwing::StateStore> states;  // role -> plugin state
  std::map<std::string, std::string> plugins;           // role -> plugin name (see check_restart_plugins)
  std::string case_text;
  double relaxation = 0;                   // the coupling's carried Aitken factor (0: none; absent in older files)
  std::vector<double> relaxation_columns;  // IQN-ILS columns kept (empty: none)
  std::vector<double> fuel_estimates;      // the fuels' estimates between passes (empty: none)
  // Total loads of the step before the committed one (the structure predictor's second point).
  std::optional<sloshwing::Loads> previous_loads;
};

// Writes `data` to path + ".tmp", then renames that onto `path`. Throws std::runtime_error naming
// the file and object on failure (and removes the temporary file).
void write_restart(const std::filesystem::path& path, const RestartData& data);

// Reads a restart file. Throws sloshwing::InputError (a std::runtime_error) if the file is missing,
// is not HDF5, or lacks the attribute format = "sloshwing-restart-1"; std::runtime_error naming
// the object if it is damaged.
RestartData read_restart(const std::filesystem::path& path);

// Throws sloshwing::InputError if the plugins recorded in a restart file (role -> name) differ from
// those of the current case: a role is missing, extra, or has another plugin.
void check_restart_plugins(const RestartData& data, const std::map<std::string, std::string>& current,
                           const std::filesystem::path& path);

}  // namespace sloshwing::io

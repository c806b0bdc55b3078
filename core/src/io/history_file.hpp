#pragma once
// The HDF5 time history of a run: one row per recorded coupled step.
//
// File layout (N = number of rows; all row datasets share N and are chunked, 1024 rows per chunk,
// with an unlimited first dimension):
//
//   /                               attributes (variable-length UTF-8 strings):
//                                     format            = "sloshwing-history-1"
//                                     case_text         the case file as read
//                                     case_path         where it was read from
//                                     case_overrides    the --set assignments, one per line (empty
//                                                       without any)
//                                     restarts          only in a history a restarted run wrote:
//                                                       one line per restart that continued it (or
//                                                       began it, for a partial history), "step N:
//                                                       <restart file>, sloshwing <version>, --set ..."
//                                                       and, when the history it continued had
//                                                       stopped, that stop (a newline within an entry
//                                                       of either is written as \n)
//                                     sloshwing_version
//                                     reference_period  float64: the structure's reference period [s]
//                                                       (2 pi / omega_alpha for pitch_plunge), when it has one
//   /plugins                        group; one string attribute per role,
//                                     e.g. fuel = "<name> <version> <path>"
//   /parameters                     group; one float64 attribute per number that describes the
//                                     scene, "<role>.<name>" (structure.speed_index, fuel.fill,
//                                     reference.gravity_number, reference.gravity,
//                                     fuel.rest_centre_x/_y, fuel.rest_mass, fuel.rest_inertia, ...)
//   /history                        group; attribute first_step (float64) only when the history is
//                                     partial: the step of its first row, for a restarted run that had
//                                     no history of the steps before (row 0 is then not the initial state)
//                                   and, when the run stopped before its end (it went unstable, or a
//                                     plugin's limit stopped it), the attributes
//                                     stopped_by   string: the role that stopped it ("structure",
//                                                  "aerodynamics", "fuel") or "coupling"
//                                     stop_reason  string: the diagnostic
//                                     stop_time    float64: the end of the step that failed [s]
//                                   a restarted run that continues the history removes them
//   /history/step                   int64   (N)        coupled step number
//   /history/t                      float64 (N)        time [s]
//   /history/motion                 float64 (N x 9)    attribute columns = "x y theta vx vy omega ax ay alpha"
//   /history/loads/<role>           float64 (N x 3)    attribute columns = "fx fy mz"
//                                                      roles e.g. "aerodynamics", "fuel", "total"
//   /history/iterations             int64   (N)        coupling iterations of the step
//   /history/residual               float64 (N)        final coupling residual
//   /history/converged              int8    (N)        1 if the coupling iterations converged, else 0
//   /history/scalars/<role>/<name>  float64 (N)        a plugin's scalars ("energy", ...)
//
// The /history datasets are created by the first append(): the first row fixes the set of load
// roles and scalar names. A later row that lacks one of them writes NaN there; a later row with
// a role or name the first row did not have is an error, except for a scalar name in a history
// continued by resume() (written by an earlier version of a plugin): its column is added, NaN in
// the rows before. Every append() is flushed, so a killed
// process leaves a file that holds every completed row and opens without h5clear (the file uses
// the default, backwards-compatible format; no SWMR).
//
// When a plugin reports profiles (arrays along a line of its model, at the output steps only; M =
// number of output steps), the file also has:
//
//   /profiles/step                  int64   (M)        coupled step number of each profile row
//   /profiles/t                     float64 (M)        time [s]
//   /profiles/<role>/<name>         float64 (M x n)    one profile per row, e.g. aerodynamics/surface_cp
//
// The first append_profiles() fixes the profile names and their lengths n, as the first append()
// fixes the columns. A later profile row that lacks a name writes NaN there.
//
// Reading with h5py:
//   import h5py
//   with h5py.File("history.h5", "r") as f:
//       t = f["history/t"][:]
//       theta = f["history/motion"][:, 2]
//       lift = f["history/loads/aerodynamics"][:, 1]
//       energy = f["history/scalars/fuel/energy"][:]
//       case_text = f.attrs["case_text"]
//       cp = f["profiles/aerodynamics/surface_cp"][-1, :]   # the last output step
// While a run is writing the file, HDF5's file locking refuses other processes; readers can set
// HDF5_USE_FILE_LOCKING=FALSE to peek at it (they may then see a row being written).
#include <sloshwing/motion.hpp>

#include <hdf5.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing::io {

struct RunInfo {
  std::string case_text;
  std::string case_path;
  std::vector<std::string> case_overrides;     // the --set assignments, in order
  std::map<std::string, std::string> plugins;  // role -> "name version path"
  std::string sloshwing_version;
  double reference_period = 0;               // [s]; NaN when the structure has none
  std::map<std::string, double> parameters;  // "<role>.<name>" -> value
  long first_step = 0;                       // the first row's step; > 0 marks a partial history
  std::string restart_note;                  // a partial history's restart, as in resume()
};

struct HistoryRow {
  long step = 0;
  double t = 0;
  sloshwing::Motion motion;
  std::map<std::string, sloshwing::Loads> loads;  // role name -> loads ("aerodynamics", "fuel", "total")
  int iterations = 0;
  double residual = 0;
  bool converged = false;
  std::map<std::string, std::map<std::string, double>> scalars;  // role -> name -> value
};

// Why a run ended before its last step (see the layout above).
struct StopRecord {
  std::string by;      // "structure", "aerodynamics", "fuel" or "coupling"
  std::string reason;  // the diagnostic
  double time = 0;     // the end of the step that failed [s]
};
// The stop record of an open history group, if it has one.
std::optional<StopRecord> read_stop_record(hid_t history_group);

struct ProfileRow {
  long step = 0;
  double t = 0;
  std::map<std::string, std::map<std::string, std::vector<double>>> profiles;  // role -> name -> values
};

class HistoryFile {
 public:
  // Creates the file at `path` (overwriting it), writes RunInfo as attributes on "/" (case_text,
  // case_path, case_overrides, sloshwing_version, plus format) and on the "/plugins" group (one
  // per role).
  static HistoryFile create(const std::filesystem::path& path, const RunInfo& info);
  // Opens an existing history file to continue a restarted run: keeps the rows of the steps before
  // `keep_rows` (the first keep_rows rows, fewer for a partial history that starts at first_step)
  // of every dataset (shrinks them to that) and appends after them. Throws if the file is missing,
  // is not a sloshwing history file, is damaged (InputError for each), or has fewer rows than
  // that. When the file already has
  // datasets, they fix the set of load roles and scalar names (even with keep_rows = 0). Profile
  // rows of steps at or past keep_rows (the steps the restarted run writes again) are dropped.
  // A non-empty `restart_note` (what continues it: "step N: <file>, sloshwing <version>, --set
  // ...") is added as a line of the attribute "restarts" on "/", with the stop the file recorded,
  // if any, which the continued history no longer carries on /history (an empty note records
  // neither).
  static HistoryFile resume(const std::filesystem::path& path, long keep_rows, const std::string& restart_note);

  HistoryFile(HistoryFile&&) noexcept;
  HistoryFile& operator=(HistoryFile&&) noexcept;
  ~HistoryFile();  // closes the file

  // Writes one row and flushes the file (H5Fflush, H5F_SCOPE_GLOBAL). Throws std::runtime_error on
  // a load role or scalar name that the first row did not have (nothing is written then), or on an
  // HDF5 failure; rows() is unchanged after a throw and the next append() rewrites that row.
  void append(const HistoryRow& row);
  // Writes one row of profiles and flushes the file; a row of the same step as the last one
  // replaces it. Throws std::runtime_error on a name the first profile row did not have or a
  // length other than its first one (nothing is written then). A row without profiles is ignored.
  void append_profiles(const ProfileRow& row);
  // Marks the history as that of a stopped run (attributes on /history) and flushes the file.
  void mark_stopped(const StopRecord& stop);
  long rows() const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  static HistoryFile resume_open(const std::filesystem::path& path, long keep_rows, const std::string& restart_note);
  explicit HistoryFile(std::unique_ptr<Impl> impl);
  Impl& impl() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sloshwing::io

#include "history_file.hpp"

#include "hdf5_handle.hpp"

#include <sloshwing/detail/suggest.hpp>
#include <sloshwing/errors.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sloshwing::io {

namespace {

constexpr const char* history_format = "sloshwing-history-1";
constexpr const char* motion_columns = "x y theta vx vy omega ax ay alpha";
constexpr const char* loads_columns = "fx fy mz";
// The stop record's attributes on /history.
constexpr const char* stopped_by_attribute = "stopped_by";
constexpr const char* stop_reason_attribute = "stop_reason";
constexpr const char* stop_time_attribute = "stop_time";

// Text for an attribute that holds one entry per line: a newline inside an entry (a multi-line
// TOML value, a diagnostic of several lines) is written as the two characters \n.
std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '\n')
      out.append("\\n");
    else
      out.push_back(c);
  }
  return out;
}

// A profile row holds a few hundred values: chunks of 16 rows stay within HDF5's chunk cache.
constexpr hsize_t profile_chunk_rows = 16;

// A role or scalar name becomes an HDF5 link name: it must be one path component.
void check_name(const std::string& kind, const std::string& name, const std::filesystem::path& path) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::runtime_error("history file '" + path.string() + "': " + kind + " '" + name +
                             "' cannot be a dataset name (it must be non-empty, not '.', without '/')");
}

}  // namespace

struct HistoryFile::Impl {
  struct Scalar {
    std::string role, name;
    Handle dataset;
  };

  std::filesystem::path path;
  Handle file;
  long rows = 0;
  bool columns_fixed = false;  // the /history datasets exist
  bool resumed = false;        // opened by resume(): new scalar names get columns (add_new_scalars)
  Handle step, t, motion, iterations, residual, converged;
  std::vector<std::pair<std::string, Handle>> loads;  // role -> (N x 3) dataset
  std::vector<Scalar> scalars;

  struct Profile {
    std::string role, name;
    hsize_t length = 0;
    Handle dataset;
  };
  bool profiles_fixed = false;  // the /profiles datasets exist
  long profile_rows = 0;
  long last_profile_step = -1;
  Handle profile_step, profile_t;
  std::vector<Profile> profiles;

  std::string where() const { return "history file '" + path.string() + "'"; }

  std::vector<hid_t> all_datasets() const {
    std::vector<hid_t> ids{step.get(), t.get(), motion.get(), iterations.get(), residual.get(), converged.get()};
    for (const auto& [role, d] : loads) ids.push_back(d.get());
    for (const auto& s : scalars) ids.push_back(s.dataset.get());
    return ids;
  }

  // Creates the /history datasets for the columns of the first row.
  void create_columns(const HistoryRow& row) {
    for (const auto& [role, l] : row.loads) check_name("load role", role, path);
    for (const auto& [role, names] : row.scalars) {
      check_name("scalar role", role, path);
      for (const auto& [name, v] : names) check_name("scalar name", name, path);
    }
    Handle history = open_group(file.get(), "history");
    step = create_extendible(history.get(), "step", H5T_STD_I64LE);
    t = create_extendible(history.get(), "t", H5T_IEEE_F64LE);
    motion = create_extendible(history.get(), "motion", H5T_IEEE_F64LE, Motion::size);
    write_string_attribute(motion.get(), "columns", motion_columns);
    iterations = create_extendible(history.get(), "iterations", H5T_STD_I64LE);
    residual = create_extendible(history.get(), "residual", H5T_IEEE_F64LE);
    converged = create_extendible(history.get(), "converged", H5T_STD_I8LE);
    Handle loads_group = create_group(history.get(), "loads");
    for (const auto& [role, l] : row.loads) {
      Handle d = create_extendible(loads_group.get(), role, H5T_IEEE_F64LE, 3);
      write_string_attribute(d.get(), "columns", loads_columns);
      loads.emplace_back(role, std::move(d));
    }
    Handle scalars_group = create_group(history.get(), "scalars");
    for (const auto& [role, names] : row.scalars) {
      Handle role_group = create_group(scalars_group.get(), role);
      for (const auto& [name, v] : names)
        scalars.push_back({role, name, create_extendible(role_group.get(), name, H5T_IEEE_F64LE)});
    }
    columns_fixed = true;
  }

  // Opens the /history datasets of an existing file.
  void open_columns(hid_t history) {
    auto open_checked = [&](hid_t loc, const std::string& name, hsize_t columns) {
      Handle d = open_dataset(loc, name);
      if (column_count(d.get()) != columns)
        throw std::runtime_error(where() + ": dataset '" + object_name_of(d.get()) + "' has " +
                                 std::to_string(column_count(d.get())) + " columns, expected " +
                                 std::to_string(columns));
      return d;
    };
    step = open_checked(history, "step", 0);
    t = open_checked(history, "t", 0);
    motion = open_checked(history, "motion", Motion::size);
    iterations = open_checked(history, "iterations", 0);
    residual = open_checked(history, "residual", 0);
    converged = open_checked(history, "converged", 0);
    if (link_exists(history, "loads")) {
      Handle g = open_group(history, "loads");
      for (const auto& role : child_names(g.get())) loads.emplace_back(role, open_checked(g.get(), role, 3));
    }
    if (link_exists(history, "scalars")) {
      Handle g = open_group(history, "scalars");
      for (const auto& role : child_names(g.get())) {
        Handle r = open_group(g.get(), role);
        for (const auto& name : child_names(r.get())) scalars.push_back({role, name, open_checked(r.get(), name, 0)});
      }
    }
    columns_fixed = true;
  }

  // Creates the /profiles datasets for the profiles of the first profile row.
  void create_profiles(const ProfileRow& row) {
    for (const auto& [role, names] : row.profiles) {
      check_name("profile role", role, path);
      for (const auto& [name, values] : names) {
        check_name("profile name", name, path);
        if (values.empty())
          throw std::runtime_error(where() + ": profile '" + name + "' of role '" + role + "' has no values");
      }
    }
    Handle group = create_group(file.get(), "profiles");
    profile_step = create_extendible(group.get(), "step", H5T_STD_I64LE, 0, profile_chunk_rows);
    profile_t = create_extendible(group.get(), "t", H5T_IEEE_F64LE, 0, profile_chunk_rows);
    for (const auto& [role, names] : row.profiles) {
      if (names.empty()) continue;
      Handle role_group = create_group(group.get(), role);
      for (const auto& [name, values] : names) {
        const hsize_t length = values.size();
        profiles.push_back({role, name, length,
                            create_extendible(role_group.get(), name, H5T_IEEE_F64LE, length, profile_chunk_rows)});
      }
    }
    profiles_fixed = true;
  }

  // Opens the /profiles datasets of an existing file and keeps the rows of steps before
  // `first_dropped_step`.
  void open_profiles(long first_dropped_step) {
    Handle group = open_group(file.get(), "profiles");
    profile_step = open_dataset(group.get(), "step");
    profile_t = open_dataset(group.get(), "t");
    for (const auto& role : child_names(group.get())) {
      if (role == "step" || role == "t") continue;
      Handle r = open_group(group.get(), role);
      for (const auto& name : child_names(r.get())) {
        Handle d = open_dataset(r.get(), name);
        const hsize_t length = column_count(d.get());
        profiles.push_back({role, name, length, std::move(d)});
      }
    }
    const std::vector<std::int64_t> steps = read_int64s(group.get(), "step");
    hsize_t complete = std::min<hsize_t>(steps.size(), row_count(profile_t.get()));
    for (const auto& p : profiles) complete = std::min(complete, row_count(p.dataset.get()));
    hsize_t keep = 0;
    while (keep < complete && steps[keep] < first_dropped_step) ++keep;
    for (hid_t id : {profile_step.get(), profile_t.get()})
      if (row_count(id) != keep) resize_rows(id, keep);
    for (const auto& p : profiles)
      if (row_count(p.dataset.get()) != keep) resize_rows(p.dataset.get(), keep);
    profile_rows = static_cast<long>(keep);
    last_profile_step = keep > 0 ? steps[keep - 1] : -1;
    profiles_fixed = true;
  }

  // Throws if `row` has a profile the first profile row did not have, or one of another length.
  void check_known(const ProfileRow& row) const {
    for (const auto& [role, names] : row.profiles)
      for (const auto& [name, values] : names) {
        const auto it = std::find_if(profiles.begin(), profiles.end(),
                                     [&](const Profile& p) { return p.role == role && p.name == name; });
        if (it == profiles.end())
          throw std::runtime_error(where() + ": the profiles of step " + std::to_string(row.step) + " have '" + name +
                                   "' of role '" + role +
                                   "', which the first profile row did not have; a plugin "
                                   "must report the same profiles at every output step");
        if (values.size() != it->length)
          throw std::runtime_error(where() + ": profile '" + name + "' of role '" + role + "' has " +
                                   std::to_string(values.size()) + " values at step " + std::to_string(row.step) +
                                   ", " + std::to_string(it->length) + " in the first profile row");
      }
  }

  // A resumed history continues a file that an earlier version may have written: a scalar it did
  // not report gets its column, NaN in the rows before (a restart across versions goes on).
  void add_new_scalars(const HistoryRow& row) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [role, names] : row.scalars)
      for (const auto& [name, v] : names) {
        const bool known = std::any_of(scalars.begin(), scalars.end(),
                                       [&](const Scalar& c) { return c.role == role && c.name == name; });
        if (known) continue;
        check_name("scalar role", role, path);
        check_name("scalar name", name, path);
        Handle history = open_group(file.get(), "history");
        Handle group = link_exists(history.get(), "scalars") ? open_group(history.get(), "scalars")
                                                             : create_group(history.get(), "scalars");
        Handle role_group =
            link_exists(group.get(), role) ? open_group(group.get(), role) : create_group(group.get(), role);
        Handle d = create_extendible(role_group.get(), name, H5T_IEEE_F64LE);
        const std::vector<double> before(static_cast<std::size_t>(rows), nan);
        if (rows > 0) write_rows(d.get(), H5T_NATIVE_DOUBLE, 0, static_cast<hsize_t>(rows), before.data());
        scalars.push_back({role, name, std::move(d)});
      }
  }

  // Throws if `row` has a load role or scalar name that is not a column.
  void check_known(const HistoryRow& row) const {
    for (const auto& [role, l] : row.loads) {
      const bool known = std::any_of(loads.begin(), loads.end(), [&](const auto& c) { return c.first == role; });
      if (!known)
        throw std::runtime_error(where() + ": the row of step " + std::to_string(row.step) + " has loads of role '" +
                                 role +
                                 "', which the first row did not have; the first row fixes the load roles "
                                 "of the history");
    }
    for (const auto& [role, names] : row.scalars)
      for (const auto& [name, v] : names) {
        const bool known = std::any_of(scalars.begin(), scalars.end(),
                                       [&](const Scalar& c) { return c.role == role && c.name == name; });
        if (!known)
          throw std::runtime_error(where() + ": the row of step " + std::to_string(row.step) + " has scalar '" + name +
                                   "' of role '" + role +
                                   "', which the first row did not have; a plugin "
                                   "must report the same scalar names at every step");
      }
  }
};

HistoryFile::HistoryFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HistoryFile::HistoryFile(HistoryFile&&) noexcept = default;
HistoryFile& HistoryFile::operator=(HistoryFile&&) noexcept = default;
HistoryFile::~HistoryFile() {
  if (!impl_) return;
  // Close the datasets before the file, so that H5Fclose really closes it.
  impl_->step.reset();
  impl_->t.reset();
  impl_->motion.reset();
  impl_->iterations.reset();
  impl_->residual.reset();
  impl_->converged.reset();
  impl_->loads.clear();
  impl_->scalars.clear();
  impl_->profile_step.reset();
  impl_->profile_t.reset();
  impl_->profiles.clear();
  impl_->file.reset();
}

HistoryFile::Impl& HistoryFile::impl() const {
  if (!impl_) throw std::logic_error("HistoryFile used after being moved from");
  return *impl_;
}

HistoryFile HistoryFile::create(const std::filesystem::path& path, const RunInfo& info) {
  silence_hdf5_errors();
  auto im = std::make_unique<Impl>();
  im->path = path;
  im->file = create_file(path);
  const hid_t file = im->file.get();
  {
    Handle root = open_group(file, "/");
    write_string_attribute(root.get(), "format", history_format);
    write_string_attribute(root.get(), "case_text", info.case_text);
    write_string_attribute(root.get(), "case_path", info.case_path);
    std::vector<std::string> overrides;
    for (const auto& o : info.case_overrides) overrides.push_back(one_line(o));
    write_string_attribute(root.get(), "case_overrides", detail::join(overrides, "\n"));
    if (!info.restart_note.empty()) write_string_attribute(root.get(), "restarts", one_line(info.restart_note));
    write_string_attribute(root.get(), "sloshwing_version", info.sloshwing_version);
    if (std::isfinite(info.reference_period))
      write_double_attribute(root.get(), "reference_period", info.reference_period);
  }
  {
    Handle parameters = create_group(file, "parameters");
    for (const auto& [name, value] : info.parameters) write_double_attribute(parameters.get(), name, value);
  }
  {
    Handle plugins = create_group(file, "plugins");
    for (const auto& [role, text] : info.plugins) write_string_attribute(plugins.get(), role, text);
  }
  {
    Handle history = create_group(file, "history");
    if (info.first_step > 0) write_double_attribute(history.get(), "first_step", double(info.first_step));
  }
  flush_file(file);
  return HistoryFile(std::move(im));
}

HistoryFile HistoryFile::resume(const std::filesystem::path& path, long keep_rows, const std::string& restart_note) {
  const std::string where = "history file '" + path.string() + "'";
  if (keep_rows < 0) throw std::invalid_argument(where + ": cannot keep " + std::to_string(keep_rows) + " rows");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(where + " does not exist, so the restarted run cannot continue it");
  return read_history_file(path, [&] { return resume_open(path, keep_rows, restart_note); });
}

HistoryFile HistoryFile::resume_open(const std::filesystem::path& path, long keep_rows,
                                     const std::string& restart_note) {
  const std::string where = "history file '" + path.string() + "'";
  auto im = std::make_unique<Impl>();
  im->path = path;
  im->file = open_file(path, true);
  const hid_t file = im->file.get();
  {
    Handle root = open_group(file, "/");
    if (!attribute_exists(root.get(), "format") || read_string_attribute(root.get(), "format") != history_format)
      throw InputError(where + " is not a sloshwing history file (no attribute format = \"" +
                       std::string(history_format) + "\" on '/')");
  }
  if (!link_exists(file, "history")) throw Hdf5Error(where + " has no group '/history'");
  Handle history = open_group(file, "history");
  // A partial history (a restart into a directory without one) holds the steps from first_step on.
  const long first_step = attribute_exists(history.get(), "first_step")
                              ? static_cast<long>(read_double_attribute(history.get(), "first_step"))
                              : 0;
  if (keep_rows < first_step)
    throw InputError(where + " starts at step " + std::to_string(first_step) + ", after the step " +
                     std::to_string(keep_rows - 1) + " the restart continues from");
  const auto wanted = static_cast<hsize_t>(keep_rows - first_step);
  if (link_exists(history.get(), "step")) {
    im->open_columns(history.get());
    const auto ids = im->all_datasets();
    hsize_t available = std::numeric_limits<hsize_t>::max();
    for (hid_t id : ids) available = std::min(available, row_count(id));
    if (available < wanted)
      throw InputError(where + " has " + std::to_string(available) + " complete rows, fewer than the " +
                       std::to_string(wanted) + " rows the restart needs to keep");
    for (hid_t id : ids)
      if (row_count(id) != wanted) resize_rows(id, wanted);
  } else if (wanted > 0) {
    throw InputError(where + " has 0 rows, fewer than the " + std::to_string(wanted) +
                     " rows the restart needs to keep");
  }
  // The run goes on: a stop recorded by the run that wrote the file no longer describes it (removed
  // only now that the file is known to be continued); the restart's line keeps it.
  std::string line = one_line(restart_note);
  if (const auto stop = read_stop_record(history.get()); stop && !line.empty()) {
    std::ostringstream s;
    s << std::setprecision(10) << "; the history had stopped at t = " << stop->time << " s (" << stop->by
      << "): " << one_line(stop->reason);
    line += s.str();
  }
  for (const char* a : {stopped_by_attribute, stop_reason_attribute, stop_time_attribute})
    delete_attribute(history.get(), a);
  history.reset();
  if (link_exists(file, "profiles")) im->open_profiles(keep_rows);  // by their steps
  im->rows = static_cast<long>(wanted);
  im->resumed = true;
  if (!line.empty()) {  // last: a resume that failed above records no restart
    Handle root = open_group(file, "/");
    const std::string before =
        attribute_exists(root.get(), "restarts") ? read_string_attribute(root.get(), "restarts") : "";
    write_string_attribute(root.get(), "restarts", before.empty() ? line : before + "\n" + line);
  }
  flush_file(file);
  return HistoryFile(std::move(im));
}

void HistoryFile::append(const HistoryRow& row) {
  Impl& im = impl();
  if (!im.columns_fixed) {
    im.create_columns(row);
  } else {
    if (im.resumed) im.add_new_scalars(row);
    im.check_known(row);
  }
  const auto at = static_cast<hsize_t>(im.rows);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();

  const std::int64_t step = row.step;
  write_rows(im.step.get(), H5T_NATIVE_INT64, at, 1, &step);
  write_rows(im.t.get(), H5T_NATIVE_DOUBLE, at, 1, &row.t);
  const auto motion = row.motion.as_array();
  write_rows(im.motion.get(), H5T_NATIVE_DOUBLE, at, 1, motion.data());
  for (const auto& [role, dataset] : im.loads) {
    std::array<double, 3> values{nan, nan, nan};
    if (auto it = row.loads.find(role); it != row.loads.end()) values = {it->second.fx, it->second.fy, it->second.mz};
    write_rows(dataset.get(), H5T_NATIVE_DOUBLE, at, 1, values.data());
  }
  const std::int64_t iterations = row.iterations;
  write_rows(im.iterations.get(), H5T_NATIVE_INT64, at, 1, &iterations);
  write_rows(im.residual.get(), H5T_NATIVE_DOUBLE, at, 1, &row.residual);
  const std::int8_t converged = row.converged ? 1 : 0;
  write_rows(im.converged.get(), H5T_NATIVE_INT8, at, 1, &converged);
  for (const auto& column : im.scalars) {
    double value = nan;
    if (auto r = row.scalars.find(column.role); r != row.scalars.end())
      if (auto v = r->second.find(column.name); v != r->second.end()) value = v->second;
    write_rows(column.dataset.get(), H5T_NATIVE_DOUBLE, at, 1, &value);
  }
  // (Every row is written at index rows(), so after a failed append the next one overwrites the
  // partial row and all datasets again have rows() + 1 rows.)
  flush_file(im.file.get());
  ++im.rows;
}

void HistoryFile::append_profiles(const ProfileRow& row) {
  Impl& im = impl();
  const bool any =
      std::any_of(row.profiles.begin(), row.profiles.end(), [](const auto& r) { return !r.second.empty(); });
  if (!any) return;
  if (!im.profiles_fixed) {
    im.create_profiles(row);
  } else {
    im.check_known(row);
  }
  const bool same_step = im.profile_rows > 0 && row.step == im.last_profile_step;
  const auto at = static_cast<hsize_t>(same_step ? im.profile_rows - 1 : im.profile_rows);
  const std::int64_t step = row.step;
  write_rows(im.profile_step.get(), H5T_NATIVE_INT64, at, 1, &step);
  write_rows(im.profile_t.get(), H5T_NATIVE_DOUBLE, at, 1, &row.t);
  for (const auto& p : im.profiles) {
    const std::vector<double>* values = nullptr;
    if (auto r = row.profiles.find(p.role); r != row.profiles.end())
      if (auto v = r->second.find(p.name); v != r->second.end()) values = &v->second;
    const std::vector<double> missing(values ? 0 : p.length, std::numeric_limits<double>::quiet_NaN());
    write_rows(p.dataset.get(), H5T_NATIVE_DOUBLE, at, 1, values ? values->data() : missing.data());
  }
  flush_file(im.file.get());
  im.profile_rows = static_cast<long>(at) + 1;
  im.last_profile_step = row.step;
}

void HistoryFile::mark_stopped(const StopRecord& stop) {
  Impl& im = impl();
  Handle history = open_group(im.file.get(), "history");
  write_string_attribute(history.get(), stopped_by_attribute, stop.by);
  write_string_attribute(history.get(), stop_reason_attribute, stop.reason);
  write_double_attribute(history.get(), stop_time_attribute, stop.time);
  history.reset();
  flush_file(im.file.get());
}

std::optional<StopRecord> read_stop_record(hid_t history_group) {
  if (!attribute_exists(history_group, stopped_by_attribute)) return std::nullopt;
  StopRecord r;
  r.by = read_string_attribute(history_group, stopped_by_attribute);
  if (attribute_exists(history_group, stop_reason_attribute))
    r.reason = read_string_attribute(history_group, stop_reason_attribute);
  r.time = attribute_exists(history_group, stop_time_attribute)
               ? read_double_attribute(history_group, stop_time_attribute)
               : std::numeric_limits<double>::quiet_NaN();
  return r;
}

long HistoryFile::rows() const { return impl().rows; }

const std::filesystem::path& HistoryFile::path() const { return impl().path; }

}  // namespace sloshwing::io

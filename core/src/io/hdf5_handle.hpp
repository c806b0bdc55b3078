#pragma once
// Thin C++ layer over the HDF5 1.10 C API, shared by the history and restart writers.
//
// * Handle owns one hid_t and closes it with the matching H5?close function (RAII, move-only).
// * Every HDF5 failure becomes an Hdf5Error (a std::runtime_error) that names the file and the object, followed
//   by the innermost message of HDF5's error stack, e.g.
//     HDF5: cannot open dataset '/history/t' in file 'out/history.h5': object 't' doesn't exist
// * HDF5's own printing of its error stack is switched off (silence_hdf5_errors()) by every
//   function here that opens or creates a file, since the errors are reported by the exceptions.
//
// Types: doubles are stored as IEEE F64LE and read into native doubles, int64 as STD I64LE; on
// the platforms we build for both are plain copies, so values read back bit for bit (including
// -0.0, denormals and NaN payloads). Strings are variable-length UTF-8 scalar attributes, which
// h5py returns as `str`.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sloshwing/errors.hpp"

namespace sloshwing::io {

// An HDF5 call failed, or a file's contents are not of the kind or shape asked for.
class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Switches off HDF5's automatic error stack printing (process wide; idempotent).
void silence_hdf5_errors();

// Throws Hdf5Error("HDF5: <what> '<object>' in file '<file>': <innermost HDF5 message>")
// and clears HDF5's error stack. Call it right after the failing HDF5 call.
[[noreturn]] void throw_hdf5_error(const std::string& what, const std::string& object, const std::string& file);

// Name of the file that holds the object `id` ("<unknown file>" when it cannot be found).
std::string file_name_of(hid_t id);
// HDF5 path of the object `id` ("/history/t"), or "<unnamed>" for e.g. a dataspace.
std::string object_name_of(hid_t id);

// Owns one HDF5 identifier.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Handle() noexcept = default;
  Handle(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }
  explicit operator bool() const noexcept { return valid(); }

  // Closes now, ignoring failure (for destructors and error paths).
  void reset() noexcept {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Closes now and throws on failure (closing a file is where HDF5 writes its metadata, so a
  // writer must see that error). `object` and `file` name the handle in the message.
  void close(const std::string& object, const std::string& file);

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Checks an identifier returned by HDF5 and wraps it; throws (naming `object` in `file`) if negative.
Handle checked(hid_t id, Handle::Closer closer, const std::string& what, const std::string& object,
               const std::string& file);
// Throws if an herr_t/htri_t status is negative.
void check(herr_t status, const std::string& what, const std::string& object, const std::string& file);

// ---- files and groups ---------------------------------------------------------------------------

// Creates (truncates) a file with default creation and access properties, i.e. the oldest
// compatible file format, so that a file left by a killed process opens without h5clear.
Handle create_file(const std::filesystem::path& path);
// Opens an existing file read-only or read-write.
Handle open_file(const std::filesystem::path& path, bool writable);
// A file the user names (a restart file, a history to analyse or continue) exists, is a regular
// file and is HDF5; otherwise an InputError "<kind> '<path>' does not exist | is not a regular
// file | is not an HDF5 file".
void check_user_file(const std::filesystem::path& path, const std::string& kind);
// Runs `read` on such a file after check_user_file. An HDF5 failure inside it (a truncated or
// overwritten file) is the file's fault, not the program's: it becomes an InputError
// "<kind> '<path>' is damaged or incomplete: <HDF5's message>", so the user sees exit 2.
template <class Read>
auto read_user_file(const std::filesystem::path& path, const std::string& kind, Read&& read) -> decltype(read()) {
  check_user_file(path, kind);
  try {
    return read();
  } catch (const Hdf5Error& e) {
    throw InputError(kind + " '" + path.string() + "' is damaged or incomplete: " + e.what());
  }
}
// read_user_file for a history file: "history file '<path>' ...".
template <class Read>
auto read_history_file(const std::filesystem::path& path, Read&& read) -> decltype(read()) {
  return read_user_file(path, "history file", std::forward<Read>(read));
}
// Flushes the whole file to the operating system (H5F_SCOPE_GLOBAL).
void flush_file(hid_t file);

Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);
// Whether `loc` has a link called `name` (one path component, no '/').
bool link_exists(hid_t loc, const std::string& name);
// Names of the links in a group, in name order.
std::vector<std::string> child_names(hid_t group);

// ---- attributes ---------------------------------------------------------------------------------

bool attribute_exists(hid_t obj, const std::string& name);
// Names of the attributes of an object, in name order.
std::vector<std::string> attribute_names(hid_t obj);
// Writes (or replaces) a scalar variable-length UTF-8 string attribute.
void write_string_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_double_attribute(hid_t obj, const std::string& name, double value);
// Removes an attribute if the object has it.
void delete_attribute(hid_t obj, const std::string& name);
// Reads a scalar string attribute (variable- or fixed-length).
std::string read_string_attribute(hid_t obj, const std::string& name);
// Reads a scalar numeric attribute as a double.
double read_double_attribute(hid_t obj, const std::string& name);

// ---- fixed-size datasets ------------------------------------------------------------------------

// 1-D datasets of any length (zero-size datasets are written for empty vectors).
void write_vector(hid_t loc, const std::string& name, const std::vector<double>& values);
void write_vector(hid_t loc, const std::string& name, const std::vector<std::int64_t>& values);
std::vector<double> read_doubles(hid_t loc, const std::string& name);
// Column `column` of a 2-D dataset of numbers (rows x columns), as doubles.
std::vector<double> read_column(hid_t loc, const std::string& name, hsize_t column);
std::vector<std::int64_t> read_int64s(hid_t loc, const std::string& name);

// Scalar (rank 0) datasets.
void write_scalar(hid_t loc, const std::string& name, double value);
void write_scalar(hid_t loc, const std::string& name, std::int64_t value);
double read_double_scalar(hid_t loc, const std::string& name);
std::int64_t read_int64_scalar(hid_t loc, const std::string& name);

// ---- extendible row datasets --------------------------------------------------------------------

inline constexpr hsize_t default_chunk_rows = 1024;

// Creates an empty chunked dataset with an unlimited first dimension: shape (0) when
// columns == 0, (0 x columns) otherwise. `file_type` is e.g. H5T_IEEE_F64LE or H5T_STD_I64LE.
Handle create_extendible(hid_t loc, const std::string& name, hid_t file_type, hsize_t columns = 0,
                         hsize_t chunk_rows = default_chunk_rows);
Handle open_dataset(hid_t loc, const std::string& name);
// Rows (first dimension) of a dataset, and columns (second dimension; 0 for a 1-D dataset).
hsize_t row_count(hid_t dataset);
hsize_t column_count(hid_t dataset);
// Sets the first dimension to `rows` (shrinks or grows an extendible dataset).
void resize_rows(hid_t dataset, hsize_t rows);
// Writes `rows` rows (rows x columns values of `mem_type`, row-major) starting at row `first`,
// growing the dataset if needed. `first` must not be past the current end.
void write_rows(hid_t dataset, hid_t mem_type, hsize_t first, hsize_t rows, const void* values);
// Appends rows at the end of the dataset.
void append_rows(hid_t dataset, hid_t mem_type, hsize_t rows, const void* values);

}  // namespace sloshwing::io

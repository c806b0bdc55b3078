#include "hdf5_handle.hpp"

#include <array>
#include <stdexcept>
#include <system_error>

namespace sloshwing::io {

namespace {

// Innermost (most specific) description on HDF5's default error stack, then clears the stack.
std::string take_hdf5_message() {
  std::string message;
  auto walker = [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
    auto* out = static_cast<std::string*>(data);
    if (n == 0 && err) {
      try {
        if (err->desc && *err->desc)
          *out = err->desc;
        else if (err->func_name)
          *out = std::string("failure in ") + err->func_name;
      } catch (...) { return -1; }
    }
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walker, &message);
  H5Eclear2(H5E_DEFAULT);
  return message;
}

std::string where(hid_t loc, const std::string& name) {
  std::string base = object_name_of(loc);
  if (base == "<unnamed>" || base.empty()) return name;
  if (base.back() != '/') base += '/';
  return base + name;
}

// (Names are always computed before the HDF5 call that may fail: every HDF5 API call clears the
// error stack on entry, which would lose the failure's message.)
Handle dataspace_of(hid_t dataset) {
  const std::string object = object_name_of(dataset), file = file_name_of(dataset);
  return checked(H5Dget_space(dataset), H5Sclose, "cannot get the dataspace of dataset", object, file);
}

// Dimensions of a simple dataspace (empty for a scalar one).
std::vector<hsize_t> dims_of(hid_t space, const std::string& object, const std::string& file) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) throw_hdf5_error("cannot get the rank of", object, file);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0)
    throw_hdf5_error("cannot get the dimensions of", object, file);
  return dims;
}

void write_1d(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, std::size_t n, const void* values) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  const hsize_t dims[1] = {static_cast<hsize_t>(n)};
  Handle space = checked(H5Screate_simple(1, dims, nullptr), H5Sclose, "cannot create the dataspace of", object, file);
  Handle dset = checked(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        H5Dclose, "cannot create dataset", object, file);
  if (n > 0)
    check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values), "cannot write dataset", object, file);
}

// Opens a dataset and checks that its values are of the given type class (`type_text` names it in
// the error, with the dataset's `object` and `file` names the caller has computed).
Handle open_of_class(hid_t loc, const std::string& name, const std::string& object, const std::string& file,
                     H5T_class_t type_class, const char* type_text) {
  Handle dset = open_dataset(loc, name);
  Handle type = checked(H5Dget_type(dset.get()), H5Tclose, "cannot get the type of dataset", object, file);
  if (H5Tget_class(type.get()) != type_class)
    throw Hdf5Error("HDF5: dataset '" + object + "' in file '" + file + "' does not hold " + type_text);
  return dset;
}

// Opens a 1-D dataset of the given type class and returns it with its length.
Handle open_1d(hid_t loc, const std::string& name, H5T_class_t type_class, const char* type_text, hsize_t& n) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  Handle dset = open_of_class(loc, name, object, file, type_class, type_text);
  Handle space = dataspace_of(dset.get());
  const auto dims = dims_of(space.get(), object, file);
  if (dims.size() != 1)
    throw Hdf5Error("HDF5: dataset '" + object + "' in file '" + file + "' has rank " + std::to_string(dims.size()) +
                    ", expected a 1-D array");
  n = dims[0];
  return dset;
}

template <class T>
T read_scalar_as(hid_t loc, const std::string& name, hid_t mem_type, H5T_class_t type_class, const char* type_text) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  Handle dset = open_of_class(loc, name, object, file, type_class, type_text);
  Handle space = dataspace_of(dset.get());
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw Hdf5Error("HDF5: dataset '" + object + "' in file '" + file + "' does not hold exactly one value");
  T value{};
  check(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), "cannot read dataset", object, file);
  return value;
}

template <class T>
void write_scalar_as(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, T value) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot create the dataspace of", object, file);
  Handle dset = checked(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        H5Dclose, "cannot create dataset", object, file);
  check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), "cannot write dataset", object, file);
}

}  // namespace

void silence_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void throw_hdf5_error(const std::string& what, const std::string& object, const std::string& file) {
  const std::string detail = take_hdf5_message();
  std::string message = "HDF5: " + what + " '" + object + "' in file '" + file + "'";
  if (!detail.empty()) message += ": " + detail;
  throw Hdf5Error(message);
}

namespace {
// A name from an HDF5 "get name" call (size query with a null buffer, then the copy), or
// `fallback` when the library has none; a failed lookup leaves no error on HDF5's stack.
template <class GetName>
std::string hdf5_name(hid_t id, GetName get_name, const char* fallback) {
  const ssize_t n = get_name(id, nullptr, 0);
  if (n <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return fallback;
  }
  std::string name(static_cast<std::size_t>(n) + 1, '\0');
  if (get_name(id, name.data(), name.size()) < 0) {
    H5Eclear2(H5E_DEFAULT);
    return fallback;
  }
  name.resize(static_cast<std::size_t>(n));
  return name;
}
}  // namespace

std::string file_name_of(hid_t id) { return hdf5_name(id, H5Fget_name, "<unknown file>"); }

std::string object_name_of(hid_t id) { return hdf5_name(id, H5Iget_name, "<unnamed>"); }

void Handle::close(const std::string& object, const std::string& file) {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = H5I_INVALID_HID;
  if (closer_ && closer_(id) < 0) throw_hdf5_error("cannot close", object, file);
}

Handle checked(hid_t id, Handle::Closer closer, const std::string& what, const std::string& object,
               const std::string& file) {
  if (id < 0) throw_hdf5_error(what, object, file);
  return Handle(id, closer);
}

void check(herr_t status, const std::string& what, const std::string& object, const std::string& file) {
  if (status < 0) throw_hdf5_error(what, object, file);
}

// ---- files and groups ---------------------------------------------------------------------------

namespace {

// File access without HDF5's own file lock (HDF5 1.10.7 and later), so that h5py and the plotting
// scripts can open a history while its run writes it: every append is flushed whole, so a reader
// sees the rows up to the last flush. One writer at a time is what the run's output-directory
// lock (run/output_lock.hpp) guarantees instead.
Handle unlocked_access(const std::string& file) {
  Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot make the access properties of", "/", file);
  check(H5Pset_file_locking(fapl.get(), 0, 1), "cannot turn off file locking for", "/", file);
  return fapl;
}

}  // namespace

Handle create_file(const std::filesystem::path& path) {
  silence_hdf5_errors();
  const Handle fapl = unlocked_access(path.string());
  return checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, "cannot create file", "/",
                 path.string());
}

Handle open_file(const std::filesystem::path& path, bool writable) {
  silence_hdf5_errors();
  const Handle fapl = unlocked_access(path.string());
  return checked(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get()), H5Fclose,
                 writable ? "cannot open for writing file" : "cannot open file", "/", path.string());
}

void check_user_file(const std::filesystem::path& path, const std::string& kind) {
  silence_hdf5_errors();
  const std::string where = kind + " '" + path.string() + "'";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(where + " does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(where + " is not a regular file");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw InputError(where + " is not an HDF5 file");
  }
}

void flush_file(hid_t file) {
  const std::string name = file_name_of(file);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "cannot flush", "/", name);
}

Handle create_group(hid_t loc, const std::string& name) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  return checked(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "cannot create group",
                 object, file);
}

Handle open_group(hid_t loc, const std::string& name) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  return checked(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, "cannot open group", object, file);
}

bool link_exists(hid_t loc, const std::string& name) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  const htri_t r = H5Lexists(loc, name.c_str(), H5P_DEFAULT);
  if (r < 0) throw_hdf5_error("cannot look up", object, file);
  return r > 0;
}

// HDF5 iteration callback appending each member's name to the std::vector<std::string> in `data`;
// an exception must not cross the C library, so it becomes HDF5's failure code.
namespace {
template <class Info>
herr_t collect_name(hid_t, const char* name, const Info*, void* data) {
  try {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  } catch (...) { return -1; }
  return 0;
}
}  // namespace

std::vector<std::string> child_names(hid_t group) {
  std::vector<std::string> names;
  const std::string object = object_name_of(group), file = file_name_of(group);
  check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name<H5L_info_t>, &names),
        "cannot list the members of group", object, file);
  return names;
}

Handle open_dataset(hid_t loc, const std::string& name) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  return checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "cannot open dataset", object, file);
}

// ---- attributes ---------------------------------------------------------------------------------

bool attribute_exists(hid_t obj, const std::string& name) {
  const std::string object = object_name_of(obj), file = file_name_of(obj);
  const htri_t r = H5Aexists(obj, name.c_str());
  if (r < 0) throw_hdf5_error("cannot look up attribute '" + name + "' of", object, file);
  return r > 0;
}

std::vector<std::string> attribute_names(hid_t obj) {
  std::vector<std::string> names;
  const std::string object = object_name_of(obj), file = file_name_of(obj);
  check(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name<H5A_info_t>, &names),
        "cannot list the attributes of", object, file);
  return names;
}

void write_string_attribute(hid_t obj, const std::string& name, const std::string& value) {
  const std::string object = object_name_of(obj), file = file_name_of(obj);
  const std::string what = "attribute '" + name + "' of";
  if (attribute_exists(obj, name)) check(H5Adelete(obj, name.c_str()), "cannot replace " + what, object, file);
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "cannot make the string type of " + what, object, file);
  check(H5Tset_size(type.get(), H5T_VARIABLE), "cannot make the string type of " + what, object, file);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "cannot make the string type of " + what, object, file);
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot make the dataspace of " + what, object, file);
  Handle attr = checked(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                        "cannot create " + what, object, file);
  const char* text = value.c_str();
  check(H5Awrite(attr.get(), type.get(), &text), "cannot write " + what, object, file);
}

void write_double_attribute(hid_t obj, const std::string& name, double value) {
  const std::string object = object_name_of(obj), file = file_name_of(obj);
  const std::string what = "attribute '" + name + "' of";
  if (attribute_exists(obj, name)) check(H5Adelete(obj, name.c_str()), "cannot replace " + what, object, file);
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "cannot make the dataspace of " + what, object, file);
  Handle attr = checked(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                        "cannot create " + what, object, file);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), "cannot write " + what, object, file);
}

void delete_attribute(hid_t obj, const std::string& name) {
  if (!attribute_exists(obj, name)) return;
  check(H5Adelete(obj, name.c_str()), "cannot delete attribute '" + name + "' of", object_name_of(obj),
        file_name_of(obj));
}

double read_double_attribute(hid_t obj, const std::string& name) {
  const std::string object = object_name_of(obj), file = file_name_of(obj);
  const std::string what = "attribute '" + name + "' of";
  Handle attr = checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "cannot open " + what, object, file);
  double value = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value), "cannot read " + what, object, file);
  return value;
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
  const std::string object = object_name_of(obj), file = file_name_of(obj);
  const std::string what = "attribute '" + name + "' of";
  Handle attr = checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "cannot open " + what, object, file);
  Handle ftype = checked(H5Aget_type(attr.get()), H5Tclose, "cannot get the type of " + what, object, file);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    throw Hdf5Error("HDF5: " + what + " '" + object + "' in file '" + file + "' is not a string");
  Handle space = checked(H5Aget_space(attr.get()), H5Sclose, "cannot get the dataspace of " + what, object, file);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw Hdf5Error("HDF5: " + what + " '" + object + "' in file '" + file + "' is not a single string");
  const htri_t variable = H5Tis_variable_str(ftype.get());
  if (variable < 0) throw_hdf5_error("cannot get the type of " + what, object, file);
  if (variable > 0) {
    Handle mtype = checked(H5Tcopy(H5T_C_S1), H5Tclose, "cannot make a string type for " + what, object, file);
    check(H5Tset_size(mtype.get(), H5T_VARIABLE), "cannot make a string type for " + what, object, file);
    check(H5Tset_cset(mtype.get(), H5Tget_cset(ftype.get())), "cannot make a string type for " + what, object, file);
    char* text = nullptr;
    check(H5Aread(attr.get(), mtype.get(), &text), "cannot read " + what, object, file);
    std::string value = text ? text : "";
    if (text) H5free_memory(text);
    return value;
  }
  // Fixed-length string: read the raw bytes with the file's own type, then cut the padding.
  const std::size_t size = H5Tget_size(ftype.get());
  Handle mtype = checked(H5Tget_native_type(ftype.get(), H5T_DIR_DEFAULT), H5Tclose,
                         "cannot make a string type for " + what, object, file);
  std::string value(size, '\0');
  if (size > 0) check(H5Aread(attr.get(), mtype.get(), value.data()), "cannot read " + what, object, file);
  const auto nul = value.find('\0');
  if (nul != std::string::npos) value.resize(nul);
  if (H5Tget_strpad(ftype.get()) == H5T_STR_SPACEPAD) {
    const auto last = value.find_last_not_of(' ');
    value.resize(last == std::string::npos ? 0 : last + 1);
  }
  return value;
}

// ---- fixed-size datasets ------------------------------------------------------------------------

void write_vector(hid_t loc, const std::string& name, const std::vector<double>& values) {
  write_1d(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.size(), values.data());
}

void write_vector(hid_t loc, const std::string& name, const std::vector<std::int64_t>& values) {
  write_1d(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values.size(), values.data());
}

std::vector<double> read_doubles(hid_t loc, const std::string& name) {
  hsize_t n = 0;
  Handle dset = open_1d(loc, name, H5T_FLOAT, "floating-point numbers", n);
  std::vector<double> values(static_cast<std::size_t>(n));
  const std::string object = where(loc, name), file = file_name_of(loc);
  if (n > 0)
    check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "cannot read dataset",
          object, file);
  return values;
}

std::vector<double> read_column(hid_t loc, const std::string& name, hsize_t column) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  Handle dset = open_dataset(loc, name);
  Handle space = dataspace_of(dset.get());
  const auto dims = dims_of(space.get(), object, file);
  if (dims.size() != 2 || column >= dims[1])
    throw Hdf5Error("HDF5: dataset '" + object + "' in file '" + file + "' has no column " + std::to_string(column));
  std::vector<double> all(static_cast<std::size_t>(dims[0] * dims[1]));
  if (!all.empty())
    check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), "cannot read dataset",
          object, file);
  std::vector<double> out(static_cast<std::size_t>(dims[0]));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = all[i * dims[1] + column];
  return out;
}

std::vector<std::int64_t> read_int64s(hid_t loc, const std::string& name) {
  hsize_t n = 0;
  Handle dset = open_1d(loc, name, H5T_INTEGER, "integers", n);
  std::vector<std::int64_t> values(static_cast<std::size_t>(n));
  const std::string object = where(loc, name), file = file_name_of(loc);
  if (n > 0)
    check(H5Dread(dset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "cannot read dataset",
          object, file);
  return values;
}

void write_scalar(hid_t loc, const std::string& name, double value) {
  write_scalar_as(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value);
}

void write_scalar(hid_t loc, const std::string& name, std::int64_t value) {
  write_scalar_as(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, value);
}

double read_double_scalar(hid_t loc, const std::string& name) {
  return read_scalar_as<double>(loc, name, H5T_NATIVE_DOUBLE, H5T_FLOAT, "a floating-point number");
}

std::int64_t read_int64_scalar(hid_t loc, const std::string& name) {
  return read_scalar_as<std::int64_t>(loc, name, H5T_NATIVE_INT64, H5T_INTEGER, "an integer");
}

// ---- extendible row datasets --------------------------------------------------------------------

Handle create_extendible(hid_t loc, const std::string& name, hid_t file_type, hsize_t columns, hsize_t chunk_rows) {
  const std::string object = where(loc, name), file = file_name_of(loc);
  const int rank = columns > 0 ? 2 : 1;
  const hsize_t dims[2] = {0, columns};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, columns};
  const hsize_t chunk[2] = {chunk_rows > 0 ? chunk_rows : 1, columns};
  Handle space =
      checked(H5Screate_simple(rank, dims, maxdims), H5Sclose, "cannot create the dataspace of", object, file);
  Handle dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot create the properties of", object, file);
  check(H5Pset_chunk(dcpl.get(), rank, chunk), "cannot set the chunk size of", object, file);
  return checked(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose,
                 "cannot create dataset", object, file);
}

hsize_t row_count(hid_t dataset) {
  Handle space = dataspace_of(dataset);
  const auto dims = dims_of(space.get(), object_name_of(dataset), file_name_of(dataset));
  if (dims.empty())
    throw Hdf5Error("HDF5: dataset '" + object_name_of(dataset) + "' in file '" + file_name_of(dataset) +
                    "' is a scalar, expected rows");
  return dims[0];
}

hsize_t column_count(hid_t dataset) {
  Handle space = dataspace_of(dataset);
  const auto dims = dims_of(space.get(), object_name_of(dataset), file_name_of(dataset));
  return dims.size() >= 2 ? dims[1] : 0;
}

void resize_rows(hid_t dataset, hsize_t rows) {
  const std::string object = object_name_of(dataset), file = file_name_of(dataset);
  Handle space = dataspace_of(dataset);
  auto dims = dims_of(space.get(), object, file);
  if (dims.empty()) throw Hdf5Error("HDF5: dataset '" + object + "' in file '" + file + "' is a scalar");
  dims[0] = rows;
  check(H5Dset_extent(dataset, dims.data()), "cannot resize dataset", object, file);
}

void write_rows(hid_t dataset, hid_t mem_type, hsize_t first, hsize_t rows, const void* values) {
  const std::string object = object_name_of(dataset), file = file_name_of(dataset);
  Handle space = dataspace_of(dataset);
  auto dims = dims_of(space.get(), object, file);
  if (dims.empty() || dims.size() > 2)
    throw Hdf5Error("HDF5: dataset '" + object + "' in file '" + file + "' is not a 1-D or 2-D array");
  if (first > dims[0])
    throw Hdf5Error("HDF5: cannot write row " + std::to_string(first) + " of dataset '" + object + "' in file '" +
                    file + "', which has " + std::to_string(dims[0]) + " rows");
  if (rows == 0) return;
  if (first + rows > dims[0]) {
    dims[0] = first + rows;
    check(H5Dset_extent(dataset, dims.data()), "cannot extend dataset", object, file);
    space = dataspace_of(dataset);
  }
  const int rank = static_cast<int>(dims.size());
  const hsize_t start[2] = {first, 0};
  const hsize_t count[2] = {rows, rank == 2 ? dims[1] : 1};
  check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
        "cannot select rows of dataset", object, file);
  Handle memspace = checked(H5Screate_simple(rank, count, nullptr), H5Sclose,
                            "cannot create a memory dataspace for dataset", object, file);
  check(H5Dwrite(dataset, mem_type, memspace.get(), space.get(), H5P_DEFAULT, values), "cannot write dataset", object,
        file);
}

void append_rows(hid_t dataset, hid_t mem_type, hsize_t rows, const void* values) {
  write_rows(dataset, mem_type, row_count(dataset), rows, values);
}

}  // namespace sloshwing::io

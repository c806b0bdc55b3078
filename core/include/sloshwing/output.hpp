#pragma once
// What a plugin hands the core for output. Plugins never include VTK or HDF5: they describe
// datasets and scalars in these plain types and the core writes the files.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace sloshwing {

// VTK cell types (the numbers are VTK's own, so the writer passes them through).
enum class CellShape : std::uint8_t { vertex = 1, polyline = 4, triangle = 5, polygon = 7, quad = 9 };

// A named array of `components` values per point or per cell.
struct FieldArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // size = components * (points or cells)
};

// Points, cells and fields of one snapshot. `unstructured` datasets (meshes) become .vtu files;
// the others (particles, outlines) become .vtp files.
struct Dataset {
  bool unstructured = false;
  std::vector<std::array<double, 3>> points;
  std::vector<CellShape> shapes;
  std::vector<std::int64_t> offsets{0};  // cell i spans connectivity[offsets[i], offsets[i+1])
  std::vector<std::int64_t> connectivity;
  std::vector<FieldArray> point_data, cell_data;

  std::int64_t add_point(double x, double y, double z = 0) {
    points.push_back({x, y, z});
    return static_cast<std::int64_t>(points.size()) - 1;
  }
  void add_cell(CellShape shape, std::initializer_list<std::int64_t> ids) {
    add_cell(shape, std::vector<std::int64_t>(ids));
  }
  void add_cell(CellShape shape, const std::vector<std::int64_t>& ids) {
    shapes.push_back(shape);
    connectivity.insert(connectivity.end(), ids.begin(), ids.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  std::size_t cell_count() const { return shapes.size(); }
};

// Receives a plugin's datasets at an output step. `series` names a time series ("particles",
// "outline"); the core prefixes the role, so files are e.g. fuel_particles_000120.vtp and one
// fuel_particles.pvd lists them all.
class FieldSink {
 public:
  virtual ~FieldSink() = default;
  virtual void add(const std::string& series, Dataset dataset) = 0;
};

// Receives a plugin's scalars at every history step ("energy", "sloshing_mass", ...). Keep the
// same names every step: the first step fixes the set of columns in the HDF5 history.
class ScalarSink {
 public:
  virtual ~ScalarSink() = default;
  virtual void add(const std::string& name, double value) = 0;
  // A count of the work the step took (its inner iterations over all trials, solves retried),
  // which a repeated trial of the step adds to by design. Written to the history like any scalar;
  // `sloshwing contract` leaves it out where it checks that uncommitted trials leave no trace (and
  // compares it everywhere else: a restart or another thread count must give the same count).
  virtual void add_work(const std::string& name, double value) { add(name, value); }
};

// Receives a plugin's profiles at every output step: named arrays along a line of the model
// ("surface_cp" around an aerofoil's wall), written as rows of /profiles/<role>/<name> in the HDF5
// history. Keep the same names and lengths every step: the first output step fixes them.
class ProfileSink {
 public:
  virtual ~ProfileSink() = default;
  virtual void add(const std::string& name, std::vector<double> values) = 0;
};

}  // namespace sloshwing

#include "vtk_series_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace sloshwing::io {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& series, const std::string& what) {
  throw std::runtime_error("VTK output, series '" + series + "': " + what);
}

// Names become file names, so path separators would escape output_dir.
void check_name(const std::string& kind, const std::string& name) {
  if (name.empty() || name.find_first_of("/\\") != std::string::npos || name.find('\0') != std::string::npos)
    throw std::runtime_error("VTK output: invalid " + kind + " name '" + name + "'");
}

// Shapes are cast from plain integers by plugins, so check the value and the point count: VTK
// would write a malformed cell silently and ParaView would fail (or crash) on reading.
void check_cell(const std::string& series, std::size_t i, CellShape shape, std::int64_t n) {
  bool ok = false;
  switch (shape) {
    case CellShape::vertex: ok = n == 1; break;
    case CellShape::polyline: ok = n >= 2; break;
    case CellShape::triangle: ok = n == 3; break;
    case CellShape::polygon: ok = n >= 3; break;
    case CellShape::quad: ok = n == 4; break;
    default:
      fail(series, "cell " + std::to_string(i) + " has unknown shape " + std::to_string(static_cast<int>(shape)));
  }
  if (!ok)
    fail(series, "cell " + std::to_string(i) + " (VTK type " + std::to_string(static_cast<int>(shape)) +
                     ") has an invalid number of points: " + std::to_string(n));
}

void check_topology(const std::string& series, const Dataset& d) {
  const auto& off = d.offsets;
  if (off.size() != d.shapes.size() + 1 || off.front() != 0 ||
      off.back() != static_cast<std::int64_t>(d.connectivity.size()))
    fail(series, "offsets do not match shapes and connectivity (" + std::to_string(off.size()) + " offsets, " +
                     std::to_string(d.shapes.size()) + " cells, " + std::to_string(d.connectivity.size()) +
                     " connectivity entries)");
  for (std::size_t i = 0; i < d.shapes.size(); ++i) {
    if (off[i + 1] < off[i]) fail(series, "offsets decrease at cell " + std::to_string(i));
    check_cell(series, i, d.shapes[i], off[i + 1] - off[i]);
  }
  const auto n_points = static_cast<std::int64_t>(d.points.size());
  for (std::size_t k = 0; k < d.connectivity.size(); ++k) {
    const std::int64_t id = d.connectivity[k];
    if (id < 0 || id >= n_points)
      fail(series, "connectivity index " + std::to_string(id) + " at position " + std::to_string(k) +
                       " is out of range (" + std::to_string(n_points) + " points)");
  }
}

// `order[t]` is the source tuple of output tuple t (polydata regroups its cells).
void add_arrays(const std::string& series, const char* kind, const std::vector<FieldArray>& arrays, std::size_t count,
                const std::vector<std::size_t>* order, vtkDataSetAttributes* out) {
  std::set<std::string> names;
  for (const FieldArray& a : arrays) {
    if (a.name.empty()) fail(series, std::string(kind) + " array without a name");
    // Same-named arrays would shadow each other in every reader.
    if (!names.insert(a.name).second) fail(series, std::string(kind) + " array '" + a.name + "' given twice");
    if (a.components < 1)
      fail(series, std::string(kind) + " array '" + a.name + "' has " + std::to_string(a.components) + " components");
    const std::size_t nc = static_cast<std::size_t>(a.components);
    if (a.values.size() != nc * count)
      fail(series, std::string(kind) + " array '" + a.name + "' has " + std::to_string(a.values.size()) +
                       " values, expected " + std::to_string(nc) + " components x " + std::to_string(count) + " = " +
                       std::to_string(nc * count));
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(a.name.c_str());
    arr->SetNumberOfComponents(a.components);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(count));
    double* dst = arr->GetPointer(0);
    for (std::size_t t = 0; t < count; ++t) {
      const std::size_t src = order ? (*order)[t] : t;
      std::copy_n(a.values.begin() + static_cast<std::ptrdiff_t>(src * nc), nc, dst + t * nc);
    }
    out->AddArray(arr);
  }
}

vtkSmartPointer<vtkPoints> make_points(const Dataset& d) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();  // keep full precision; float would lose structural detail
  points->SetNumberOfPoints(static_cast<vtkIdType>(d.points.size()));
  for (std::size_t i = 0; i < d.points.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), d.points[i].data());
  return points;
}

void insert_cell(vtkCellArray* cells, const Dataset& d, std::size_t i, std::vector<vtkIdType>& ids) {
  ids.assign(d.connectivity.begin() + d.offsets[i], d.connectivity.begin() + d.offsets[i + 1]);
  cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
}

vtkSmartPointer<vtkPolyData> to_polydata(const std::string& series, const Dataset& d) {
  // vtkPolyData numbers its cells verts, then lines, then polys, so cell data must be regrouped
  // in that order (stable, to keep the plugin's order within each group).
  auto group = [](CellShape s) { return s == CellShape::vertex ? 0 : s == CellShape::polyline ? 1 : 2; };
  std::vector<std::size_t> order(d.cell_count());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return group(d.shapes[a]) < group(d.shapes[b]); });

  vtkNew<vtkCellArray> verts, lines, polys;
  vtkCellArray* target[3] = {verts, lines, polys};
  std::vector<vtkIdType> ids;
  for (std::size_t i : order) insert_cell(target[group(d.shapes[i])], d, i, ids);

  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(make_points(d));
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->SetPolys(polys);
  add_arrays(series, "point", d.point_data, d.points.size(), nullptr, pd->GetPointData());
  add_arrays(series, "cell", d.cell_data, d.cell_count(), &order, pd->GetCellData());
  return pd;
}

vtkSmartPointer<vtkUnstructuredGrid> to_grid(const std::string& series, const Dataset& d) {
  vtkNew<vtkCellArray> cells;
  std::vector<int> types(d.cell_count());
  std::vector<vtkIdType> ids;
  for (std::size_t i = 0; i < d.cell_count(); ++i) {
    types[i] = static_cast<int>(d.shapes[i]);  // CellShape values are VTK's cell type numbers
    insert_cell(cells, d, i, ids);
  }
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(make_points(d));
  ug->SetCells(types.data(), cells);
  add_arrays(series, "point", d.point_data, d.points.size(), nullptr, ug->GetPointData());
  add_arrays(series, "cell", d.cell_data, d.cell_count(), nullptr, ug->GetCellData());
  return ug;
}

// Writes to a temporary name first: a run killed mid-write (or a restart rewriting the same step)
// must never leave a truncated file under a name the .pvd lists.
template <class Writer>
void write_vtk(const std::string& series, vtkDataObject* data, const fs::path& path) {
  fs::path tmp = path;
  tmp += ".tmp";
  vtkNew<Writer> w;
  w->SetFileName(tmp.string().c_str());
  w->SetInputData(data);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();    // raw binary: base64 would add a third to the size
  w->SetCompressorTypeToZLib();  // zlib is bundled with VTK, so always available
  w->SetHeaderTypeToUInt64();    // block headers that cannot overflow on large meshes
  if (w->Write() != 1 || w->GetErrorCode() != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    fail(series, "cannot write " + path.string());
  }
  fs::rename(tmp, path);
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_unescape(std::string_view s) {
  static const std::pair<std::string_view, char> entities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    bool done = false;
    for (const auto& [ent, c] : entities)
      if (s.substr(i, ent.size()) == ent) {
        out += c;
        i += ent.size();
        done = true;
        break;
      }
    if (!done) out += s[i++];
  }
  return out;
}

// Value of ` key="..."` inside one element; only the format write_pvd() produces is supported.
bool xml_attribute(std::string_view element, std::string_view key, std::string& value) {
  std::string pattern(" ");  // built by appending: GCC 12 warns falsely (-Wrestrict) on " " + key
  pattern.append(key).append("=\"");
  const std::size_t begin = element.find(pattern);
  if (begin == std::string_view::npos) return false;
  const std::size_t start = begin + pattern.size();
  const std::size_t end = element.find('"', start);
  if (end == std::string_view::npos) return false;
  value = xml_unescape(element.substr(start, end - start));
  return true;
}

// Shortest text that reads back to the same double, independent of the global locale.
std::string format_time(double t) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, t);
  return std::string(buf, r.ptr);
}

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path output_dir) : output_dir_(std::move(output_dir)) {}

void VtkSeriesWriter::begin_snapshot(const std::string& prefix, long step, double time) {
  check_name("prefix", prefix);
  if (step < 0) throw std::runtime_error("VTK output: negative step " + std::to_string(step));
  // A NaN or infinite timestep would make the .pvd unreadable for ParaView.
  if (!std::isfinite(time)) throw std::runtime_error("VTK output: non-finite time at step " + std::to_string(step));
  prefix_ = prefix;
  step_ = step;
  time_ = time;
}

void VtkSeriesWriter::add(const std::string& series, Dataset dataset) {
  if (prefix_.empty()) throw std::logic_error("VtkSeriesWriter::add() before begin_snapshot()");
  check_name("series", series);
  const std::string name = prefix_ + "_" + series;
  check_topology(name, dataset);

  char step[32];
  std::snprintf(step, sizeof step, "%06ld", step_);
  const std::string file = name + "_" + step + (dataset.unstructured ? ".vtu" : ".vtp");
  fs::create_directories(output_dir_ / "vtk");
  const fs::path path = output_dir_ / "vtk" / file;
  if (dataset.unstructured)
    write_vtk<vtkXMLUnstructuredGridWriter>(name, to_grid(name, dataset), path);
  else
    write_vtk<vtkXMLPolyDataWriter>(name, to_polydata(name, dataset), path);

  // Writing the same step again (a restart repeating its first output) replaces the entry.
  auto& entries = series_[name];
  const std::string rel = "vtk/" + file;
  std::erase_if(entries, [&](const Entry& e) { return e.file == rel; });
  entries.push_back({time_, rel});
  added_ = true;
  write_pvd(name);
}

void VtkSeriesWriter::resume_at(double time) {
  if (added_) throw std::logic_error("VtkSeriesWriter::resume_at() after add()");
  std::error_code ec;
  if (!fs::is_directory(output_dir_, ec)) return;  // nothing written before
  // Collected first: rewriting files while iterating the directory could list them twice.
  std::vector<fs::path> pvds;
  for (const auto& item : fs::directory_iterator(output_dir_))
    if (item.is_regular_file() && item.path().extension() == ".pvd") pvds.push_back(item.path());
  for (const fs::path& path : pvds) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw std::runtime_error("VTK output: cannot read " + path.string());
    const std::string s = text.str();

    std::vector<Entry> kept;
    for (std::size_t pos = s.find("<DataSet"); pos != std::string::npos; pos = s.find("<DataSet", pos)) {
      const std::size_t end = s.find('>', pos);
      const std::string_view element = std::string_view(s).substr(pos, end == std::string::npos ? end : end - pos);
      std::string t_text, file;
      double t = 0;
      const bool ok = xml_attribute(element, "timestep", t_text) && xml_attribute(element, "file", file) &&
                      std::from_chars(t_text.data(), t_text.data() + t_text.size(), t).ec == std::errc();
      // A broken collection is not silently dropped: it would lose the earlier run's history.
      if (!ok)
        throw std::runtime_error("VTK output: cannot parse " + path.string() + " near offset " + std::to_string(pos));
      if (!(t > time + 1e-12 * std::max(std::abs(time), std::abs(t)))) kept.push_back({t, file});
      if (end == std::string::npos) break;
      pos = end;
    }
    const std::string name = path.stem().string();
    series_[name] = std::move(kept);
    write_pvd(name);
  }
}

std::vector<std::filesystem::path> VtkSeriesWriter::series_files() const {
  std::vector<fs::path> files;
  for (const auto& [name, entries] : series_) files.push_back(output_dir_ / (name + ".pvd"));
  return files;
}

// Rewritten whole after every snapshot via a temporary file and rename(), which replaces the old
// file atomically, so a killed run always leaves a complete, valid collection.
void VtkSeriesWriter::write_pvd(const std::string& name) const {
  const fs::path path = output_dir_ / (name + ".pvd");
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    for (const Entry& e : series_.at(name))
      out << "    <DataSet timestep=\"" << format_time(e.time) << "\" group=\"\" part=\"0\" file=\""
          << xml_escape(e.file) << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    out.close();
    if (!out) throw std::runtime_error("VTK output: cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

}  // namespace sloshwing::io

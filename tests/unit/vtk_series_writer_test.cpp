#include "io/vtk_series_writer.hpp"

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using sloshwing::CellShape;
using sloshwing::Dataset;
using sloshwing::io::VtkSeriesWriter;

namespace {

// A fresh directory per test, removed afterwards, so tests cannot see each other's files.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path =
        fs::temp_directory_path() / ("sloshwing_vtk_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Snapshot k of 3: times chosen so that only full precision reads back exactly (0.1 + 0.2 != 0.3).
const long kSteps[3] = {0, 10, 20};
const double kTimes[3] = {0.0, 0.1, 0.1 + 0.2};

// 4 particles as vertex cells plus a closed polyline outline through them. The outline is added
// first so the test sees the writer regroup cell data into VTK's verts-then-lines order.
Dataset particles(int k) {
  Dataset d;
  std::vector<double> pressure, velocity;
  for (int i = 0; i < 4; ++i) {
    d.add_point(i + k, 0.5 * i, 0.25);
    pressure.push_back(100.0 * k + i);
    velocity.insert(velocity.end(), {1.0 * i, 1.0 * k, -1.0 * i});
  }
  d.add_cell(CellShape::polyline, {0, 1, 2, 3, 0});
  for (std::int64_t i = 0; i < 4; ++i) d.add_cell(CellShape::vertex, {i});
  d.point_data.push_back({"pressure", 1, pressure});
  d.point_data.push_back({"velocity", 3, velocity});
  d.cell_data.push_back({"tag", 1, {10, 0, 1, 2, 3}});  // polyline first, as added
  return d;
}

// Two quads side by side on a 3 x 2 grid of points.
Dataset mesh(int k) {
  Dataset d;
  d.unstructured = true;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) d.add_point(i, j, 0.1 * k);
  d.add_cell(CellShape::quad, {0, 1, 4, 3});
  d.add_cell(CellShape::quad, {1, 2, 5, 4});
  d.cell_data.push_back({"thickness", 1, {1.0 + k, 2.0 + k}});
  return d;
}

void write_snapshot(VtkSeriesWriter& w, int k) {
  w.begin_snapshot("fuel", kSteps[k], kTimes[k]);
  w.add("particles", particles(k));
  w.begin_snapshot("structure", kSteps[k], kTimes[k]);
  w.add("mesh", mesh(k));
}

// (timestep, file) of every DataSet element, read independently of the writer's own parser.
std::vector<std::pair<double, std::string>> read_pvd(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  static const std::regex entry(R"re(<DataSet\s[^>]*timestep="([^"]*)"[^>]*file="([^"]*)")re");
  std::vector<std::pair<double, std::string>> out;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1].str()), (*it)[2].str());
  return out;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string error_of(VtkSeriesWriter& w, const std::string& series, Dataset d) {
  try {
    w.add(series, std::move(d));
  } catch (const std::runtime_error& e) { return e.what(); }
  return "";
}

}  // namespace

TEST(VtkSeriesWriter, WritesReadableFilesAndCollections) {
  TempDir dir;
  VtkSeriesWriter w(dir.path);
  for (int k = 0; k < 3; ++k) write_snapshot(w, k);

  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE("snapshot " + std::to_string(k));
    char step[16];
    std::snprintf(step, sizeof step, "%06ld", kSteps[k]);
    const fs::path vtp = dir.path / "vtk" / ("fuel_particles_" + std::string(step) + ".vtp");
    const fs::path vtu = dir.path / "vtk" / ("structure_mesh_" + std::string(step) + ".vtu");
    ASSERT_TRUE(fs::exists(vtp)) << vtp;
    ASSERT_TRUE(fs::exists(vtu)) << vtu;
    EXPECT_NE(read_text(vtp).find("vtkZLibDataCompressor"), std::string::npos);
    EXPECT_NE(read_text(vtp).find("format=\"appended\""), std::string::npos);

    vtkNew<vtkXMLPolyDataReader> pr;
    pr->SetFileName(vtp.string().c_str());
    pr->Update();
    vtkPolyData* pd = pr->GetOutput();
    ASSERT_EQ(pd->GetNumberOfPoints(), 4);
    ASSERT_EQ(pd->GetNumberOfCells(), 5);
    EXPECT_EQ(pd->GetNumberOfVerts(), 4);
    EXPECT_EQ(pd->GetNumberOfLines(), 1);
    EXPECT_EQ(pd->GetCell(4)->GetNumberOfPoints(), 5);  // the closed outline, after the verts
    vtkDataArray* pressure = pd->GetPointData()->GetArray("pressure");
    vtkDataArray* velocity = pd->GetPointData()->GetArray("velocity");
    vtkDataArray* tag = pd->GetCellData()->GetArray("tag");
    ASSERT_NE(pressure, nullptr);
    ASSERT_NE(velocity, nullptr);
    ASSERT_NE(tag, nullptr);
    ASSERT_EQ(pressure->GetNumberOfComponents(), 1);
    ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
    ASSERT_EQ(tag->GetNumberOfTuples(), 5);
    for (int i = 0; i < 4; ++i) {
      double p[3];
      pd->GetPoint(i, p);
      EXPECT_EQ(p[0], i + k);
      EXPECT_EQ(p[1], 0.5 * i);
      EXPECT_EQ(p[2], 0.25);
      EXPECT_EQ(pressure->GetComponent(i, 0), 100.0 * k + i);
      EXPECT_EQ(velocity->GetComponent(i, 0), 1.0 * i);
      EXPECT_EQ(velocity->GetComponent(i, 1), 1.0 * k);
      EXPECT_EQ(velocity->GetComponent(i, 2), -1.0 * i);
      EXPECT_EQ(tag->GetComponent(i, 0), i);  // verts come first in VTK's cell numbering
    }
    EXPECT_EQ(tag->GetComponent(4, 0), 10);

    vtkNew<vtkXMLUnstructuredGridReader> ur;
    ur->SetFileName(vtu.string().c_str());
    ur->Update();
    vtkUnstructuredGrid* ug = ur->GetOutput();
    ASSERT_EQ(ug->GetNumberOfPoints(), 6);
    ASSERT_EQ(ug->GetNumberOfCells(), 2);
    EXPECT_EQ(ug->GetCellType(0), static_cast<int>(CellShape::quad));
    EXPECT_EQ(ug->GetCellType(1), static_cast<int>(CellShape::quad));
    vtkDataArray* thickness = ug->GetCellData()->GetArray("thickness");
    ASSERT_NE(thickness, nullptr);
    EXPECT_EQ(thickness->GetComponent(0, 0), 1.0 + k);
    EXPECT_EQ(thickness->GetComponent(1, 0), 2.0 + k);
    double p[3];
    ug->GetPoint(5, p);
    EXPECT_EQ(p[0], 2);
    EXPECT_EQ(p[1], 1);
    EXPECT_EQ(p[2], 0.1 * k);
  }

  const auto pvd = read_pvd(dir.path / "fuel_particles.pvd");
  ASSERT_EQ(pvd.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(pvd[k].first, kTimes[k]);  // exact: full precision
  EXPECT_EQ(pvd[2].second, "vtk/fuel_particles_000020.vtp");
  EXPECT_EQ(read_pvd(dir.path / "structure_mesh.pvd").size(), 3u);
  EXPECT_EQ(w.series_files().size(), 2u);
  EXPECT_FALSE(fs::exists(dir.path / "fuel_particles.pvd.tmp"));
}

TEST(VtkSeriesWriter, ResumeDropsLaterSnapshots) {
  TempDir dir;
  {
    VtkSeriesWriter first(dir.path);
    for (int k = 0; k < 3; ++k) write_snapshot(first, k);
  }

  VtkSeriesWriter w(dir.path);
  w.resume_at(kTimes[1]);
  EXPECT_EQ(w.series_files().size(), 2u);
  for (const char* name : {"fuel_particles.pvd", "structure_mesh.pvd"}) {
    const auto pvd = read_pvd(dir.path / name);
    ASSERT_EQ(pvd.size(), 2u) << name;
    EXPECT_EQ(pvd[0].first, kTimes[0]);
    EXPECT_EQ(pvd[1].first, kTimes[1]);
  }

  // Repeating the restart step replaces its entry instead of listing it twice.
  w.begin_snapshot("fuel", kSteps[1], kTimes[1]);
  w.add("particles", particles(1));
  EXPECT_EQ(read_pvd(dir.path / "fuel_particles.pvd").size(), 2u);

  w.begin_snapshot("fuel", kSteps[2], kTimes[2]);
  w.add("particles", particles(2));
  const auto pvd = read_pvd(dir.path / "fuel_particles.pvd");
  ASSERT_EQ(pvd.size(), 3u);
  EXPECT_EQ(pvd[2].first, kTimes[2]);
  EXPECT_EQ(pvd[2].second, "vtk/fuel_particles_000020.vtp");
}

TEST(VtkSeriesWriter, ResumeToleratesRoundoff) {
  TempDir dir;
  {
    VtkSeriesWriter first(dir.path);
    for (int k = 0; k < 3; ++k) write_snapshot(first, k);
  }
  VtkSeriesWriter w(dir.path);
  w.resume_at(kTimes[1] * (1 - 1e-14));  // within 1e-12 relative: snapshot 1 stays
  EXPECT_EQ(read_pvd(dir.path / "fuel_particles.pvd").size(), 2u);
}

TEST(VtkSeriesWriter, ResumeWithoutEarlierOutputIsEmpty) {
  TempDir dir;
  VtkSeriesWriter w(dir.path / "missing");
  w.resume_at(1.0);
  EXPECT_TRUE(w.series_files().empty());
}

TEST(VtkSeriesWriter, RejectsWrongArraySize) {
  TempDir dir;
  VtkSeriesWriter w(dir.path);
  w.begin_snapshot("fuel", 0, 0.0);
  Dataset d = particles(0);
  d.point_data[1].values.pop_back();  // velocity: 11 values for 4 points x 3 components
  const std::string msg = error_of(w, "particles", std::move(d));
  EXPECT_NE(msg.find("fuel_particles"), std::string::npos) << msg;
  EXPECT_NE(msg.find("velocity"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(dir.path / "fuel_particles.pvd"));

  Dataset c = mesh(0);
  c.cell_data[0].values.push_back(3.0);
  EXPECT_THROW(w.add("mesh", std::move(c)), std::runtime_error);
}

TEST(VtkSeriesWriter, RejectsBadConnectivity) {
  TempDir dir;
  VtkSeriesWriter w(dir.path);
  w.begin_snapshot("structure", 0, 0.0);
  Dataset d = mesh(0);
  d.connectivity[3] = 6;  // only points 0..5 exist
  const std::string msg = error_of(w, "mesh", std::move(d));
  EXPECT_NE(msg.find("structure_mesh"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;

  Dataset bad_quad = mesh(0);
  bad_quad.add_cell(CellShape::quad, {0, 1, 2});
  bad_quad.cell_data[0].values.push_back(0.0);
  EXPECT_THROW(w.add("mesh", std::move(bad_quad)), std::runtime_error);
}

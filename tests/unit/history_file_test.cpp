// Unit tests of the HDF5 history writer: the file is read back with the plain HDF5 C API.
#include "io/history_file.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sloshwing::Loads;
using sloshwing::Motion;
using sloshwing::io::HistoryFile;
using sloshwing::io::HistoryRow;
using sloshwing::io::ProfileRow;
using sloshwing::io::RunInfo;

namespace {

class HistoryFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the tests provoke errors; keep the output clean
    dir_ = sloshwing::test::scratch_dir();
    path_ = dir_ / "history.h5";
  }
  fs::path dir_, path_;
};

RunInfo run_info() {
  RunInfo info;
  info.case_text = "[structure]\nmass = 1.5\n# ünïcode comment\n";
  info.case_path = "/cases/wing.toml";
  info.plugins = {{"aerodynamics", "theodorsen 1.0.0 /lib/libtheodorsen.so"}, {"fuel", "sph 0.3.1 /lib/libsph.so"}};
  info.sloshwing_version = "0.1.0";
  return info;
}

HistoryRow make_row(long step) {
  HistoryRow row;
  row.step = step;
  row.t = 0.1 * static_cast<double>(step);
  const double s = static_cast<double>(step);
  row.motion = Motion{s + 0.1, s + 0.2, s + 0.3, s + 0.4, s + 0.5, s + 0.6, s + 0.7, s + 0.8, s + 0.9};
  row.loads["aerodynamics"] = Loads{10 + s, 20 + s, 30 + s};
  row.loads["fuel"] = Loads{-1 - s, -2 - s, -3 - s};
  row.loads["total"] = row.loads["aerodynamics"] + row.loads["fuel"];
  row.iterations = static_cast<int>(3 + step);
  row.residual = 1e-9 * (1 + s);
  row.converged = step % 2 == 0;
  row.scalars["fuel"]["energy"] = 100 + s;
  row.scalars["fuel"]["sloshing_mass"] = 0.25 + s;
  row.scalars["aerodynamics"]["cl"] = 0.5 * s;
  return row;
}

// ---- reading with the plain C API ----------------------------------------------------------------

struct Array {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

Array read_array(hid_t file, const std::string& name) {
  Array a;
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return a;
  const hid_t s = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(s);
  a.dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(s, a.dims.data(), nullptr);
  a.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  if (!a.values.empty()) {
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()), 0) << name;
  }
  H5Sclose(s);
  H5Dclose(d);
  return a;
}

std::vector<std::int64_t> read_integers(hid_t file, const std::string& name) {
  std::vector<std::int64_t> v;
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return v;
  const hid_t t = H5Dget_type(d);
  EXPECT_EQ(H5Tget_class(t), H5T_INTEGER) << name;
  H5Tclose(t);
  const hid_t s = H5Dget_space(d);
  v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  if (!v.empty()) { EXPECT_GE(H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name; }
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

std::string read_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " @" << name;
  if (a < 0) return {};
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  char* text = nullptr;
  EXPECT_GE(H5Aread(a, t, &text), 0) << object << " @" << name;
  std::string value = text ? text : "";
  if (text) H5free_memory(text);
  H5Tclose(t);
  H5Aclose(a);
  return value;
}

// Opened as the history writer opens its files, without HDF5's file lock: HDF5 refuses to open a
// file again in the same process with other locking than it is open with, and these tests read
// histories whose writer is still open.
hid_t open_read_only(const fs::path& path) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_file_locking(fapl, 0, 1);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  EXPECT_GE(f, 0) << path;
  return f;
}

std::vector<std::int64_t> steps_of(const fs::path& path) {
  const hid_t f = open_read_only(path);
  auto v = read_integers(f, "/history/step");
  H5Fclose(f);
  return v;
}

// ---- tests ---------------------------------------------------------------------------------------

TEST_F(HistoryFileTest, RoundTripOfSeveralRows) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    EXPECT_EQ(h.rows(), 0);
    for (long step = 0; step < 3; ++step) {
      HistoryRow row = make_row(step);
      if (step == 1) row.scalars["fuel"].erase("sloshing_mass");  // missing -> NaN
      if (step == 2) row.loads.erase("fuel");                     // missing role -> NaN
      h.append(row);
      EXPECT_EQ(h.rows(), step + 1);
    }
  }

  const hid_t f = open_read_only(path_);
  ASSERT_GE(f, 0);
  const RunInfo info = run_info();
  EXPECT_EQ(read_attribute(f, "/", "case_text"), info.case_text);
  EXPECT_EQ(read_attribute(f, "/", "case_path"), info.case_path);
  EXPECT_EQ(read_attribute(f, "/", "sloshwing_version"), info.sloshwing_version);
  EXPECT_EQ(read_attribute(f, "/plugins", "aerodynamics"), info.plugins.at("aerodynamics"));
  EXPECT_EQ(read_attribute(f, "/plugins", "fuel"), info.plugins.at("fuel"));
  EXPECT_EQ(read_attribute(f, "/history/motion", "columns"), "x y theta vx vy omega ax ay alpha");
  EXPECT_EQ(read_attribute(f, "/history/loads/total", "columns"), "fx fy mz");

  EXPECT_EQ(read_integers(f, "/history/step"), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(read_integers(f, "/history/iterations"), (std::vector<std::int64_t>{3, 4, 5}));
  EXPECT_EQ(read_integers(f, "/history/converged"), (std::vector<std::int64_t>{1, 0, 1}));

  const Array t = read_array(f, "/history/t");
  ASSERT_EQ(t.dims, (std::vector<hsize_t>{3}));
  const Array residual = read_array(f, "/history/residual");
  const Array motion = read_array(f, "/history/motion");
  ASSERT_EQ(motion.dims, (std::vector<hsize_t>{3, 9}));
  for (long step = 0; step < 3; ++step) {
    const HistoryRow row = make_row(step);
    const auto i = static_cast<std::size_t>(step);
    EXPECT_EQ(t.values[i], row.t);
    EXPECT_EQ(residual.values[i], row.residual);
    const auto m = row.motion.as_array();
    for (std::size_t c = 0; c < 9; ++c) EXPECT_EQ(motion.values[9 * i + c], m[c]) << step << " " << c;
  }

  for (const char* role : {"aerodynamics", "fuel", "total"}) {
    const Array loads = read_array(f, std::string("/history/loads/") + role);
    ASSERT_EQ(loads.dims, (std::vector<hsize_t>{3, 3})) << role;
    for (long step = 0; step < 3; ++step) {
      const auto i = static_cast<std::size_t>(step);
      if (step == 2 && std::string(role) == "fuel") {
        for (std::size_t c = 0; c < 3; ++c) EXPECT_TRUE(std::isnan(loads.values[3 * i + c]));
        continue;
      }
      const Loads l = make_row(step).loads.at(role);
      EXPECT_EQ(loads.values[3 * i + 0], l.fx);
      EXPECT_EQ(loads.values[3 * i + 1], l.fy);
      EXPECT_EQ(loads.values[3 * i + 2], l.mz);
    }
  }

  const Array energy = read_array(f, "/history/scalars/fuel/energy");
  EXPECT_EQ(energy.values, (std::vector<double>{100, 101, 102}));
  const Array cl = read_array(f, "/history/scalars/aerodynamics/cl");
  EXPECT_EQ(cl.values, (std::vector<double>{0, 0.5, 1.0}));
  const Array mass = read_array(f, "/history/scalars/fuel/sloshing_mass");
  ASSERT_EQ(mass.values.size(), 3u);
  EXPECT_EQ(mass.values[0], 0.25);
  EXPECT_TRUE(std::isnan(mass.values[1]));
  EXPECT_EQ(mass.values[2], 2.25);

  // Extendible and chunked.
  const hid_t d = H5Dopen2(f, "/history/motion", H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  hsize_t dims[2], maxdims[2];
  H5Sget_simple_extent_dims(s, dims, maxdims);
  EXPECT_EQ(maxdims[0], H5S_UNLIMITED);
  EXPECT_EQ(maxdims[1], 9u);
  const hid_t dcpl = H5Dget_create_plist(d);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  H5Pclose(dcpl);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
}

TEST_F(HistoryFileTest, RowsAreOnDiskAfterEachAppend) {
  HistoryFile h = HistoryFile::create(path_, run_info());
  h.append(make_row(0));
  h.append(make_row(1));
  // Copy the file while it is still open: the copy is what a killed process would leave.
  const fs::path copy = dir_ / "copy.h5";
  fs::copy_file(path_, copy);
  EXPECT_EQ(steps_of(copy), (std::vector<std::int64_t>{0, 1}));
}

TEST_F(HistoryFileTest, ResumeKeepsRowsThenAppends) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    for (long step = 0; step < 5; ++step) h.append(make_row(step));
  }
  {
    HistoryFile h = HistoryFile::resume(path_, 3, "");
    EXPECT_EQ(h.rows(), 3);
    HistoryRow row = make_row(10);
    row.scalars["fuel"].erase("energy");
    h.append(row);
    h.append(make_row(11));
    EXPECT_EQ(h.rows(), 5);
  }
  const hid_t f = open_read_only(path_);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_integers(f, "/history/step"), (std::vector<std::int64_t>{0, 1, 2, 10, 11}));
  EXPECT_EQ(read_array(f, "/history/t").values, (std::vector<double>{0.0, 0.1, 0.2, 0.1 * 10, 0.1 * 11}));
  EXPECT_EQ(read_array(f, "/history/motion").dims, (std::vector<hsize_t>{5, 9}));
  EXPECT_EQ(read_array(f, "/history/loads/total").dims, (std::vector<hsize_t>{5, 3}));
  EXPECT_EQ(read_integers(f, "/history/converged").size(), 5u);
  const Array energy = read_array(f, "/history/scalars/fuel/energy");
  ASSERT_EQ(energy.values.size(), 5u);
  EXPECT_EQ(energy.values[2], 102);
  EXPECT_TRUE(std::isnan(energy.values[3]));
  EXPECT_EQ(energy.values[4], 111);
  EXPECT_EQ(read_attribute(f, "/", "case_text"), run_info().case_text);
  H5Fclose(f);
}

TEST_F(HistoryFileTest, AStopIsRecordedAndARestartThatContinuesClearsIt) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    for (long step = 0; step < 4; ++step) h.append(make_row(step));
    h.mark_stopped(sloshwing::io::StopRecord{"aerodynamics", "the Euler flow diverged", 0.4});
  }
  auto stop_of = [&] {
    const hid_t f = open_read_only(path_);
    const hid_t g = H5Gopen2(f, "/history", H5P_DEFAULT);
    const auto r = sloshwing::io::read_stop_record(g);
    H5Gclose(g);
    H5Fclose(f);
    return r;
  };
  const auto stop = stop_of();
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->by, "aerodynamics");
  EXPECT_EQ(stop->reason, "the Euler flow diverged");
  EXPECT_EQ(stop->time, 0.4);
  { HistoryFile h = HistoryFile::resume(path_, 2, ""); }
  EXPECT_FALSE(stop_of().has_value());
}

TEST_F(HistoryFileTest, TheOverridesAndEveryRestartAreRecordedWithTheStopARestartContinued) {
  RunInfo info = run_info();
  info.case_overrides = {"structure.speed_index=0.9", "coupling.relaxation=\"aitken\""};
  {
    HistoryFile h = HistoryFile::create(path_, info);
    for (long step = 0; step < 4; ++step) h.append(make_row(step));
    h.mark_stopped(sloshwing::io::StopRecord{"structure", "the section left its range\nat t = 0.4", 0.4});
  }
  { HistoryFile h = HistoryFile::resume(path_, 2, "step 1: restart_000001.h5, sloshwing 0.1.0"); }
  {
    HistoryFile h = HistoryFile::resume(path_, 2, "");  // no note: the lines stay as they were
    h.append(make_row(2));
  }
  { HistoryFile h = HistoryFile::resume(path_, 3, "step 2: restart_000002.h5, sloshwing 0.1.0, --set a.b=1"); }
  const hid_t f = open_read_only(path_);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_attribute(f, "/", "case_overrides"), "structure.speed_index=0.9\ncoupling.relaxation=\"aitken\"");
  EXPECT_EQ(read_attribute(f, "/", "restarts"),
            "step 1: restart_000001.h5, sloshwing 0.1.0; the history had stopped at t = 0.4 s (structure): the "
            "section left its range\\nat t = 0.4\nstep 2: restart_000002.h5, sloshwing 0.1.0, --set a.b=1");
  H5Fclose(f);
}

TEST_F(HistoryFileTest, AResumedHistoryTakesAScalarTheEarlierRowsLacked) {
  // A restart with a newer plugin that reports one more scalar: the history goes on, the new
  // column NaN before the restart. A fresh history still refuses a name its first row lacked.
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    for (long step = 0; step < 3; ++step) h.append(make_row(step));
    HistoryRow extra = make_row(3);
    extra.scalars["aerodynamics"]["positivity_limited"] = 1;
    EXPECT_THROW(h.append(extra), std::runtime_error);
  }
  {
    HistoryFile h = HistoryFile::resume(path_, 2, "");
    HistoryRow row = make_row(2);
    row.scalars["aerodynamics"]["positivity_limited"] = 7;
    row.scalars["structure"]["alpha"] = 0.5;
    h.append(row);
    EXPECT_EQ(h.rows(), 3);
  }
  const hid_t f = open_read_only(path_);
  ASSERT_GE(f, 0);
  const Array added = read_array(f, "/history/scalars/aerodynamics/positivity_limited");
  ASSERT_EQ(added.values.size(), 3u);
  EXPECT_TRUE(std::isnan(added.values[0]));
  EXPECT_TRUE(std::isnan(added.values[1]));
  EXPECT_EQ(added.values[2], 7);
  EXPECT_EQ(read_array(f, "/history/scalars/structure/alpha").values.size(), 3u);
  EXPECT_EQ(read_array(f, "/history/scalars/aerodynamics/cl").values.size(), 3u);
  H5Fclose(f);
}

TEST_F(HistoryFileTest, ResumeWithTooFewRowsThrows) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    for (long step = 0; step < 5; ++step) h.append(make_row(step));
  }
  try {
    HistoryFile::resume(path_, 6, "");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path_.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5"), std::string::npos) << e.what();
  }
  EXPECT_EQ(steps_of(path_).size(), 5u);  // untouched
  EXPECT_EQ(HistoryFile::resume(path_, 5, "").rows(), 5);
}

TEST_F(HistoryFileTest, ResumeOfAFileWithoutRows) {
  { HistoryFile::create(path_, run_info()); }
  EXPECT_THROW(HistoryFile::resume(path_, 1, ""), std::runtime_error);
  {
    HistoryFile h = HistoryFile::resume(path_, 0, "");
    EXPECT_EQ(h.rows(), 0);
    h.append(make_row(7));
  }
  EXPECT_EQ(steps_of(path_), (std::vector<std::int64_t>{7}));
}

TEST_F(HistoryFileTest, ResumeOfAMissingOrForeignFileThrows) {
  try {
    HistoryFile::resume(dir_ / "missing.h5", 0, "");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos) << e.what();
  }
  const fs::path foreign = dir_ / "foreign.h5";
  const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  EXPECT_THROW(HistoryFile::resume(foreign, 0, ""), std::runtime_error);
}

TEST_F(HistoryFileTest, NewScalarNameIsAnError) {
  HistoryFile h = HistoryFile::create(path_, run_info());
  h.append(make_row(0));
  HistoryRow row = make_row(1);
  row.scalars["fuel"]["surprise"] = 1.0;
  try {
    h.append(row);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("surprise"), std::string::npos) << what;
    EXPECT_NE(what.find("fuel"), std::string::npos) << what;
    EXPECT_NE(what.find("first row"), std::string::npos) << what;
  }
  EXPECT_EQ(h.rows(), 1);

  HistoryRow new_role = make_row(1);
  new_role.loads["gravity"] = Loads{0, -9.81, 0};
  try {
    h.append(new_role);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gravity"), std::string::npos) << e.what();
  }
  EXPECT_EQ(h.rows(), 1);

  // The file is still consistent and takes further rows.
  h.append(make_row(1));
  EXPECT_EQ(h.rows(), 2);
  EXPECT_EQ(steps_of(path_), (std::vector<std::int64_t>{0, 1}));
}

TEST_F(HistoryFileTest, CreateOverwritesAnExistingFile) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    h.append(make_row(0));
    h.append(make_row(1));
  }
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    h.append(make_row(5));
  }
  EXPECT_EQ(steps_of(path_), (std::vector<std::int64_t>{5}));
}

TEST_F(HistoryFileTest, CreateInAMissingDirectoryNamesTheFile) {
  const fs::path bad = dir_ / "no" / "such" / "dir" / "history.h5";
  try {
    HistoryFile::create(bad, run_info());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

TEST_F(HistoryFileTest, ManyRowsCrossChunkBoundaries) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    for (long step = 0; step < 1100; ++step) {
      HistoryRow row;
      row.step = step;
      row.t = 1e-3 * static_cast<double>(step);
      row.loads["total"] = Loads{1, 2, static_cast<double>(step)};
      h.append(row);
    }
  }
  const auto steps = steps_of(path_);
  ASSERT_EQ(steps.size(), 1100u);
  for (std::size_t i = 0; i < steps.size(); ++i) ASSERT_EQ(steps[i], static_cast<std::int64_t>(i));
}

}  // namespace

namespace {

ProfileRow make_profiles(long step) {
  ProfileRow row;
  row.step = step;
  row.t = 0.1 * static_cast<double>(step);
  const double s = static_cast<double>(step);
  row.profiles["aerodynamics"]["surface_cp"] = {s, s + 0.5, s - 0.5};
  row.profiles["aerodynamics"]["surface_x_over_c"] = {0, 0.5, 1};
  return row;
}

}  // namespace

TEST_F(HistoryFileTest, ProfilesAreRowsOfTheOutputSteps) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    h.append_profiles(ProfileRow{});  // no plugin reports profiles: no /profiles group
    h.append(make_row(0));
    h.append_profiles(make_profiles(0));
    h.append_profiles(make_profiles(5));
    ProfileRow without_x = make_profiles(10);
    without_x.profiles["aerodynamics"].erase("surface_x_over_c");
    h.append_profiles(without_x);
    h.append_profiles(make_profiles(10));  // the same step again (an unstable stop's last output) replaces it
    h.append_profiles(make_profiles(15));
  }
  const hid_t f = open_read_only(path_);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_integers(f, "/profiles/step"), (std::vector<std::int64_t>{0, 5, 10, 15}));
  EXPECT_EQ(read_array(f, "/profiles/t").values, (std::vector<double>{0.0, 0.5, 1.0, 0.1 * 15}));
  const Array cp = read_array(f, "/profiles/aerodynamics/surface_cp");
  EXPECT_EQ(cp.dims, (std::vector<hsize_t>{4, 3}));
  EXPECT_EQ(cp.values, (std::vector<double>{0, 0.5, -0.5, 5, 5.5, 4.5, 10, 10.5, 9.5, 15, 15.5, 14.5}));
  const Array x = read_array(f, "/profiles/aerodynamics/surface_x_over_c");
  ASSERT_EQ(x.values.size(), 12u);
  EXPECT_EQ(x.values[7], 0.5);  // the replaced row of step 10 has its x again
  H5Fclose(f);
}

TEST_F(HistoryFileTest, ProfileOfAnotherLengthOrNameIsAnError) {
  HistoryFile h = HistoryFile::create(path_, run_info());
  h.append_profiles(make_profiles(0));
  ProfileRow longer = make_profiles(1);
  longer.profiles["aerodynamics"]["surface_cp"].push_back(2);
  try {
    h.append_profiles(longer);
    FAIL() << "a profile of another length was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("surface_cp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4 values"), std::string::npos) << e.what();
  }
  ProfileRow renamed = make_profiles(1);
  renamed.profiles["fuel"]["depth"] = {1, 2};
  EXPECT_THROW(h.append_profiles(renamed), std::runtime_error);
  ProfileRow empty = make_profiles(1);
  empty.profiles["aerodynamics"]["surface_cp"].clear();
  EXPECT_THROW(HistoryFile::create(dir_ / "other.h5", run_info()).append_profiles(empty), std::runtime_error);
}

TEST_F(HistoryFileTest, ResumeKeepsTheProfilesOfTheKeptSteps) {
  {
    HistoryFile h = HistoryFile::create(path_, run_info());
    for (long step = 0; step <= 8; ++step) {
      h.append(make_row(step));
      if (step % 4 == 0) h.append_profiles(make_profiles(step));
    }
  }
  {
    // Restarted from step 5: rows 0..5 are kept, so are the profiles of steps 0 and 4; the run
    // writes steps 6.. again, and its profile of step 8 again.
    HistoryFile h = HistoryFile::resume(path_, 6, "");
    h.append(make_row(6));
    h.append_profiles(make_profiles(8));
  }
  const hid_t f = open_read_only(path_);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_integers(f, "/profiles/step"), (std::vector<std::int64_t>{0, 4, 8}));
  EXPECT_EQ(read_array(f, "/profiles/aerodynamics/surface_cp").dims, (std::vector<hsize_t>{3, 3}));
  EXPECT_EQ(read_array(f, "/profiles/t").values.size(), 3u);
  H5Fclose(f);
}

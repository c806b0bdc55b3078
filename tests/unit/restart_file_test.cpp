// Unit tests of restart files: bit-for-bit round trips and clear errors on wrong files.
#include "io/restart_file.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sloshwing::Loads;
using sloshwing::Motion;
using sloshwing::StateStore;
using sloshwing::io::read_restart;
using sloshwing::io::RestartData;
using sloshwing::io::write_restart;

namespace {

class RestartFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the tests provoke errors; keep the output clean
    dir_ = sloshwing::test::scratch_dir();
    path_ = dir_ / "restart_000120.h5";
  }
  fs::path dir_, path_;
};

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Values whose bits a careless writer would change.
std::vector<double> tricky() {
  using lim = std::numeric_limits<double>;
  volatile double a = 0.1, b = 0.2;  // 0.30000000000000004, computed at run time
  return {a + b,
          -0.0,
          0.0,
          lim::denorm_min(),
          -lim::denorm_min(),
          lim::min() / 3,  // another denormal
          lim::min(),
          lim::max(),
          lim::lowest(),
          lim::epsilon(),
          lim::infinity(),
          -lim::infinity(),
          lim::quiet_NaN(),
          std::bit_cast<double>(std::uint64_t{0x7ff4000000000abcULL}),  // NaN with a payload
          1.0 / 3.0,
          -123456.789e-300};
}

RestartData sample() {
  const auto v = tricky();
  RestartData d;
  d.step = 120;
  d.t = v[0] * 1e-3;
  d.motion = Motion{v[0], v[1], v[3], v[5], v[4], v[14], -v[0], v[15], v[9]};
  d.loads = Loads{v[0], v[1], v[3]};
  d.previous_loads = Loads{v[15], v[9], -v[1]};
  d.role_loads["aerodynamics"] = Loads{v[14], -v[14], v[5]};
  d.role_loads["fuel"] = Loads{v[1], v[2], v[15]};
  StateStore fuel;
  fuel.put("positions", v);
  fuel.put("empty", {});
  fuel.put_integers("ids",
                    {std::numeric_limits<std::int64_t>::min(), -1, 0, 1, std::numeric_limits<std::int64_t>::max()});
  fuel.put_integers("no_ids", {});
  d.states["fuel"] = fuel;
  d.states["aerodynamics"] = StateStore{};  // a plugin with an empty state
  StateStore wake;
  wake.put("gamma", {v[0]});
  d.states["wake"] = wake;
  d.plugins = {{"aerodynamics", "theodorsen"}, {"fuel", "sph"}, {"wake", "vortex-panel"}};
  d.case_text = "[structure]\nmass = 1.5\n# ünïcode\n\n";
  return d;
}

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(bits(a[i]), bits(b[i])) << what << "[" << i << "]";
}

std::vector<double> as_vector(const Motion& m) {
  const auto a = m.as_array();
  return {a.begin(), a.end()};
}
std::vector<double> as_vector(const Loads& l) { return {l.fx, l.fy, l.mz}; }

void expect_same(const RestartData& a, const RestartData& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(bits(a.t), bits(b.t));
  expect_same_bits(as_vector(a.motion), as_vector(b.motion), "motion");
  expect_same_bits(as_vector(a.loads), as_vector(b.loads), "loads");
  ASSERT_EQ(a.previous_loads.has_value(), b.previous_loads.has_value());
  if (a.previous_loads) expect_same_bits(as_vector(*a.previous_loads), as_vector(*b.previous_loads), "previous_loads");
  ASSERT_EQ(a.role_loads.size(), b.role_loads.size());
  for (const auto& [role, l] : a.role_loads) {
    ASSERT_TRUE(b.role_loads.count(role)) << role;
    expect_same_bits(as_vector(l), as_vector(b.role_loads.at(role)), "role_loads/" + role);
  }
  ASSERT_EQ(a.states.size(), b.states.size());
  for (const auto& [role, store] : a.states) {
    ASSERT_TRUE(b.states.count(role)) << role;
    const StateStore& other = b.states.at(role);
    ASSERT_EQ(store.reals().size(), other.reals().size()) << role;
    for (const auto& [name, values] : store.reals()) {
      ASSERT_TRUE(other.reals().count(name)) << role << "/" << name;
      expect_same_bits(values, other.reals().at(name), role + "/" + name);
    }
    EXPECT_EQ(store.integers(), other.integers()) << role;
  }
  EXPECT_EQ(a.plugins, b.plugins);
  EXPECT_EQ(a.case_text, b.case_text);
}

std::string message_of(const fs::path& path) {
  try {
    read_restart(path);
  } catch (const std::runtime_error& e) { return e.what(); }
  ADD_FAILURE() << "read_restart(" << path << ") did not throw";
  return {};
}

TEST_F(RestartFileTest, RoundTripIsBitForBit) {
  const RestartData written = sample();
  write_restart(path_, written);
  EXPECT_TRUE(fs::exists(path_));
  EXPECT_FALSE(fs::exists(fs::path(path_.string() + ".tmp")));
  const RestartData read = read_restart(path_);
  expect_same(written, read);

  // Spot checks that spell out the cases.
  const auto& positions = read.states.at("fuel").get("positions");
  EXPECT_EQ(positions[0], 0.30000000000000004);
  EXPECT_TRUE(std::signbit(positions[1]));
  EXPECT_EQ(bits(positions[3]), std::uint64_t{1});  // smallest denormal
  EXPECT_TRUE(read.states.at("fuel").get("empty").empty());
  EXPECT_TRUE(read.states.at("fuel").get_integers("no_ids").empty());
  EXPECT_EQ(read.states.at("fuel").get_integers("ids").front(), std::numeric_limits<std::int64_t>::min());
  EXPECT_TRUE(read.states.at("aerodynamics").reals().empty());
  EXPECT_TRUE(read.states.at("aerodynamics").integers().empty());
  EXPECT_EQ(read.states.at("wake").get("gamma", 1).size(), 1u);
}

TEST_F(RestartFileTest, EmptyDataRoundTrips) {
  const RestartData written;  // no roles, no states, empty case text
  write_restart(path_, written);
  expect_same(written, read_restart(path_));
}

TEST_F(RestartFileTest, FileLayoutUsesIeeeDoublesAndTheFormatAttribute) {
  write_restart(path_, sample());
  const hid_t f = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);

  const hid_t a = H5Aopen_by_name(f, "/", "format", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  const hid_t st = H5Tcopy(H5T_C_S1);
  H5Tset_size(st, H5T_VARIABLE);
  H5Tset_cset(st, H5T_CSET_UTF8);
  char* text = nullptr;
  ASSERT_GE(H5Aread(a, st, &text), 0);
  EXPECT_STREQ(text, "sloshwing-restart-1");
  H5free_memory(text);
  H5Tclose(st);
  H5Aclose(a);

  for (const char* name : {"/motion", "/loads", "/states/fuel/reals/positions", "/states/fuel/reals/empty"}) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << name;
    const hid_t t = H5Dget_type(d);
    EXPECT_GT(H5Tequal(t, H5T_IEEE_F64LE), 0) << name;
    H5Tclose(t);
    H5Dclose(d);
  }
  {
    const hid_t d = H5Dopen2(f, "/states/fuel/integers/ids", H5P_DEFAULT);
    ASSERT_GE(d, 0);
    const hid_t t = H5Dget_type(d);
    EXPECT_GT(H5Tequal(t, H5T_STD_I64LE), 0);
    H5Tclose(t);
    H5Dclose(d);
  }
  {
    const hid_t d = H5Dopen2(f, "/motion", H5P_DEFAULT);
    std::vector<double> m(9);
    ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.data()), 0);
    expect_same_bits(m, as_vector(sample().motion), "motion via C API");
    H5Dclose(d);
  }
  H5Fclose(f);
}

TEST_F(RestartFileTest, OverwritesAnExistingRestartFile) {
  RestartData first = sample();
  write_restart(path_, first);
  RestartData second = sample();
  second.step = 240;
  second.states.erase("wake");
  second.plugins.erase("wake");
  write_restart(path_, second);
  expect_same(second, read_restart(path_));
}

TEST_F(RestartFileTest, FailedWriteLeavesNoFile) {
  const fs::path bad = dir_ / "missing_dir" / "restart.h5";
  try {
    write_restart(bad, sample());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("restart.h5"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_FALSE(fs::exists(fs::path(bad.string() + ".tmp")));

  RestartData bad_name = sample();
  bad_name.states["fuel"].put("a/b", {1.0});
  EXPECT_THROW(write_restart(path_, bad_name), std::runtime_error);
  EXPECT_FALSE(fs::exists(path_));
  EXPECT_FALSE(fs::exists(fs::path(path_.string() + ".tmp")));
}

TEST_F(RestartFileTest, MissingFileIsAClearError) {
  const fs::path missing = dir_ / "no_such_restart.h5";
  const std::string what = message_of(missing);
  EXPECT_NE(what.find(missing.string()), std::string::npos) << what;
  EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
  EXPECT_THROW(read_restart(missing), sloshwing::InputError);
}

TEST_F(RestartFileTest, NonRestartHdf5FileIsAClearError) {
  const fs::path other = dir_ / "other.h5";
  {
    const hid_t f = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hsize_t n = 3;
    const hid_t s = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, "motion", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double values[3] = {1, 2, 3};
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
    H5Dclose(d);
    H5Sclose(s);
    H5Fclose(f);
  }
  const std::string what = message_of(other);
  EXPECT_NE(what.find(other.string()), std::string::npos) << what;
  EXPECT_NE(what.find("not a sloshwing restart file"), std::string::npos) << what;
  EXPECT_THROW(read_restart(other), sloshwing::InputError);
}

TEST_F(RestartFileTest, OtherFormatAttributeIsAClearError) {
  // e.g. a history file given as restart file
  const fs::path other = dir_ / "history.h5";
  {
    const hid_t f = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const hid_t s = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
    const char* value = "sloshwing-history-1";
    H5Awrite(a, t, &value);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    H5Fclose(f);
  }
  const std::string what = message_of(other);
  EXPECT_NE(what.find("not a sloshwing restart file"), std::string::npos) << what;
  EXPECT_NE(what.find("sloshwing-history-1"), std::string::npos) << what;
}

TEST_F(RestartFileTest, NonHdf5FileIsAClearError) {
  const fs::path text = dir_ / "case.toml";
  std::ofstream(text) << "[structure]\nmass = 1\n";
  const std::string what = message_of(text);
  EXPECT_NE(what.find(text.string()), std::string::npos) << what;
  EXPECT_NE(what.find("not an HDF5 file"), std::string::npos) << what;
}

TEST_F(RestartFileTest, DamagedRestartFileNamesTheObject) {
  write_restart(path_, sample());
  {
    const hid_t f = H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/motion", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  const std::string what = message_of(path_);
  EXPECT_NE(what.find("motion"), std::string::npos) << what;
  EXPECT_NE(what.find(path_.string()), std::string::npos) << what;
}

TEST_F(RestartFileTest, PluginCheck) {
  const RestartData d = sample();
  EXPECT_NO_THROW(sloshwing::io::check_restart_plugins(d, d.plugins, path_));
  auto other = d.plugins;
  other["fuel"] = "vof";
  EXPECT_THROW(sloshwing::io::check_restart_plugins(d, other, path_), sloshwing::InputError);
  other = d.plugins;
  other.erase("wake");
  EXPECT_THROW(sloshwing::io::check_restart_plugins(d, other, path_), sloshwing::InputError);
  other = d.plugins;
  other["gravity"] = "uniform";
  EXPECT_THROW(sloshwing::io::check_restart_plugins(d, other, path_), sloshwing::InputError);
}

}  // namespace

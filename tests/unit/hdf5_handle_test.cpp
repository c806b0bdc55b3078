// Unit tests of the HDF5 helpers' reads: round trips, and a dataset of the wrong kind named with
// its file in the error rather than read as garbage.
#include "io/hdf5_handle.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

using sloshwing::io::Hdf5Error;
namespace io = sloshwing::io;

namespace {

class Hdf5HandleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the tests provoke errors; keep the output clean
    path_ = sloshwing::test::scratch_dir() / "values.h5";
    io::Handle file = io::create_file(path_);
    io::write_vector(file.get(), "doubles", std::vector<double>{1.5, -2.0, 3.25});
    io::write_vector(file.get(), "integers", std::vector<std::int64_t>{7, -8});
    io::write_scalar(file.get(), "one_double", 0.125);
    io::write_scalar(file.get(), "one_integer", std::int64_t{42});
  }
  // The message of the error that `read` throws, or "" when it throws none.
  template <class Read>
  std::string error_of(Read read) {
    io::Handle file = io::open_file(path_, false);
    try {
      read(file.get());
    } catch (const Hdf5Error& e) { return e.what(); }
    return "";
  }
  std::filesystem::path path_;
};

TEST_F(Hdf5HandleTest, ValuesReadBackAsWritten) {
  io::Handle file = io::open_file(path_, false);
  EXPECT_EQ(io::read_doubles(file.get(), "doubles"), (std::vector<double>{1.5, -2.0, 3.25}));
  EXPECT_EQ(io::read_int64s(file.get(), "integers"), (std::vector<std::int64_t>{7, -8}));
  EXPECT_EQ(io::read_double_scalar(file.get(), "one_double"), 0.125);
  EXPECT_EQ(io::read_int64_scalar(file.get(), "one_integer"), 42);
}

TEST_F(Hdf5HandleTest, ADatasetOfTheWrongKindIsNamedWithItsFile) {
  const std::string file = path_.string();
  const std::string as_integers = error_of([](hid_t f) { io::read_int64s(f, "doubles"); });
  EXPECT_NE(as_integers.find("'/doubles'"), std::string::npos) << as_integers;
  EXPECT_NE(as_integers.find(file), std::string::npos) << as_integers;
  EXPECT_NE(as_integers.find("does not hold integers"), std::string::npos) << as_integers;

  const std::string as_doubles = error_of([](hid_t f) { io::read_doubles(f, "integers"); });
  EXPECT_NE(as_doubles.find("does not hold floating-point numbers"), std::string::npos) << as_doubles;

  const std::string as_double = error_of([](hid_t f) { io::read_double_scalar(f, "one_integer"); });
  EXPECT_NE(as_double.find("does not hold a floating-point number"), std::string::npos) << as_double;

  const std::string as_integer = error_of([](hid_t f) { io::read_int64_scalar(f, "one_double"); });
  EXPECT_NE(as_integer.find("does not hold an integer"), std::string::npos) << as_integer;
}

TEST_F(Hdf5HandleTest, AVectorIsNotReadAsOneValue) {
  const std::string message = error_of([](hid_t f) { io::read_double_scalar(f, "doubles"); });
  EXPECT_NE(message.find("does not hold exactly one value"), std::string::npos) << message;
}

}  // namespace

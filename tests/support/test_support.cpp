#include "test_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sloshwing::test {

std::string quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CommandResult run_shell(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

CommandResult run_sloshwing(const std::string& arguments) {
  return run_shell("SLOSHWING_PLUGIN_PATH=" + quote(SLOSHWING_TEST_PLUGIN_DIR) + " " + quote(SLOSHWING_EXE) + " " +
                   arguments + " </dev/null");
}

std::filesystem::path run_case(const std::string& case_file, const std::string& tag, const std::string& sets) {
  const auto out = scratch_dir() / tag;
  const auto r = run_sloshwing("run " + quote(case_file) + " -q --no-progress --out " + quote(out.string()) +
                               " --set simulation.vtk_every=0 " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out / "history.h5";
}

std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name)
    if (c == '/') c = '_';
  const auto dir = std::filesystem::path(SLOSHWING_BINARY_DIR) / "test-scratch" / name;
  // Emptied on the first call of each test only, so that a test can ask for it again.
  static std::string emptied_for;
  if (emptied_for != name) {
    std::filesystem::remove_all(dir);
    emptied_for = name;
  }
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(file));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::vector<std::map<std::string, std::string>> csv_records(const std::filesystem::path& file) {
  const auto rows = csv_rows(file);
  std::vector<std::map<std::string, std::string>> records;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> record;
    for (std::size_t i = 0; i < rows[0].size() && i < rows[r].size(); ++i) record[rows[0][i]] = rows[r][i];
    records.push_back(record);
  }
  return records;
}

namespace {
struct H5 {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5() {
    if (id >= 0) close(id);
  }
};
}  // namespace

std::vector<unsigned long long> h5_dims(const std::filesystem::path& file, const std::string& dataset) {
  H5 f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw std::runtime_error("cannot open " + file.string());
  H5 d{H5Dopen2(f.id, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (d.id < 0) throw std::runtime_error("no dataset " + dataset + " in " + file.string());
  H5 s{H5Dget_space(d.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(s.id);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(s.id, dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::vector<double> read_h5_doubles(const std::filesystem::path& file, const std::string& dataset) {
  std::size_t count = 1;
  for (auto d : h5_dims(file, dataset)) count *= d;
  H5 f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  H5 d{H5Dopen2(f.id, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  std::vector<double> values(count);
  if (count && H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw std::runtime_error("cannot read " + dataset);
  return values;
}

std::string read_h5_string_attribute(const std::filesystem::path& file, const std::string& object,
                                     const std::string& name) {
  H5 f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw std::runtime_error("cannot open " + file.string());
  H5 o{H5Oopen(f.id, object.c_str(), H5P_DEFAULT), H5Oclose};
  if (o.id < 0) throw std::runtime_error("no object " + object + " in " + file.string());
  if (H5Aexists(o.id, name.c_str()) <= 0) throw std::runtime_error("no attribute " + name + " on " + object);
  H5 a{H5Aopen(o.id, name.c_str(), H5P_DEFAULT), H5Aclose};
  H5 type{H5Aget_type(a.id), H5Tclose};
  if (H5Tis_variable_str(type.id) > 0) {
    char* text = nullptr;
    if (H5Aread(a.id, type.id, &text) < 0) throw std::runtime_error("cannot read attribute " + name);
    std::string value = text ? text : "";
    H5free_memory(text);
    return value;
  }
  std::string value(H5Tget_size(type.id), '\0');
  if (H5Aread(a.id, type.id, value.data()) < 0) throw std::runtime_error("cannot read attribute " + name);
  return value.substr(0, value.find('\0'));
}

std::vector<double> read_h5_column(const std::filesystem::path& file, const std::string& dataset,
                                   const std::string& column) {
  std::istringstream names(read_h5_string_attribute(file, dataset, "columns"));
  std::vector<std::string> columns;
  for (std::string n; names >> n;) columns.push_back(n);
  const auto at = std::find(columns.begin(), columns.end(), column);
  if (at == columns.end()) throw std::runtime_error(dataset + " has no column " + column);
  const std::size_t width = columns.size(), index = std::size_t(at - columns.begin());
  const std::vector<double> all = read_h5_doubles(file, dataset);
  std::vector<double> out;
  for (std::size_t k = index; k < all.size(); k += width) out.push_back(all[k]);
  return out;
}

// A float64 attribute of an object ("/" or a group path), or NaN when it is not there.
double read_h5_double_attribute(const std::filesystem::path& file, const std::string& object, const std::string& name) {
  H5 f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw std::runtime_error("cannot open " + file.string());
  H5 o{H5Oopen(f.id, object.c_str(), H5P_DEFAULT), H5Oclose};
  if (o.id < 0) throw std::runtime_error("no object " + object + " in " + file.string());
  if (H5Aexists(o.id, name.c_str()) <= 0) return std::nan("");
  H5 a{H5Aopen(o.id, name.c_str(), H5P_DEFAULT), H5Aclose};
  double value = std::nan("");
  if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &value) < 0) throw std::runtime_error("cannot read attribute " + name);
  return value;
}

// Period [s] of the sinusoid a cos(w t) + b sin(w t) + c closest to y in least squares, w searched
// within 10 % of w0 (the fit is linear in a, b, c for each w; 4001 trial frequencies resolve the
// period to 0.005 %).
double fitted_period(const std::vector<double>& t, const std::vector<double>& y, double w0) {
  double best_w = w0, best_residual = INFINITY;
  for (int k = 0; k <= 4000; ++k) {
    const double w = w0 * (0.9 + 0.2 * k / 4000.0);
    // Normal equations of the three-term fit.
    double m[3][3] = {}, r[3] = {}, yy = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double f[3] = {std::cos(w * t[i]), std::sin(w * t[i]), 1.0};
      for (int p = 0; p < 3; ++p) {
        r[p] += f[p] * y[i];
        for (int q = 0; q < 3; ++q) m[p][q] += f[p] * f[q];
      }
      yy += y[i] * y[i];
    }
    // Solve m c = r by Cramer's rule; the residual is |y|^2 - c . r.
    auto det = [](const double a[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double d = det(m);
    double explained = 0;
    for (int p = 0; p < 3; ++p) {
      double mp[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) mp[a][b] = b == p ? r[a] : m[a][b];
      explained += det(mp) / d * r[p];
    }
    if (yy - explained < best_residual) {
      best_residual = yy - explained;
      best_w = w;
    }
  }
  return 2 * std::numbers::pi / best_w;
}

ImageStatistics image_statistics(const std::filesystem::path& png) {
  const auto script = write_file(png.parent_path() / "image_statistics.py",
                                 "import sys, numpy as np, matplotlib.image as im\n"
                                 "a = im.imread(sys.argv[1])[..., :3]\n"
                                 "q = (a * 255).round().astype(int).reshape(-1, 3)\n"
                                 "print(a.shape[1], a.shape[0], a.std(), len(np.unique(q, axis=0)), "
                                 "(a.min(axis=2) < 0.9).mean(), ((a.max(axis=2) - a.min(axis=2)) > 0.3).mean())\n");
  const auto r = run_shell(std::string(SLOSHWING_PYTHON) + " " + quote(script.string()) + " " + quote(png.string()));
  ImageStatistics s;
  if (r.exit_code != 0) {
    ADD_FAILURE() << "decoding " << png << " needs python3-matplotlib: " << r.output;
    return s;
  }
  std::istringstream values(r.output);
  values >> s.width >> s.height >> s.spread >> s.colours >> s.drawn >> s.coloured;
  return s;
}

}  // namespace sloshwing::test

#pragma once
// Helpers shared by the tests: run the sloshwing command, make scratch directories, read HDF5.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sloshwing::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the sloshwing executable with `arguments` (a shell-quoted string), test plugins on the path.
CommandResult run_sloshwing(const std::string& arguments);
// Runs `case_file` quietly into scratch_dir() / tag, without VTK output, with `sets` (more
// options, e.g. --set overrides); expects exit 0 (a failed expectation, with the output) and
// returns the run's history file.
std::filesystem::path run_case(const std::string& case_file, const std::string& tag, const std::string& sets);
// Runs any shell command.
CommandResult run_shell(const std::string& command);

// A fresh empty directory under the build tree, named after the running test.
std::filesystem::path scratch_dir();
// Writes text to a file and returns its path.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text);
std::string read_text(const std::filesystem::path& path);
// A comma-separated file's lines, each split at its commas (no quoting: the project's CSVs hold
// none); and the same as records, each line after the first keyed by the first line's names.
std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file);
std::vector<std::map<std::string, std::string>> csv_records(const std::filesystem::path& file);

// Reads a whole double dataset (any rank) from an HDF5 file, flattened row-major.
std::vector<double> read_h5_doubles(const std::filesystem::path& file, const std::string& dataset);
// Its dimensions.
std::vector<unsigned long long> h5_dims(const std::filesystem::path& file, const std::string& dataset);

// A float64 attribute of an HDF5 object ("/" or a group path); NaN when it is not there.
// A string attribute of an object; throws when it is not there.
std::string read_h5_string_attribute(const std::filesystem::path& file, const std::string& object,
                                     const std::string& name);
// One column of a two-dimensional dataset by its name in the dataset's `columns` attribute
// (/history/motion: "x y theta vx vy omega ax ay alpha"; /history/loads/<role>: "fx fy mz").
std::vector<double> read_h5_column(const std::filesystem::path& file, const std::string& dataset,
                                   const std::string& column);
double read_h5_double_attribute(const std::filesystem::path& file, const std::string& object, const std::string& name);

// Period [s] of the sinusoid a cos(w t) + b sin(w t) + c closest to y in least squares, w searched
// within 10 % of w0.
double fitted_period(const std::vector<double>& t, const std::vector<double>& y, double w0);

// What a rendered PNG holds, decoded by matplotlib (SLOSHWING_PYTHON): its size, the spread of the
// pixel values, the number of distinct colours, the share of pixels that are not background white
// and of strongly coloured ones. A blank or single-colour image has spread 0, 1 colour, 0 and 0.
struct ImageStatistics {
  double width = 0, height = 0, spread = 0, colours = 0, drawn = 0, coloured = 0;
};
// Fails the test (ADD_FAILURE) and returns zeros when the PNG cannot be decoded.
ImageStatistics image_statistics(const std::filesystem::path& png);

// Shell-quotes a word.
std::string quote(const std::string& word);

}  // namespace sloshwing::test

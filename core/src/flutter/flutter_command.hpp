#pragma once
// `sloshwing flutter`: the p-k flutter speed of the linear pitch-plunge section that a case's
// structure plugin states (Structure::linear_section), or of a pitch_plunge section given on the
// command line. Command-line values override the case's and are checked with the same bounds; bad input throws InputError (exit code 2). No flutter in the swept range is a
// result, not an error.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing::flutter {

struct FlutterOptions {
  std::optional<std::string> case_path;
  std::vector<std::string> overrides;              // --set table.key=value, applied to the case first
  std::vector<std::filesystem::path> plugin_path;  // --plugin-path, searched before all others
  // The section: [structure] mass_ratio, static_imbalance, radius_of_gyration_sq, frequency_ratio
  // and [reference] elastic_axis, mach.
  std::optional<double> mass_ratio, static_imbalance, radius_of_gyration_sq, frequency_ratio, elastic_axis, mach;
  double v_min = 0;
  std::optional<double> v_max;  // default 3 sqrt(mu): V_f up to 3
  int points = 201;
  std::string theodorsen = "exact";            // "exact" or "jones"
  std::optional<std::string> compressibility;  // "none" or "prandtl_glauert"; default: the latter when mach > 0
  std::optional<std::string> csv;              // default <out>/flutter.csv
  std::optional<std::string> out_dir;          // default output/<case name>, or output/flutter without a case
  bool plot = false;
};

void run_flutter(const FlutterOptions& options);

}  // namespace sloshwing::flutter

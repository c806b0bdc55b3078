#include "flutter/flutter_plot.hpp"

#include "sweep/sweep_grid.hpp"
#include "viz/viz_scripts.hpp"

namespace sloshwing::flutter {

namespace fs = std::filesystem;

std::optional<fs::path> plot_flutter(const fs::path& csv, const std::optional<FlutterPoint>& point) {
  fs::path png = csv;
  png.replace_extension(".png");
  std::vector<std::string> arguments{csv.string(), "-o", png.string()};
  // The refined point, which the script would otherwise interpolate from the rows.
  if (point)
    arguments.insert(arguments.end(), {"--flutter", sweep::format_value(point->speed_index),
                                       sweep::format_value(point->frequency_ratio)});
  if (!run_viz_script("plot_flutter.py", arguments, "flutter --plot")) return std::nullopt;
  return png;
}

}  // namespace sloshwing::flutter

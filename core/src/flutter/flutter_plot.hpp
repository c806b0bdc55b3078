#pragma once
// `sloshwing flutter --plot`: runs viz/plot_flutter.py on the CSV (see viz/viz_scripts.hpp for
// where the script and the Python come from).
#include "flutter/flutter_point.hpp"

#include <filesystem>
#include <optional>

namespace sloshwing::flutter {

// Writes the PNG next to the CSV (same stem) and returns its path, or nothing after logging a
// warning when Python or the script is missing or the script fails: the sweep is already written.
std::optional<std::filesystem::path> plot_flutter(const std::filesystem::path& csv,
                                                  const std::optional<FlutterPoint>& point);

}  // namespace sloshwing::flutter

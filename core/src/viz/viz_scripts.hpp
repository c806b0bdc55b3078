#pragma once
// The plotting scripts of viz/, run from commands that offer --plot. They are looked for in the
// install this executable belongs to (share/sloshwing/viz/ next to its bin/) and then in the source
// tree it was built from, and run under the Python of python_for_scripts(). A missing Python or
// script is a warning, never an error: the data is already written.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing {

std::optional<std::filesystem::path> find_viz_script(const std::string& name);

// The environment's SLOSHWING_PYTHON, else the build's (CMake SLOSHWING_PYTHON, Debian's
// /usr/bin/python3 by default, which has h5py, numpy and matplotlib).
std::string python_for_scripts();

// Runs viz/<name> with `arguments`; true when it succeeded. `what` names the caller in warnings.
bool run_viz_script(const std::string& name, const std::vector<std::string>& arguments, const std::string& what);

}  // namespace sloshwing

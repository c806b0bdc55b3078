#pragma once
// The plotting scripts of viz/, run from commands that offer --plot. They are looked for in the
// source tree this executable was built from and in an install's share/sloshwing/viz/, and run
// under Debian's /usr/bin/python3, which has h5py, numpy and matplotlib (the python3 first on PATH
// may not). A missing Python or script is a warning, never an error: the data is already written.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshwing {

std::optional<std::filesystem::path> find_viz_script(const std::string& name);

// Runs viz/<name> with `arguments`; true when it succeeded. `what` names the caller in warnings.
bool run_viz_script(const std::string& name, const std::vector<std::string>& arguments, const std::string& what);

}  // namespace sloshwing

#include "viz/viz_scripts.hpp"

#include <spdlog/spdlog.h>
#include <boost/dll/runtime_symbol_info.hpp>

#include <sys/wait.h>
#include <cstdlib>

namespace sloshwing {
namespace fs = std::filesystem;
namespace {

std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::optional<fs::path> find_viz_script(const std::string& name) {
  const fs::path exe_dir = fs::path(boost::dll::program_location().string()).parent_path();
  for (const fs::path& candidate :
       {exe_dir.parent_path() / "share" / "sloshwing" / "viz" / name, fs::path(SLOSHWING_SOURCE_DIR) / "viz" / name}) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::string python_for_scripts() {
  const char* chosen = std::getenv("SLOSHWING_PYTHON");
  return chosen && *chosen ? chosen : SLOSHWING_PYTHON;
}

bool run_viz_script(const std::string& name, const std::vector<std::string>& arguments, const std::string& what) {
  const std::string python = python_for_scripts();
  std::error_code ec;
  if (!fs::exists(python, ec)) {
    spdlog::warn("{}: {} not found; run viz/{} yourself", what, python, name);
    return false;
  }
  const auto script = find_viz_script(name);
  if (!script) {
    spdlog::warn("{}: viz/{} not found in the source tree or under share/sloshwing/viz", what, name);
    return false;
  }
  std::string command = shell_quote(python) + " " + shell_quote(script->string());
  for (const auto& a : arguments) command += " " + shell_quote(a);
  command += " > /dev/null";
  const int status = std::system(command.c_str());
  if (status != 0) {
    spdlog::warn("{}: {} failed (exit status {})", what, script->string(),
                 WIFEXITED(status) ? WEXITSTATUS(status) : status);
    return false;
  }
  return true;
}

}  // namespace sloshwing

#include "sweep/child_process.hpp"

#include <boost/dll/runtime_symbol_info.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace sloshwing::sweep {
namespace {

int decode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// The environment for a sweep point: this process's, plus OMP_WAIT_POLICY=PASSIVE unless the user
// set a policy. Points run side by side (--jobs, or ranks on one node), each with its OpenMP
// threads; threads that spin while they wait (libgomp's default) would take the cores from the
// other points' working threads, which made two such runs on two cores several times slower.
std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  bool policy_set = false;
  for (char** e = environ; *e; ++e) {
    env.emplace_back(*e);
    policy_set = policy_set || env.back().rfind("OMP_WAIT_POLICY=", 0) == 0;
  }
  if (!policy_set) env.emplace_back("OMP_WAIT_POLICY=PASSIVE");
  return env;
}

}  // namespace

std::filesystem::path path_of_rebuilt(std::string reported) {
  const std::string deleted = " (deleted)";
  if (reported.size() > deleted.size() &&
      reported.compare(reported.size() - deleted.size(), deleted.size(), deleted) == 0)
    reported.resize(reported.size() - deleted.size());
  return reported;
}

std::filesystem::path this_executable() {
  // Taken once, when the first point starts; see path_of_rebuilt for an executable rebuilt since.
  static const std::filesystem::path path = path_of_rebuilt(boost::dll::program_location().string());
  return path;
}

ChildProcess::ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                           const std::filesystem::path& log_file) {
  std::vector<std::string> words{program.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> environment = child_environment();
  std::vector<char*> envp;
  for (auto& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  const int rc = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + program.string() + ": " + std::strerror(rc));
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_) { other.pid_ = -1; }

ChildProcess::~ChildProcess() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

int ChildProcess::wait() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  pid_ = -1;
  return decode(status);
}

bool ChildProcess::poll(int& exit_code) {
  int status = 0;
  const int r = ::waitpid(pid_, &status, WNOHANG);
  if (r == 0) return false;
  if (r < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  pid_ = -1;
  exit_code = decode(status);
  return true;
}

}  // namespace sloshwing::sweep

#pragma once
// Runs another program (here: this executable for one sweep point) as a child process with its
// output in a file. Each point runs in its own process so that a crash or an unstable run of one
// point cannot take the sweep down with it, and so that points run in parallel.
#include <filesystem>
#include <string>
#include <vector>

namespace sloshwing::sweep {

class ChildProcess {
 public:
  // Starts `program` with `arguments`, stdout and stderr appended to `log_file`, stdin closed.
  ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& arguments,
               const std::filesystem::path& log_file);
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ~ChildProcess();  // a child still running is killed and reaped: none outlives the sweep

  // Waits for the child; its exit code, or 128 + signal number if a signal ended it.
  int wait();
  // Non-blocking: true and the code in `exit_code` once the child has ended.
  bool poll(int& exit_code);

 private:
  int pid_ = -1;
};

// The path of a running executable as the kernel reports it, less the " (deleted)" it appends
// once the file has been replaced: a long sweep whose executable is rebuilt meanwhile starts its
// later points from the same path, the new build.
std::filesystem::path path_of_rebuilt(std::string reported);
// The path of the running executable (taken once, through path_of_rebuilt).
std::filesystem::path this_executable();

}  // namespace sloshwing::sweep

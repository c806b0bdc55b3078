#pragma once
// One run at a time in an output directory: a run holds an exclusive lock on DIR/.sloshwing.lock
// (flock) while it writes there, so that a second run into the same directory is refused instead
// of overwriting the first one's history and series. The lock goes with the process: a killed run
// leaves no stale lock behind. Readers (plots, analysis) do not take it.
#include <filesystem>

namespace sloshwing {

class OutputLock {
 public:
  // Creates the directory (with its parents) if it is missing and takes the lock, or throws
  // InputError naming the directory: one that cannot be made (a file of that name, no permission)
  // or that another run holds.
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace sloshwing

// Child processes for `romie check`: each scenario runs as its own `romie run`, so a crash or a
// leak in one cannot take the others down (posix_spawn; its output goes to files).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace romie::tools {

// this program's own executable (/proc/self/exe), to run `romie run` with the same build
std::string own_executable();

// starts argv[0] with argv, stdout and stderr to the files (created or emptied); throws
// std::runtime_error when it cannot start
pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_path, const std::string& stderr_path);

struct ChildExit {
  pid_t pid = -1;
  int code = -1;    // the exit code when it exited
  int signal = 0;   // the signal that killed it (0 when it exited)
  std::string describe() const;  // "exit 2", "killed by signal 11 (Segmentation fault)"
};

// waits for any child to end (retrying when a signal interrupts the wait); pid -1 when none is left
ChildExit wait_any();

}  // namespace romie::tools

// Runs one child process to completion: posix_spawn with extra environment variables, its stdout
// and stderr read through pipes, a wall-clock limit after which it is killed, and its exit
// status and peak resident memory (ru_maxrss) collected with wait4. The benchmark runs every
// (driver, workload, repetition) this way, because the Vulkan loader reads VK_DRIVER_FILES only
// when an instance is created, and so that one driver's crash or hang cannot take the run down.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace bench {

struct ChildOutcome {
  std::string stdout_text;
  std::string stderr_text;
  bool timed_out = false;
  bool spawn_failed = false;
  int exit_code = -1;     // valid when it exited
  int signal = 0;         // nonzero when a signal ended it (SIGKILL after a time-out)
  long peak_rss_kib = 0;  // ru_maxrss of the child
};

ChildOutcome RunChild(const std::string& program, const std::vector<std::string>& arguments,
                      const std::vector<std::pair<std::string, std::string>>& environment,
                      double timeout_seconds);

}  // namespace bench

#pragma once
// Wall time of a child process, from spawn to exit (process start and library loading
// included), its output discarded: for timing the command lines as an artist's tool or a
// build system runs them.
#include <string>
#include <vector>

namespace stylbench {

struct ProcessRun {
  double ms = 0;
  int status = -1;  // exit status; -1 when it could not start or was killed
};

// argv[0] is the executable's path; `env` entries ("NAME=value") are added to this
// process's environment.
ProcessRun time_process(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});

}  // namespace stylbench

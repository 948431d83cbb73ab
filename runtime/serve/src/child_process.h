#pragma once
// Runs another program of the toolchain (stylfit, for the page's painting) as a child process:
// no shell, the arguments as given, a time limit, and bounded captures of its output.
#include <chrono>
#include <string>
#include <vector>

namespace stylrun::live {

struct ChildResult {
  bool started = false;
  bool timed_out = false;  // killed at the limit
  int exit_code = -1;      // -1 when killed by a signal
  std::string out, err;    // at most 64 KiB each
};

ChildResult run_child(const std::vector<std::string>& argv, std::chrono::seconds limit);

// The program `name` in the folder of the running executable (build/bin/ holds them all).
std::string beside_this_program(const std::string& name);

}  // namespace stylrun::live

#pragma once
// Runs another program of the toolchain (stylfit, for the page's painting) as a child process:
// no shell, the arguments as given, a time limit, and bounded captures of its output.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace stylrun::live {

struct ChildResult {
  bool started = false;
  bool timed_out = false;  // killed at the limit
  int exit_code = -1;      // -1 when killed by a signal
  std::string out, err;    // at most 64 KiB each
};

// `on_error_line`, when given, sees each line of the child's standard error as it arrives
// (without its newline, cut at 4 KiB), on this thread: a running program's progress. The lines
// it answers false for are left out of `err`, so that progress does not crowd out the messages.
ChildResult run_child(const std::vector<std::string>& argv, std::chrono::seconds limit,
                      const std::function<bool(const std::string&)>& on_error_line = nullptr);

// The program `name` in the folder of the running executable (build/bin/ holds them all).
std::string beside_this_program(const std::string& name);

}  // namespace stylrun::live

#pragma once
// The command line every bench program shares:
//   --styles a,b   only styles whose name contains one of the words   (default: all of styles/)
//   --size WxH     render size                                          (default: 1920x1080)
//   --repeats N    timed rounds after the warm-up                      (default: 7)
//   --warmup N     discarded rounds                                     (default: 1)
//   --mesh M       builtin:knot (default), any stylrun mesh
//   --out DIR      where the markdown fragment and PNGs go              (default: bench-out)
#include <cstdint>
#include <stdexcept>
#include <string>

namespace bench {

struct Options {
  std::string styles;
  uint32_t width = 1920, height = 1080;
  int repeats = 7;
  int warmup = 1;
  std::string mesh = "builtin:knot";
  std::string out = "bench-out";
  bool help = false;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The options parsed with CLI11; throws UsageError on a bad one.
Options parse_command_line(int argc, char** argv);

// Exits with status 2 and `usage` on a bad option; --help prints `usage` and exits 0.
Options parse_options(int argc, char** argv, const std::string& usage);

// A bench program's main: `run` with every exception reported as "PROGRAM: error: what", exit 1.
int run_program(const char* program, int (*run)(int, char**), int argc, char** argv);

}  // namespace bench

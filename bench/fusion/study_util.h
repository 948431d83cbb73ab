#pragma once
// Small things the fusion and cost studies need beyond bench/common: a wall clock and reading
// a text file.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace stylbench {

inline double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), {}};
}

// "load average 9.8 at the start": how busy the (shared) machine was, since on lavapipe every
// GPU time is CPU time competing with everything else running. Read at the first call (call
// it when the program starts); later calls repeat it.
inline const std::string& load_line() {
  static const std::string line = [] {
    std::ifstream in("/proc/loadavg");
    std::string one;
    return in >> one ? "load average " + one + " at the start" : std::string("load average unknown");
  }();
  return line;
}

}  // namespace stylbench

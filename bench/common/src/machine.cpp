#include "bench/machine.h"

#include <cstdlib>
#include <fstream>
#include <thread>

#include "stylrun/context.h"

namespace bench {

void set_lp_num_threads() {
  if (std::getenv("LP_NUM_THREADS")) return;
  const std::string n = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  setenv("LP_NUM_THREADS", n.c_str(), 0);
}

Machine describe_machine(const stylrun::Context& ctx) {
  Machine m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu_model = line.substr(line.find_first_not_of(' ', colon + 1));
      break;
    }
  }
  if (m.cpu_model.empty()) m.cpu_model = "unknown CPU";
  m.cpus = std::thread::hardware_concurrency();
  const char* lp = std::getenv("LP_NUM_THREADS");
  m.lp_num_threads = lp ? lp : "unset";
  m.driver = ctx.driver_description();
  return m;
}

std::string machine_line(const Machine& m) {
  return m.cpu_model + ", " + std::to_string(m.cpus) + " CPUs, LP_NUM_THREADS=" + m.lp_num_threads + ", " + m.driver;
}

}  // namespace bench

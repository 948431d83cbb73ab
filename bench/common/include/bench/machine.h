#pragma once
// The machine a benchmark ran on, for the report's header.
#include <string>

namespace stylrun { class Context; }

namespace bench {

struct Machine {
  std::string cpu_model;      // /proc/cpuinfo "model name"
  unsigned cpus = 0;          // std::thread::hardware_concurrency (nproc)
  std::string lp_num_threads; // LP_NUM_THREADS as the run saw it
  std::string driver;         // Context::driver_description(): device, Mesa version
};

// lavapipe's thread count follows LP_NUM_THREADS (default: every core). Benchmarks set it
// explicitly, to nproc unless the caller set it, so the report states what was used. Call before
// the Vulkan context is created (Scene does).
void set_lp_num_threads();

Machine describe_machine(const stylrun::Context& ctx);
// "AMD EPYC ..., 2 CPUs, LP_NUM_THREADS=2, llvmpipe (...), Mesa 22.3.6 (...)"
std::string machine_line(const Machine& m);

}  // namespace bench

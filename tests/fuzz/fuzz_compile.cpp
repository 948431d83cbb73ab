// libFuzzer target on the whole compiler: the input bytes are a style file, run through
// stylc::compile() (read -> resolve -> lower -> transforms -> bake -> emit -> glslang ->
// SPIRV-Tools validation). A sanitizer report is a bug, and so is any input that
//   - fails without an error diagnostic, or with an "internal compiler error" (generated GLSL that
//     does not compile or SPIR-V that does not validate, an exception escaping a stage), or
//   - succeeds without SPIR-V for every pass.
// Those abort, so libFuzzer saves the input as a crash. tests/fuzz/replay_test.cpp checks the same
// contract (fuzz_contract.h) over the regression corpus in the normal build.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string broken = stylc::fuzz::check_contract(text);
  if (!broken.empty()) {
    std::fprintf(stderr, "stylc fuzz contract broken: %s\n", broken.c_str());
    std::abort();
  }
  return 0;
}

// libFuzzer target on the compiler's front half: the input bytes are a style file, compiled up
// to and including the GLSL writers and the manifest (CompileOptions::stop_after_glsl), so that
// glslang, which takes most of a full compile's time, is skipped: thousands of units a second.
// fuzz_compile.cpp covers the whole compiler; the contract is fuzz_contract.h's.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string broken = stylc::fuzz::check_front_end_contract(std::string(reinterpret_cast<const char*>(data), size));
  if (!broken.empty()) {
    std::fprintf(stderr, "stylc front-end fuzz contract broken: %s\n", broken.c_str());
    std::abort();
  }
  return 0;
}

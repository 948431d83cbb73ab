#pragma once
// Stage 6, compile: GLSL to SPIR-V with glslang's C++ API in-process, validated by SPIRV-Tools and
// optionally optimized. Every shader stylc emits goes through here, even for --target glsl, so a
// writer bug is caught as an internal error instead of reaching an engine.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stylc {

// Returns nullopt (with `log` set) when glslang rejects the GLSL.
std::optional<std::vector<uint32_t>> compile_glsl_fragment(const std::string& glsl, std::string& log);
// Vulkan 1.0 environment. Returns an empty string when valid.
std::string validate_spirv(const std::vector<uint32_t>& words);
// The SPIRV-Tools performance recipe (what `spirv-opt -O` runs).
std::optional<std::vector<uint32_t>> optimize_spirv(const std::vector<uint32_t>& words, std::string& log);
std::string disassemble_spirv(const std::vector<uint32_t>& words);
// Instructions in the module (words are counted by their opcode headers).
size_t spirv_instruction_count(const std::vector<uint32_t>& words);

}  // namespace stylc

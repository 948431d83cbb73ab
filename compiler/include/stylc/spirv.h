#pragma once
// Stage 6, compile: GLSL to SPIR-V with glslang's C++ API in-process, validated by SPIRV-Tools and
// optionally optimized. Every shader stylc emits goes through here, even for --target glsl, so a
// writer bug is caught as an internal error instead of reaching an engine.
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace stylc {

// Returns nullopt (with `log` set) when glslang rejects the GLSL.
std::optional<std::vector<uint32_t>> compile_glsl_fragment(const std::string& glsl, std::string& log);
// A cross-compiled target checked as its driver would read it: GLSL for OpenGL (`es` false,
// version 330 core) or OpenGL ES (`es` true, version 300) parsed and linked by glslang; HLSL
// compiled to SPIR-V by glslang's HLSL front end (entry point main) and validated. Empty when it
// compiles, else the log.
std::string check_gl_fragment(const std::string& source, int version, bool es);
std::string check_hlsl_fragment(const std::string& source);
// Vulkan 1.0 environment. Returns an empty string when valid.
std::string validate_spirv(const std::vector<uint32_t>& words);
// The SPIRV-Tools performance recipe (what `spirv-opt -O` runs).
std::optional<std::vector<uint32_t>> optimize_spirv(const std::vector<uint32_t>& words, std::string& log);
std::string disassemble_spirv(const std::vector<uint32_t>& words);
// The module with new defaults for its specialization constants (SpecId -> value as text, e.g.
// {0, "-1"}); SPIRV-Tools' set-spec-constant-default-value pass.
std::optional<std::vector<uint32_t>> set_spec_constant_defaults(const std::vector<uint32_t>& words,
                                                                 const std::unordered_map<uint32_t, std::string>& values,
                                                                 std::string& log);
// One function with no calls, no local structs and no specialization constants (each frozen at
// `spec_values` or its default): for a target whose language has no structs, no preprocessor and
// restricted functions (Godot 3's shading language, backend/godot_target.cpp).
std::optional<std::vector<uint32_t>> flatten_spirv(const std::vector<uint32_t>& words,
                                                   const std::unordered_map<uint32_t, std::string>& spec_values,
                                                   std::string& log);
// Instructions in the module (words are counted by their opcode headers).
size_t spirv_instruction_count(const std::vector<uint32_t>& words);

}  // namespace stylc

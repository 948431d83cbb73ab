#pragma once
#include <string>

#include "stylc/compiler.h"
#include "transforms/transform.h"

namespace stylc::test {

// Compiles style text in memory; `path` is only used in messages.
CompileResult compile_text(const std::string& yaml, const std::string& path = "test.yaml");

// Resolves and lowers style text, for transform tests. Fails the test on errors.
struct Lowered {
  Style style;
  ir::Module module;
};
Lowered lower_text(const std::string& yaml);

// The IR's nodes and layers printed without spans (no declarations), one per line.
std::string ir_text(const ir::Module& m);
// IR text to a module; fails the test unless it parses and verifies.
ir::Module parse_ir(const std::string& text);

// A minimal valid style around one layer's behavior (light `key`, value map `toon`, color map `warm`).
std::string style_with(const std::string& behavior, const std::string& extra_layer_keys = "");

// A GLSL 450 fragment shader compiles to valid SPIR-V, optimizes to valid SPIR-V, and keeps its
// `precise` (NoContraction) through the optimizer, or a driver may fuse the noise's lattice split.
void expect_spirv_keeps_precise(const std::string& glsl);

}  // namespace stylc::test

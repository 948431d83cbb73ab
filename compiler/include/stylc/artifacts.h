#pragma once
// What compile() produces for each pass (stylc/compiler.h returns them in CompileResult::passes);
// a back end (src/backend/target.h) turns one into the file its target writes.
#include <cstdint>
#include <string>
#include <vector>

#include "stylc/resources.h"

namespace stylc {

// One pass of a style, in execution order. A style without LIC has only the style pass.
struct PassArtifact {
  std::string name;                  // "pre", "field0", ..., "lic0", "lic1", ..., "style"
  std::string kind;                  // "prepass", "field", "lic" or "style"
  std::string glsl;                  // GLSL 450 for Vulkan, as checked by glslang
  std::vector<uint32_t> spirv;
  std::string file;                  // what the target writes (text or binary)
  ResourcePlan resources;            // this pass's bindings (set 0)
  std::vector<std::string> outputs;  // names of its output images ("pre0", "lic0", "color")
  std::string path;                  // its shader file
  // Drawn over ((width + 1) / 2, (height + 1) / 2) with outputs that size (field passes).
  bool half_resolution = false;
};

}  // namespace stylc

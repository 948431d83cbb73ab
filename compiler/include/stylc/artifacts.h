#pragma once
// One pass of a compiled style, from planning to the manifest: passes/pass_graph.h plans it (its
// kind, resources, outputs and how it is drawn), the writer for its kind fills its GLSL, a back
// end (src/backend/target.h) its SPIR-V and the file its target writes, and the manifest writer
// lists it as it is. stylc/compiler.h returns them in CompileResult::passes.
#include <cstdint>
#include <string>
#include <vector>

#include "stylc/requirements.h"
#include "stylc/resources.h"

namespace stylc {

struct PassOutput {
  std::string name;    // "pre0", "field0", "lic0", "color", a G-buffer channel's name
  std::string format;  // "rgba32f", "rgba8_unorm", ...
};

// The forward variant's vertex-to-fragment values (passes/varyings.h holds their names and
// locations).
enum class VaryingId { Normal, Tangent, ModelPosition, ViewPosition, MeanCurvature };

// One pass of a style, in execution order. A style without screen passes (LIC) has only the
// style pass, or in forward mode its surface prepasses and the material.
struct PassArtifact {
  // Planned.
  std::string name;  // "surface", "back", "pre", "field0", ..., "lic0", ..., "style" or "material"
  // The manifest's "role": "shadow", "surface", "prepass", "style", "material", or a screen pass kind's
  // role ("field", "lic": compiler/src/passes/screen_pass_kind.h).
  std::string kind;
  int index = -1;                    // a screen pass: its work item in the module's PassLayout
  ResourcePlan resources;            // this pass's bindings (set 0)
  std::vector<PassOutput> outputs;   // its output images, at locations 0, 1, ...
  // Drawn over ((width + 1) / 2, (height + 1) / 2) with outputs that size (field passes).
  bool half_resolution = false;
  // Forward mesh passes ("surface" and "material"): drawn with the mesh instead of a full-screen
  // triangle; a surface pass writes `channels` (its outputs, in order), with back_faces the
  // farthest back face (front faces culled, depth cleared to 0, compare greater).
  bool mesh = false;
  std::vector<GBuffer> channels;
  bool back_faces = false;
  std::vector<VaryingId> varyings;   // mesh passes: what the shader reads from the vertex stage
  // A shadow pass ("shadow"): drawn from light `light` (a Module::lights index) into a square map
  // of `size` texels a side, whatever the image's size (stylc/shadow.h).
  int size = 0;
  int light = -1;

  // Written.
  std::string glsl;                  // GLSL 450 for Vulkan, as checked by glslang
  std::vector<uint32_t> spirv;
  std::string file;                  // what the target writes (text or binary)
  std::string path;                  // its shader file
  std::string shader_file;           // `path` relative to the manifest's folder
};

}  // namespace stylc

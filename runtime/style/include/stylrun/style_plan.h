#pragma once
// What one compiled style needs at run time, read from its manifest (docs/manifest.md), as an
// engine would read it: the G-buffer channels, the fragment shader, the atlas, the uniform
// block's members and every binding. `stylrun --manifest` loads it from disk; `stylrun
// STYLE.yaml` builds the same manifest in memory and parses it the same way.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stylc/compiler.h"
#include "stylrun/float_image.h"
#include "stylrun/gbuffer.h"

namespace stylrun {

struct UniformMember {
  std::string name;
  std::string semantic;  // "light", "view", "viewport", "object", "param" or "shadow_matrix"
  uint32_t offset = 0;
  uint32_t size = 0;
  std::string light;     // light, shadow_matrix: its name
  glm::vec3 world_direction{0, 0, 1};
  float intensity = 1;
  std::string param;     // param: its name
  float default_value = 0;
};

// One full-screen pass: its shader, what each binding holds ("uniforms", "atlas",
// "gbuffer:NAME" or "pass:OUTPUT", an earlier pass's output) and its outputs' names and formats.
struct PassPlan {
  std::string name;
  std::string role;  // "shadow", "surface", "prepass", "field", "lic", ..., "style" or "material"
  // "kind": "mesh" (forward styles' surface and material passes): drawn with the mesh, keeping
  // the nearest front face, or with back_faces the farthest back face.
  bool mesh = false;
  bool back_faces = false;
  uint32_t varyings = 0;  // mesh passes: bit i for the manifest's varying at location i
  // Drawn over ((width + 1) / 2, (height + 1) / 2), its outputs that size ("resolution": "half").
  bool half_resolution = false;
  // A shadow pass ("resolution": "fixed"): drawn with the mesh from light `light` into a square
  // map of `size` texels a side (stylc/shadow.h).
  uint32_t size = 0;
  std::string light;
  std::vector<uint32_t> fragment_spirv;
  std::vector<std::pair<uint32_t, std::string>> inputs;
  std::vector<std::pair<std::string, VkFormat>> outputs;
};

struct StylePlan {
  std::string name;
  bool forward = false;     // "mode": "forward": the surface passes draw the G-buffer
  GBufferChannels gbuffer;  // forward: what the surface passes write
  std::vector<PassPlan> passes;  // in order; the last is the style pass
  uint32_t uniform_size = 0;
  std::vector<UniformMember> uniforms;
  FloatImage atlas;  // RGBA, as the texture holds it
  VkFormat atlas_format = VK_FORMAT_R8G8B8A8_UNORM;
  std::vector<std::string> light_names;  // every light of the manifest, in its order
  double extend = 0;  // "extend": drawn this many pixels at 1080 lines beyond the silhouette
  double surface_scale = 0;  // "surface_scale": the mesh's normals smoothed at it (mesh_smoothing.h); 0 its own
};

// Reads a manifest and the shader (SPIR-V, or GLSL compiled in-process) and atlas it names.
// Throws stylrun::Error naming the file and the field on anything missing or malformed.
StylePlan load_plan(const std::filesystem::path& manifest);

// The plan of an in-process compilation: its manifest text, SPIR-V and atlas, from memory.
StylePlan plan_from(const stylc::CompileResult& compiled);

}  // namespace stylrun

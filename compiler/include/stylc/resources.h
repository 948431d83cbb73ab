#pragma once
// The resources one compiled pass binds: its uniform block (members with their meaning) and the
// set/binding of every G-buffer image, the atlas and earlier passes' images. The writers and the
// manifest writer both read this plan (passes/resources.h builds it), so the shader and the
// manifest cannot disagree.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "stylc/requirements.h"
#include "stylc/std140.h"

namespace stylc {

struct UniformSemantic {
  enum class Kind { Light, View, Viewport, Object, Param, ShadowMatrix } kind = Kind::Param;
  int light = -1;          // Module::lights index (Light, ShadowMatrix)
  std::string param;       // Param: its name
  std::array<double, 4> default_value{0, 0, 0, 0};
};

struct UniformBlock {
  std::string name = "StyleUniforms";
  int set = 0;
  int binding = 0;
  BlockLayout layout;
  std::vector<UniformSemantic> semantics;  // parallel to layout.members
};

struct Binding {
  int set = 0;
  int binding = 0;
  enum class Type { UniformBuffer, CombinedImageSampler } type = Type::CombinedImageSampler;
  std::string glsl_name;
  std::string resource;  // "uniforms", "atlas", "gbuffer:normal", ...
  std::string format;    // images: the texel format the shader expects
};

struct ResourcePlan {
  std::optional<UniformBlock> uniforms;
  std::vector<Binding> bindings;  // ascending binding numbers
  std::vector<std::string> light_uniform;  // per Module::lights index: GLSL expression, or empty
  std::vector<std::string> shadow_uniform; // per Module::lights index: its shadow matrix's, or empty
};

const char* gbuffer_format(GBuffer g);

}  // namespace stylc

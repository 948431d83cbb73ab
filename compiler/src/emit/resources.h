#pragma once
// The resources one compiled style binds: its uniform block (members with their meaning) and the
// set/binding of every G-buffer image and the atlas. The GLSL writer and the manifest writer both
// read this plan, so the shader and the manifest cannot disagree.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/requirements.h"
#include "emit/std140.h"

namespace stylc {

struct UniformSemantic {
  enum class Kind { Light, View, Param } kind = Kind::Param;
  int light = -1;          // Style::lights index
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
  std::vector<std::string> light_uniform;  // per Style::lights index: GLSL expression, or empty
};

const char* gbuffer_format(GBuffer g);

// One pass's plan. The uniform block is the style's, shared by all its passes (laid out from
// `uniforms`, the needs of every pass together); the G-buffer images and the atlas are this
// pass's own (`pass`), then `lic_images` results of LIC passes (GLSL g_lic0, g_lic1, ...).
ResourcePlan plan_resources(const Style& style, const Requirements& uniforms, const Requirements& pass, bool has_atlas,
                            int lic_images = 0);

// A LIC pass's inputs: the pre-pass images holding its noise and its guide, then the G-buffer.
// With `field` >= 0 it reads its directions from that field pass instead (no guide, no tangents).
ResourcePlan plan_lic_resources(int noise_attachment, int guide_attachment, bool tangent_field, int field = -1);
// A field pass's inputs: the pre-pass image holding its guide (guide_attachment >= 0), coverage
// and depth; or coverage and the tangents (guide_attachment < 0).
ResourcePlan plan_field_resources(int guide_attachment);

}  // namespace stylc

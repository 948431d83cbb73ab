// Hard cases on the GPU, on purpose-built G-buffers uploaded as textures: unnormalized, zero and
// NaN normals, normals facing away, l = -v exactly, grazing and behind lights, a huge curvature
// scale across a depth discontinuity, thickness with no back face, alpha 0 and 1 in every blend
// mode, a hard step exactly at a texel centre. Every output pixel is finite and matches the
// CPU reference.
#include <cmath>
#include <cstring>
#include <limits>

#include "hard_gbuffer.h"
#include "image_compare.h"
#include "reference_evaluator.h"
#include "style_test_support.h"
#include "stylrun/fullscreen_pass.h"

namespace stylrun::test {
namespace {

constexpr int kW = 16, kH = 16;

// The G-buffer: runtime/reference/hard_gbuffer.h (shared with the reference's own hard-case test).

FloatImage as_image(const std::vector<float>& data, int channels) {
  FloatImage img(kW, kH, static_cast<uint32_t>(channels));
  img.pixels = data;
  return img;
}

const char* kStyle = R"yaml(stylc: 1
lights:
  behind: { direction: [0, 0, -1] }
  graze: { direction: [1, 0, 0.0] }
params: { curvature_scale: 1000000, thickness_range: 0.25 }
maps:
  # A hard step exactly on texel 2 of 5 (parameter 0.5): both sides must agree with the reference.
  step: { stops: [[0, 0], [0.5, 0], [0.5, 1], [1, 1]], resolution: 5 }
  bands: { stops: [[0, 0.2], [0.5, 0.8]], interpolation: constant, resolution: 5 }
  clear: { stops: [[0, "#ff000000"], [1, "#00ff0000"]] }
  solid: { stops: [[0, "#0000ff"], [1, "#ffff00"]] }
  mixed: { stops: [[0, "#ffffff00"], [1, "#804020ff"]] }
layers:
  - { behavior: "specular(behind)", color_map: solid }
  - { behavior: "map(diffuse(graze), step)", blend: multiply, color_map: mixed }
  - { behavior: "map(silhouette, bands)", blend: screen, color_map: mixed, opacity: 0.7 }
  - { behavior: curvature, blend: overlay, color_map: mixed }
  - { behavior: thickness, blend: add, color_map: mixed }
  - { behavior: "invert(curvature)", blend: overlay, color_map: solid, opacity: 0.5 }
  - { behavior: "screen(thickness, 0)", blend: add, color_map: clear }
  - { behavior: "multiply(1, silhouette)", blend: normal, color_map: mixed, opacity: 0.3 }
)yaml";

}  // namespace

class HardCases : public GpuTest {};

TEST_F(HardCases, EveryPixelIsFiniteAndMatchesTheReference) {
  stylc::CompileResult c = compile_text(kStyle);
  ASSERT_TRUE(c.ok) << c.diagnostics_text;
  const GBufferImages g = hard_gbuffer();
  // An orthographic view: v = (0, 0, 1) everywhere, so the light `behind` is exactly -v.
  UniformValues u;
  u.lights = {{0, 0, -1, 1}, {1, 0, 0, 1}};
  u.view = {1, 1, 1, 0};
  u.param("curvature_scale") = 1e6f;
  u.param("thickness_range") = 0.25f;

  std::vector<GpuImage> images;
  images.reserve(4);
  const GpuImage* normal_image = nullptr;
  FullscreenPassDesc desc;
  desc.fragment_spirv = c.spirv;  // the style pass (this style has no LIC)
  desc.extent = {kW, kH};
  for (const stylc::Binding& b : c.resources.bindings) {
    if (b.resource == "uniforms") {
      const std::vector<uint8_t> bytes = pack_uniforms(c.resources, u);
      std::vector<std::byte> data(bytes.size());
      std::memcpy(data.data(), bytes.data(), bytes.size());
      desc.bindings.push_back(UniformBinding{static_cast<uint32_t>(b.binding), data});
    } else if (b.resource == "atlas") {
      FloatImage atlas(static_cast<uint32_t>(c.atlas->width), static_cast<uint32_t>(c.atlas->height), 4);
      atlas.pixels = c.atlas->pixels;
      images.push_back(GpuImage::texture(gpu(), atlas, VK_FORMAT_R8G8B8A8_UNORM));
      desc.bindings.push_back(ImageBinding{static_cast<uint32_t>(b.binding), &images.back()});
    } else if (b.resource == "gbuffer:normal") {
      images.push_back(GpuImage::texture(gpu(), as_image(g.normal, 4), VK_FORMAT_R16G16B16A16_SFLOAT));
      normal_image = &images.back();
      desc.bindings.push_back(ImageBinding{static_cast<uint32_t>(b.binding), &images.back()});
    } else if (b.resource == "gbuffer:depth" || b.resource == "gbuffer:back_depth") {
      images.push_back(GpuImage::texture(gpu(), as_image(b.resource == "gbuffer:depth" ? g.depth : g.back_depth, 1),
                                         VK_FORMAT_R32_SFLOAT));
      desc.bindings.push_back(ImageBinding{static_cast<uint32_t>(b.binding), &images.back()});
    } else {
      FAIL() << "unexpected resource " << b.resource;
    }
  }
  FullscreenPass pass(gpu(), desc);
  pass.run();
  const FloatImage out = pass.read_back();

  // The normals as the GPU holds them (half floats), which the reference must see too.
  GBufferImages seen = g;
  seen.normal = normal_image->read_back().pixels;
  const ReferenceImage ref = evaluate_reference(c, seen, u);
  const ReferenceImage below = evaluate_reference(c, seen, u, {-1e-4});
  const ReferenceImage above = evaluate_reference(c, seen, u, {1e-4});
  for (float v : out.pixels) ASSERT_TRUE(std::isfinite(v));
  for (double v : ref.color) ASSERT_TRUE(std::isfinite(v));
  ErrorStats e = compare_images(out.pixels, {&ref.color, &below.color, &above.color}, 4, seen, 2.0 / 255.0);
  EXPECT_EQ(e.non_finite, 0u);
  EXPECT_TRUE(e.passes(2.0 / 255.0)) << e.summary() << " worst at " << e.worst_x << "," << e.worst_y;
  EXPECT_EQ(e.covered, static_cast<size_t>(kW * kH - 1));
  EXPECT_EQ(out.at(0, 0, 3), 0.0f);  // the background pixel stays transparent
}

}  // namespace stylrun::test

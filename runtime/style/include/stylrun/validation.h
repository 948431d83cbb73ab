#pragma once
// `stylrun --validate`: the GPU's image, and every layer's behavior (through debug-view shaders),
// against the CPU reference evaluated on the G-buffer the GPU rendered.
#include <string>
#include <vector>

#include "gbuffer_images.h"
#include "image_compare.h"
#include "reference_evaluator.h"
#include "stylrun/style_renderer.h"

namespace stylrun {

struct ValidationEntry {
  std::string what;  // "layer 'rim' behavior" or "final image"
  ErrorStats stats;
};

struct ValidationReport {
  double tolerance = 2.0 / 255.0;
  std::vector<ValidationEntry> entries;  // layers first, the final image last
  bool passed() const;
  std::string text() const;
};

// How far GPU arithmetic may move a parameter before a map lookup. lavapipe's acos differs
// from the double one by up to 5e-5 (measured: diffuse behaviors, 1 - acos / pi), so a
// parameter that close to a hard step lands on either side of it. The reference bounds every
// value with this allowance at each lookup, carried through each value map's range into the
// lookups it feeds (ReferenceOptions::map_allowance), and a pixel may lie anywhere within its
// bounds: a value map's slope multiplies the GPU's error before the colour map's step or
// one-texel paint, which a point evaluation at +-kStepBias steps over.
constexpr double kStepBias = 1e-4;

// The rectangle the renderer's last frame drew its passes over (its scissor), for
// ReferenceOptions::region.
ScreenRect drawn_region(const StyleRenderer& renderer);

// The reference options --validate and the corpus use: nominal values and their bounds, within
// the region `renderer` (when given) draws its passes in.
ReferenceOptions bounded_reference(const StyleRenderer* renderer = nullptr);

GBufferImages read_gbuffer(const GBuffer& gbuffer);
UniformValues reference_uniforms(const stylc::Style& style, const FrameUniforms& frame);
// The shadow maps the renderer's shadow passes drew, into `g` (the reference's shadow(L) reads them).
void read_shadow_maps(const StyleRenderer& renderer, const stylc::Style& style, GBufferImages& g);

// Runs after renderer.render(); `compiled` is the style the renderer's plan came from.
ValidationReport validate(StyleRenderer& renderer, const stylc::CompileResult& compiled, const FrameUniforms& frame,
                          double tolerance);

}  // namespace stylrun

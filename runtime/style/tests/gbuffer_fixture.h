#pragma once
// A compiled style run on a G-buffer a test built by hand (stylrun/image_passes.h: uploaded as
// textures in the formats the G-buffer pass would write), every pass of its plan in order, with
// the CPU reference beside it. For hard cases no rasterizer produces: NaN normals, zero
// tangents, exact symmetric fields.
#include <memory>
#include <string>
#include <vector>

#include "gbuffer_images.h"
#include "stylrun/fullscreen_pass.h"
#include "stylrun/image_passes.h"
#include "stylrun/style_plan.h"
#include "stylrun/validation.h"
#include "uniform_values.h"

namespace stylrun::test {

class GBufferFixture {
 public:
  // Runs at once. `g` must hold every channel the style's manifest asks for.
  GBufferFixture(const stylc::CompileResult& compiled, const GBufferImages& g, const UniformValues& u);
  ~GBufferFixture();

  // Straight RGBA of the style pass.
  FloatImage color() const;
  // An earlier pass's output by its manifest name ("pre0", "lic0").
  FloatImage output(const std::string& name) const;
  // A node's value as grey (debug view) with the style pass's bindings.
  FloatImage node_view(stylc::ir::NodeId node);
  // The G-buffer as the GPU holds it (normals and tangents rounded to half floats): the
  // reference must be evaluated on this, not on the input.
  const GBufferImages& seen() const { return seen_; }
  // Every layer's behavior and the final image against the reference on seen(), with the
  // +-1e-4 map-bias rule of `stylrun --validate`.
  ValidationReport validate(double tolerance = 2.0 / 255.0);

 private:
  const stylc::CompileResult& compiled_;
  UniformValues uniforms_;
  StylePlan plan_;
  GBufferImages seen_;
  std::unique_ptr<ImagePasses> passes_;
};

// Every value finite.
bool all_finite(const FloatImage& image);
// A pre-pass attachment's values: channels 1..3 finite everywhere; channel 0, the surface key,
// `g`'s depth where covered (a NaN depth stays NaN) and NaN elsewhere. `g`: the fixture's seen().
bool prepass_values_finite(const FloatImage& pre, const GBufferImages& g);

}  // namespace stylrun::test

#pragma once
// The CPU reference: evaluates a compiled style's optimized IR in double precision on a G-buffer,
// pixel by pixel. It is written from the format's formulas (docs/style-format.md, RR-9225), not
// from the GLSL snippets, so the GPU and the reference check each other. It reads the same
// quantized atlas texels and the same uniform values the GPU gets.
#include <array>
#include <vector>

#include "gbuffer_images.h"
#include "stylc/compiler.h"
#include "uniform_values.h"

namespace stylrun {

struct ReferenceOptions {
  // Added to every map lookup's parameter. Evaluating at +-bias brackets the float rounding of
  // a parameter that sits on a hard step, where one ulp picks the colour of either side.
  double map_bias = 0;
};

struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<double> color;                  // straight RGBA; 0 where not covered
  std::vector<std::vector<double>> behaviors;  // per layer of the optimized module
  std::vector<std::vector<double>> nodes;      // per IR node, only when requested
};

ReferenceImage evaluate_reference(const stylc::CompileResult& compiled, const GBufferImages& g, const UniformValues& u,
                                  const ReferenceOptions& options = {}, bool keep_nodes = false);

// evaluate_reference's values at one pixel (the live page's probe), in the time and memory of one
// pixel: only a style with LIC also computes its pre-pass and LIC images, a few floats a pixel.
struct ReferencePixel {
  bool covered = false;
  std::array<double, 4> color{};  // straight RGBA; 0 where not covered
  std::vector<double> behaviors;  // per layer
  std::vector<double> nodes;      // per IR node
};
ReferencePixel evaluate_reference_pixel(const stylc::CompileResult& compiled, const GBufferImages& g, const UniformValues& u,
                                        int x, int y, const ReferenceOptions& options = {});

}  // namespace stylrun

#pragma once
// The CPU reference: evaluates a compiled style's optimized IR in double precision on a G-buffer,
// pixel by pixel. It is written from the format's formulas (docs/style-format.md, RR-9225), not
// from the GLSL snippets, so the GPU and the reference check each other. It reads the same
// quantized atlas texels and the same uniform values the GPU gets.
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

}  // namespace stylrun

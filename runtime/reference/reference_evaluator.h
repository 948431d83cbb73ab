#pragma once
// The CPU reference: evaluates a compiled style's optimized IR in double precision on a G-buffer,
// pixel by pixel. It is written from the format's formulas (docs/style-format.md, RR-9225), not
// from the GLSL snippets, so the GPU and the reference check each other. It reads the same
// quantized atlas texels and the same uniform values the GPU gets.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "distance_twin.h"
#include "gbuffer_images.h"
#include "stylc/compiler.h"
#include "uniform_values.h"

namespace stylrun {

struct ReferenceOptions {
  // Added to every map lookup's parameter. Evaluating at +-bias brackets the float rounding of
  // a parameter that sits on a hard step, where one ulp picks the colour of either side.
  double map_bias = 0;
  // With an allowance a, every value is also bounded: each lookup's parameter may lie anywhere
  // within a of the bounds of its input, the lookup's bounds being the map's range over that
  // interval, and the bounds go on through the arithmetic, the next lookups and compositing
  // (color_low / color_high). A value map's slope widens its output's bounds, and a colour
  // map's hard step or one-texel paint within them is in the range: a point evaluation at
  // +-a would step over both.
  double map_allowance = 0;
  // Where the renderer draws its passes (its scissor): nothing is drawn outside, and the
  // distance passes' floods see no seed there (distance_twin.h).
  ScreenRect region{};
};

struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<double> color;                  // straight RGBA; 0 where not drawn
  // 1 where the style pass draws: covered, or beyond the silhouette within the widest extend.
  std::vector<uint8_t> drawn;
  std::vector<std::vector<double>> behaviors;  // per layer of the optimized module, where drawn
  std::vector<std::vector<double>> nodes;      // per IR node, only when requested
  // With map_allowance: the bounds of color and behaviors, per pixel (nominal where uncovered).
  std::vector<double> color_low, color_high;
  std::vector<std::vector<double>> behaviors_low, behaviors_high;
};

ReferenceImage evaluate_reference(const stylc::CompileResult& compiled, const GBufferImages& g, const UniformValues& u,
                                  const ReferenceOptions& options = {}, bool keep_nodes = false);

// evaluate_reference's values at one pixel (the live page's probe), in the time and memory of one
// pixel: only a style with screen passes also computes their images (LIC's pre-pass and LIC
// images, the distance floods), a few floats a pixel.
struct ReferencePixel {
  bool covered = false;           // drawn: covered, or within the widest extend beyond it
  std::array<double, 4> color{};  // straight RGBA; 0 where not drawn
  std::vector<double> behaviors;  // per layer
  std::vector<double> nodes;      // per IR node
};
ReferencePixel evaluate_reference_pixel(const stylc::CompileResult& compiled, const GBufferImages& g, const UniformValues& u,
                                        int x, int y, const ReferenceOptions& options = {});

// Whether the reference computes the screen pass kind `kind` ("lic"): evaluate_reference throws
// std::logic_error on a style compiled by a stylc with a kind it lacks.
bool has_screen_pass_twin(const std::string& kind);

}  // namespace stylrun

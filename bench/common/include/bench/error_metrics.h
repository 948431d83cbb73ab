#pragma once
// Error of a GPU image against the double-precision CPU reference (runtime/reference).
//
// The reference is evaluate_reference() of one compile (for bench/knobs: the style at its
// DEFAULT quality) on the G-buffer the GPU rendered, so a knob's error is what it costs against
// the exact math of the default. As in `stylrun --validate`, it is evaluated three times (map
// parameters moved by 0 and +-1e-4): a pixel whose value sits on a hard step of a map may take
// either side, and that one-ulp flip is not the knob's cost.
#include <vector>

#include "gbuffer_images.h"
#include "image_compare.h"
#include "reference_evaluator.h"
#include "stylrun/style_renderer.h"

namespace bench {

class StyleRun;
using stylrun::ErrorStats;  // max_abs, mean_abs, psnr (dB, over covered pixels), non_finite, covered

struct Reference {
  stylrun::GBufferImages gbuffer;  // as read back from the GPU; its coverage selects the pixels
  stylrun::ReferenceImage plain, below, above;
};

// The reference of `run`'s own compile on the G-buffer `run` rendered.
Reference make_reference(StyleRun& run);
// The reference of `compiled` on `gbuffer` with `run`'s uniforms (same camera and lights).
Reference make_reference(const stylc::CompileResult& compiled, const stylrun::GBufferImages& gbuffer,
                         const stylrun::FrameUniforms& frame);

// `rgba` holds 4 floats per pixel (e.g. StyleRun::output8()).
ErrorStats measure_error(const std::vector<float>& rgba, const Reference& ref);

// PSNR in dB of a mean squared error over values in [0, 1] (infinity for 0).
double psnr_from_mse(double mse);

}  // namespace bench

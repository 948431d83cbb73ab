#include "bench/error_metrics.h"

#include <cmath>
#include <limits>

#include "bench/scene.h"
#include "stylrun/validation.h"

namespace bench {
namespace {
// As stylrun --validate (runtime/style/src/validation.cpp): how far GPU arithmetic may move a
// map parameter, so a value on a hard step may take either side.
constexpr double kStepBias = 1e-4;
}  // namespace

Reference make_reference(const stylc::CompileResult& compiled, const stylrun::GBufferImages& g,
                         const stylrun::FrameUniforms& frame) {
  Reference r;
  r.gbuffer = g;
  const stylrun::UniformValues u = stylrun::reference_uniforms(compiled.style, frame);
  r.plain = stylrun::evaluate_reference(compiled, g, u);
  r.below = stylrun::evaluate_reference(compiled, g, u, {-kStepBias});
  r.above = stylrun::evaluate_reference(compiled, g, u, {+kStepBias});
  return r;
}

Reference make_reference(StyleRun& run) {
  return make_reference(run.compiled(), stylrun::read_gbuffer(run.renderer().gbuffer()), run.frame());
}

ErrorStats measure_error(const std::vector<float>& rgba, const Reference& ref) {
  // The tolerance only decides which pixels count as "step" and "over tolerance"; the accuracy
  // bar of the issue is 1/255.
  return stylrun::compare_images(rgba, {&ref.plain.color, &ref.below.color, &ref.above.color}, 4, ref.gbuffer,
                                 1.0 / 255.0);
}

double psnr_from_mse(double mse) {
  return mse > 0 ? 10 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

}  // namespace bench

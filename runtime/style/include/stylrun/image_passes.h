#pragma once
// A deferred style's passes run over a G-buffer given as images instead of drawn from a mesh:
// the conformance corpus replays a recorded G-buffer on any device (stylrun --check-corpus), and
// the hard-case tests feed G-buffers no rasterizer produces (NaN normals, exact symmetric
// fields). Each channel is uploaded in the format the G-buffer pass writes (so normals round to
// half floats, as drawn ones do); the passes run once, in the plan's order, over the whole image.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "stylrun/fullscreen_pass.h"
#include "stylrun/gbuffer.h"
#include "stylrun/style_plan.h"

namespace stylrun {

class ImagePasses {
 public:
  // `gbuffer` holds every channel the plan reads, all one size; `uniforms` is the std140 block
  // (plan.uniform_size bytes). Throws stylrun::Error on a forward plan, a missing or odd-sized
  // channel or a block of the wrong size.
  ImagePasses(const Context& ctx, const StylePlan& plan, const std::map<GBufferChannel, FloatImage>& gbuffer,
              const std::vector<std::byte>& uniforms);
  ~ImagePasses();

  // Straight RGBA of the style pass (the last).
  FloatImage color() const;
  // An earlier pass's output by its manifest name ("pre0", "lic0").
  FloatImage output(const std::string& name) const;
  // A channel as the GPU holds it (after the upload's rounding).
  const GpuImage& gbuffer_image(GBufferChannel channel) const;
  // What `pass` binds, for another shader with its bindings (a debug view).
  std::vector<PassBinding> bindings(const PassPlan& pass) const;
  VkExtent2D extent() const { return extent_; }

 private:
  const StylePlan& plan_;
  VkExtent2D extent_{};
  std::vector<std::byte> uniforms_;
  std::unique_ptr<GpuImage> atlas_;
  std::map<GBufferChannel, std::unique_ptr<GpuImage>> gbuffer_;
  std::vector<std::unique_ptr<FullscreenPass>> passes_;
};

}  // namespace stylrun

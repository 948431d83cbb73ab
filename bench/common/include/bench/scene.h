#pragma once
// One Vulkan context and one mesh shared by every run of a benchmark, and one compiled style
// rendered on it at WxH with the default camera (stylrun's: azimuth 30, elevation 20,
// auto-framed). Construction renders once, so lavapipe's JIT compile at the first draw is
// never timed.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stylc/compiler.h"
#include "stylrun/context.h"
#include "stylrun/gpu_mesh.h"
#include "stylrun/mesh.h"
#include "stylrun/style_renderer.h"

namespace bench {

class Scene {
 public:
  // Sets LP_NUM_THREADS (see machine.h) before the Vulkan context exists.
  explicit Scene(const std::string& mesh = "builtin:knot");
  const stylrun::Context& context() const { return *ctx_; }
  const stylrun::GpuMesh& gpu_mesh() const { return *gpu_mesh_; }
  const stylrun::BoundingSphere& bounds() const { return bounds_; }
  const stylrun::ViewSettings& view() const { return view_; }
  const std::string& mesh_name() const { return mesh_name_; }

 private:
  std::string mesh_name_;
  std::unique_ptr<stylrun::Context> ctx_;
  std::unique_ptr<stylrun::GpuMesh> gpu_mesh_;
  stylrun::BoundingSphere bounds_;
  stylrun::ViewSettings view_;
};

class StyleRun {
 public:
  StyleRun(const Scene& scene, stylc::CompileResult compiled, uint32_t width, uint32_t height);
  // A compiled style read from disk, as an engine loads it (stylrun::load_plan): for shaders
  // kept frozen in bench/ as a baseline. compiled() is then empty.
  StyleRun(const Scene& scene, stylrun::StylePlan plan, uint32_t width, uint32_t height);
  StyleRun(const StyleRun&) = delete;
  StyleRun& operator=(const StyleRun&) = delete;

  // GPU time (timestamp queries) of the style passes run once more on the same inputs, in ms.
  // Throws when the device has no timestamps.
  double time_once();
  // The final image quantized to 8 bits per channel as an rgba8 target would store it
  // (round(clamp(v) * 255) / 255; NaN stays NaN so it is counted), RGBA floats.
  std::vector<float> output8() const;
  stylrun::FloatImage output_float() const { return renderer_->color(); }
  const stylc::CompileResult& compiled() const { return compiled_; }
  stylrun::StyleRenderer& renderer() { return *renderer_; }
  const stylrun::StylePlan& plan() const { return *plan_; }
  const stylrun::FrameUniforms& frame() const { return frame_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  stylc::CompileResult compiled_;
  std::unique_ptr<stylrun::StylePlan> plan_;  // the renderer keeps a reference: lives as long
  std::unique_ptr<stylrun::StyleRenderer> renderer_;
  stylrun::FrameUniforms frame_;
  void start(const Scene& scene);
  uint32_t width_, height_;
};

// round(clamp(v, 0, 1) * 255) / 255 per value; NaN stays NaN.
std::vector<float> quantize_unorm8(const std::vector<float>& values);

// Writes RGBA floats (straight alpha) as an 8-bit PNG, atomically (stylrun::write_png).
void write_png(const std::string& path, const stylrun::FloatImage& image);

}  // namespace bench

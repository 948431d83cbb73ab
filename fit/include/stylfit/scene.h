#pragma once
// The mesh on headless Vulkan (the runtime library, as stylrun draws it): the G-buffer of a
// sample's view for the candidates, and a compiled style rendered from any view.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "gbuffer_images.h"
#include "stylc/compiler.h"
#include "stylfit/sample.h"
#include "stylrun/context.h"
#include "stylrun/gpu_mesh.h"

namespace stylfit {

// shadow(L) is a candidate for the first this many of the samples' lights (by name): each has a
// shadow map per sample of 2048 x 2048 floats (16 MiB, the format's default resolution).
inline constexpr size_t kMaxShadowLights = 4;

// A sample's G-buffer with what shadow(L) reads beside it: `shadows[i].light` and
// `shadow_matrices[i]` index the view's lights (SampleView::lights), by name, not a style's.
struct SampleGBuffer : stylrun::GBufferImages {
  std::vector<std::array<float, 16>> shadow_matrices;  // column-major, as the renderer drew each map
};

class Scene {
 public:
  // `mesh`: a path or builtin:NAME, as stylrun --mesh takes it. Sets LP_NUM_THREADS to the core
  // count unless set (lavapipe's default), before the Vulkan context exists.
  explicit Scene(const std::string& mesh);
  ~Scene();
  const stylrun::BoundingSphere& bounds() const { return bounds_; }
  const stylrun::Context& context() const { return *ctx_; }
  const std::string& mesh_name() const { return mesh_name_; }

  // The G-buffer every candidate reads (normal, depth, back depth, position) of `view` at
  // width x height, and each of the view's lights' shadow map.
  SampleGBuffer gbuffer(const SampleView& view, uint32_t width, uint32_t height) const;
  // `compiled` (a deferred style) drawn from `view`, as stylrun -o draws it.
  stylrun::FloatImage render(const stylc::CompileResult& compiled, const stylrun::ViewSettings& view, uint32_t width,
                             uint32_t height, stylrun::FrameUniforms* uniforms = nullptr,
                             stylrun::GBufferImages* gbuffer = nullptr) const;

 private:
  std::string mesh_name_;
  std::unique_ptr<stylrun::Context> ctx_;
  std::unique_ptr<stylrun::GpuMesh> gpu_mesh_;
  stylrun::BoundingSphere bounds_;
};

// Compiles style text in memory (SPIR-V for the renderer, or only the front half when
// `front_only`); throws std::runtime_error with the diagnostics on errors.
stylc::CompileResult compile_text(const std::string& text, const std::string& name, bool front_only = false);

}  // namespace stylfit

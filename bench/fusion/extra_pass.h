#pragma once
// A full-screen pass that is not the renderer's own but runs over its last frame: a
// per-layer shader or a hand-written one, reading the renderer's G-buffer images, its own
// atlas and uniforms filled from the frame's uniforms (as StyleRenderer::render fills the
// style's), plus extra images (the composite so far) at bindings of its own.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stylrun/fullscreen_pass.h"
#include "stylrun/style_renderer.h"

namespace stylbench {

class ExtraPass {
 public:
  // `plan` gives the bindings (its last pass's inputs), the uniform layout and the atlas;
  // `spirv` the shader to run (empty: the plan's own style-pass shader). `extra` adds
  // bindings such as the previous composite. The plan must outlive the pass.
  ExtraPass(const stylrun::Context& ctx, const stylrun::StylePlan& plan, const stylrun::StyleRenderer& renderer,
            std::vector<uint32_t> spirv = {}, std::vector<stylrun::ImageBinding> extra = {});

  // Uniform bytes for this frame (lights by name, view, params' defaults).
  void set_frame(const stylrun::FrameUniforms& frame);
  std::optional<double> run(std::optional<VkRect2D> scissor) { return pass_->run(scissor); }
  const stylrun::GpuImage& output() const { return pass_->output(); }
  stylrun::FloatImage read_back() const { return pass_->read_back(); }

 private:
  const stylrun::StylePlan& plan_;
  std::optional<stylrun::GpuImage> atlas_;
  std::unique_ptr<stylrun::FullscreenPass> pass_;
  std::vector<std::byte> uniform_bytes_;
  std::optional<uint32_t> uniform_binding_;
};

}  // namespace stylbench

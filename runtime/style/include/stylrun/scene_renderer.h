#pragma once
// Several styles on a scene's objects in one deferred frame (docs/scenes.md): one G-buffer
// holding the union of the channels the styles read, drawn once with every object; where more
// than one style is on screen, an object pass numbering each pixel's object; then each style's
// passes over the screen rectangle of its own objects (a style with none on screen is not run),
// and the image taken, pixel by pixel, from the style of the object it shows.
#include <memory>
#include <optional>
#include <vector>

#include "stylrun/scene.h"
#include "stylrun/style_renderer.h"

namespace stylrun {

struct SceneStyle {
  const StylePlan* plan = nullptr;  // must outlive the renderer
  std::vector<size_t> objects;      // which of the scene's objects it shades
};

struct SceneFrame {
  Camera camera;
  BoundingSphere scene;
  std::vector<std::optional<FrameUniforms>> styles;  // per style; nullopt: none of its objects on screen
};

class SceneRenderer {
 public:
  // Throws when a style is forward (a scene is drawn deferred) or an object has no style.
  SceneRenderer(const Context& ctx, const std::vector<SceneObject>& objects, std::vector<SceneStyle> styles,
                VkExtent2D extent);
  ~SceneRenderer();

  // `view.light_overrides` may name lights of any style: each style takes those it has.
  const SceneFrame& render(const ViewSettings& view);
  // Straight RGBA floats of the last render, row 0 at the top: each covered pixel from its
  // object's style; the background from the first style drawing beyond its silhouette there
  // (a layer with `extend`), else transparent.
  FloatImage color() const;
  // The last render's object numbers: k + 1 where object k is the nearest surface, 0 in the
  // background (r channel). Drawn only when more than one style is on screen; otherwise made
  // from the G-buffer's coverage and the one style's first object.
  FloatImage object_image() const;

  size_t style_count() const { return styles_.size(); }
  StyleRenderer& style(size_t i) { return *renderers_[i]; }
  const SceneStyle& scene_style(size_t i) const { return styles_[i]; }
  const GBuffer& gbuffer() const { return *gbuffer_; }
  const Mesh& merged_mesh() const { return merged_; }
  const BoundingSphere& bounds() const { return bounds_; }
  std::optional<double> gbuffer_ms() const { return gbuffer_ms_; }
  std::optional<double> objects_ms() const { return objects_ms_; }  // 0 when not drawn

 private:
  std::vector<SceneStyle> styles_;
  Mesh merged_;
  BoundingSphere bounds_;
  std::vector<BoundingSphere> object_bounds_, style_bounds_;
  std::vector<uint32_t> style_of_object_;
  std::unique_ptr<GpuMesh> gpu_mesh_, gpu_numbered_;
  std::shared_ptr<GBuffer> gbuffer_;
  std::unique_ptr<GBuffer> objects_;  // the object pass: numbers through the curvature channel
  std::vector<std::unique_ptr<StyleRenderer>> renderers_;
  SceneFrame frame_;
  bool objects_drawn_ = false;
  std::optional<double> gbuffer_ms_, objects_ms_;
};

}  // namespace stylrun

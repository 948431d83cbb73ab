#pragma once
// One style on one mesh: the G-buffer pass for exactly the style's channels, then the style's
// full-screen pass over the screen rectangle the object covers, with uniforms filled from the
// camera (lights turned into view space) as docs/manifest.md says an engine does. A forward style
// (docs/forward.md) draws the mesh in its own passes instead: its surface prepasses make the
// G-buffer it needs, its material the image.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "stylrun/camera.h"
#include "stylrun/context.h"
#include "stylrun/fullscreen_pass.h"
#include "stylrun/gbuffer.h"
#include "stylrun/gpu_mesh.h"
#include "stylrun/style_plan.h"

namespace stylrun {

struct ViewSettings {
  OrbitParams orbit;
  std::map<std::string, glm::vec3> light_overrides;  // world direction toward the light, by name
  float light_orbit_deg = 0;                          // turns every light about +Y
};

struct FrameUniforms {
  Camera camera;
  std::map<std::string, glm::vec4> lights;  // name -> view-space direction, intensity
  std::map<std::string, float> params;
  glm::vec4 view{0.0f};
  glm::vec4 object{0.0f, 0.0f, 0.0f, 1.0f};  // the mesh's bounding sphere: centre, 1 / radius
  std::map<std::string, glm::mat4> shadow_matrices;  // light name -> its shadow_matrix
};

// The row order the style passes see (docs/targets.md). `down` is Vulkan's: row 0 at the top.
// `up` runs them as an OpenGL engine would: over a copy of each G-buffer image stored bottom row
// first, with STYLC_ROWS_DOWN = -1; color() turns the result back. For the test that the
// row-order constant keeps curvature, LIC and the view vector right on the GL targets.
enum class RowOrder { down, up };

// A shadow pass's matrix (the manifest's shadow_matrix, stylc/shadow.h) for the world-space
// direction toward the light and the mesh's bounding sphere.
glm::mat4 shadow_transform(const glm::vec3& toward_light, const BoundingSphere& bounds);

// A style's share of a scene's frame (docs/scenes.md): the camera and the shadow maps are framed
// on the whole scene's sphere, while the `object` uniform stays the style's objects' sphere (the
// `bounds` given to render()) and its passes run over `rect`, where its objects are on screen.
struct SceneScope {
  BoundingSphere scene;
  VkRect2D rect{};
};

// Which G-buffer a renderer may take from another: one with exactly the style's channels (the
// live server's), or one holding at least them (a scene's, the union of its styles').
enum class GBufferReuse { exact, superset };

class StyleRenderer {
 public:
  // `reuse`: another renderer's G-buffer (shared_gbuffer()), taken instead of a new one where it
  // has this deferred style's channels and extent at the manifest's precision; otherwise ignored.
  // The live server keeps one across edits of a style, so that an edit need not draw the mesh.
  StyleRenderer(const Context& ctx, const StylePlan& plan, VkExtent2D extent, RowOrder rows = RowOrder::down,
                GBufferPrecision precision = GBufferPrecision::manifest, std::shared_ptr<GBuffer> reuse = nullptr,
                GBufferReuse reuse_rule = GBufferReuse::exact);
  ~StyleRenderer();

  // Renders the G-buffer and the style; returns the uniforms it used. draw_gbuffer false skips
  // the G-buffer, for a caller that knows it already holds this mesh from this view (a shared
  // one, drawn by another renderer with the same view): only the style's passes run.
  // `scene`: this style is one of a scene's (the mesh is then the whole scene, every object a
  // caster in the shadow maps).
  FrameUniforms render(const GpuMesh& mesh, const BoundingSphere& bounds, const ViewSettings& view, bool draw_gbuffer = true,
                       const SceneScope* scene = nullptr);
  std::shared_ptr<GBuffer> shared_gbuffer() const { return gbuffer_; }
  // Uploads the plan's atlas again, into the same texture: for a caller that changed the plan's
  // atlas texels in place (same size and format), a map edit that leaves every shader as it was.
  void reload_atlas();
  // Straight RGBA floats of the last render, row 0 at the top.
  FloatImage color() const;
  // The G-buffer stylrun rendered (deferred styles; a forward style's is its surface passes').
  const StylePlan& plan() const { return plan_; }
  const GBuffer& gbuffer() const;
  std::optional<double> gbuffer_ms() const { return gbuffer_ms_; }
  std::optional<double> style_ms() const { return style_ms_; }
  // Runs the style's passes again (same inputs) and returns their GPU time: for benchmarks.
  std::optional<double> rerun_style();
  // Each pass's GPU time in the last rerun_style(), in the plan's order (nullopt: a surface pass,
  // drawn by render(), or no timestamps): where a style's time goes, for benchmarks.
  const std::vector<std::optional<double>>& pass_ms() const { return pass_ms_; }
  // Another fragment shader with the style pass's bindings (a debug view) over the last frame.
  // Each shader's pass is kept (by its SPIR-V) for the renderer's life: the live page asks for
  // the same views again after every camera move, and making a pipeline is what costs.
  FloatImage run_with(const std::vector<uint32_t>& spirv, const std::string& name);
  // An earlier pass's output by its manifest name ("pre0", "lic0"), as last rendered.
  FloatImage read_output(const std::string& name) const;
  // On (the default), render() limits the style passes to the object's screen rectangle; off,
  // they cover the whole image: for benchmarks measuring what the scissor saves.
  void set_scissor_enabled(bool enabled) { scissor_enabled_ = enabled; }
  // The rectangle the last render() drew the style passes over (nullopt: the whole image).
  std::optional<VkRect2D> scissor() const { return scissor_; }
  // The uniform block of the last render(), std140, as the passes read it.
  const std::vector<std::byte>& uniform_bytes() const { return uniform_bytes_; }
  // A scene draws a light's shadow map once for the styles that would draw the same one
  // (docs/scenes.md): shadow pass `pass` is then not run, and what reads its map (the passes,
  // the debug views, read_output) reads `map` instead, until called again with nullptr.
  void share_shadow_map(size_t pass, const GpuImage* map);
  // Pass `pass`'s first output as last run (a shadow pass's map, for another style to share).
  const GpuImage& pass_output(size_t pass) const;

 private:
  std::vector<PassBinding> bindings(const PassPlan& pass) const;
  const GpuImage& output_image(const std::string& name) const;
  const GpuImage& surface_image(const std::string& channel) const;
  const Context& ctx_;
  const StylePlan& plan_;
  VkExtent2D extent_;
  std::shared_ptr<GBuffer> gbuffer_;  // deferred styles
  std::optional<GpuImage> atlas_;
  std::vector<std::unique_ptr<FullscreenPass>> passes_;  // the plan's, in order
  std::map<std::vector<uint32_t>, std::unique_ptr<FullscreenPass>> views_;  // run_with's, by SPIR-V
  std::vector<std::byte> uniform_bytes_;
  std::optional<VkRect2D> scissor_;
  bool scissor_enabled_ = true;
  std::optional<double> gbuffer_ms_, style_ms_;
  std::vector<std::optional<double>> pass_ms_;
  std::vector<const GpuImage*> shared_maps_;  // per pass: another style's shadow map, or nullptr
  void bind_pass_inputs(FullscreenPass& pass, const PassPlan& plan);
  RowOrder rows_ = RowOrder::down;
  std::map<GBufferChannel, GpuImage> upside_down_;  // RowOrder::up: the G-buffer as GL stores it
};

// The manifest's light directions after overrides and orbit, by name (world space).
std::map<std::string, glm::vec3> world_lights(const StylePlan& plan, const ViewSettings& view);

}  // namespace stylrun

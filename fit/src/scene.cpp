#include "stylfit/scene.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <glm/gtc/type_ptr.hpp>

#include "stylrun/style_plan.h"
#include "stylrun/style_renderer.h"
#include "stylrun/validation.h"

namespace stylfit {

Scene::Scene(const std::string& mesh) : mesh_name_(mesh) {
  if (!std::getenv("LP_NUM_THREADS"))
    setenv("LP_NUM_THREADS", std::to_string(std::max(1u, std::thread::hardware_concurrency())).c_str(), 0);
  const stylrun::Mesh m = stylrun::load_mesh(mesh);
  ctx_ = std::make_unique<stylrun::Context>();
  gpu_mesh_ = std::make_unique<stylrun::GpuMesh>(*ctx_, m);
  bounds_ = stylrun::bounding_sphere(m);
}

Scene::~Scene() = default;

stylc::CompileResult compile_text(const std::string& text, const std::string& name, bool front_only) {
  stylc::CompileOptions o;
  o.style_path = name;
  o.style_text = text;
  o.target = "spirv";
  o.output_path = "stylfit.spv";
  o.stop_after_glsl = front_only;
  stylc::CompileResult r = stylc::compile(o);
  if (!r.ok) throw std::runtime_error("internal error: a style stylfit wrote does not compile:\n" + r.diagnostics_text);
  return r;
}

SampleGBuffer Scene::gbuffer(const SampleView& view, uint32_t width, uint32_t height) const {
  // A style that reads every G-buffer image and shadow map a candidate can read; its colour is
  // not used. Its lights are the view's, in their order, so that each has its shadow pass.
  std::string lights, shadows;
  for (size_t i = 0; i < view.lights.size(); ++i) {
    lights += "  " + view.lights[i].name + ": { direction: [0, 0, 1] }\n";
    if (i < kMaxShadowLights) shadows += ", shadow(" + view.lights[i].name + ")";
  }
  if (lights.empty()) lights = "  probe: { direction: [0, 0, 1] }\n";
  const std::string first = view.lights.empty() ? "probe" : view.lights[0].name;
  const stylc::CompileResult probe =
      compile_text("stylc: 1\nlights:\n" + lights + "layers:\n  - behavior: \"screen(diffuse(" + first +
                       "), silhouette, curvature, thickness" + shadows + ")\"\n",
                   "stylfit-probe.yaml");
  SampleGBuffer g;
  stylrun::FrameUniforms frame;
  render(probe, view_settings(view, bounds_), width, height, &frame, &g);
  for (stylrun::ShadowMapImage& map : g.shadows) {
    const std::string& name = probe.style.lights.at(static_cast<size_t>(map.light)).name;
    for (size_t i = 0; i < view.lights.size(); ++i)
      if (view.lights[i].name == name) map.light = static_cast<int>(i);
  }
  g.shadow_matrices.assign(view.lights.size(), {});
  for (size_t i = 0; i < view.lights.size(); ++i)
    if (auto it = frame.shadow_matrices.find(view.lights[i].name); it != frame.shadow_matrices.end())
      std::memcpy(g.shadow_matrices[i].data(), glm::value_ptr(it->second), sizeof g.shadow_matrices[i]);
  return g;
}

stylrun::FloatImage Scene::render(const stylc::CompileResult& compiled, const stylrun::ViewSettings& view, uint32_t width,
                                  uint32_t height, stylrun::FrameUniforms* uniforms,
                                  stylrun::GBufferImages* gbuffer) const {
  const stylrun::StylePlan plan = stylrun::plan_from(compiled);
  stylrun::StyleRenderer renderer(*ctx_, plan, {width, height});
  // The compiler drops the lights no live layer reads; the renderer refuses overrides of those.
  stylrun::ViewSettings used = view;
  for (auto it = used.light_overrides.begin(); it != used.light_overrides.end();) {
    bool found = false;
    for (const auto& m : plan.uniforms) found = found || (m.semantic == "light" && m.light == it->first);
    it = found ? std::next(it) : used.light_overrides.erase(it);
  }
  const stylrun::FrameUniforms frame = renderer.render(*gpu_mesh_, bounds_, used);
  if (uniforms) *uniforms = frame;
  if (gbuffer) {
    *gbuffer = stylrun::read_gbuffer(renderer.gbuffer());
    stylrun::read_shadow_maps(renderer, compiled.style, *gbuffer);
  }
  return renderer.color();
}

}  // namespace stylfit

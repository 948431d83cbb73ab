#include "stylfit/scene.h"

#include <cstdlib>
#include <stdexcept>
#include <thread>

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

stylrun::GBufferImages Scene::gbuffer(const SampleView& view, uint32_t width, uint32_t height) const {
  // A style that reads every G-buffer image a candidate can read; its colour is not used.
  std::string text = "stylc: 1\nlights:\n  probe: { direction: [0, 0, 1] }\nlayers:\n"
                     "  - behavior: \"screen(diffuse(probe), silhouette, curvature, thickness)\"\n";
  static const stylc::CompileResult probe = compile_text(text, "stylfit-probe.yaml");
  stylrun::GBufferImages g;
  render(probe, view_settings(view, bounds_), width, height, nullptr, &g);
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
  if (gbuffer) *gbuffer = stylrun::read_gbuffer(renderer.gbuffer());
  return renderer.color();
}

}  // namespace stylfit

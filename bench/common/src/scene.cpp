#include "bench/scene.h"

#include <cmath>
#include <stdexcept>

#include "bench/machine.h"
#include "stylrun/image_io.h"
#include "stylrun/style_plan.h"

namespace bench {

Scene::Scene(const std::string& mesh) : mesh_name_(mesh) {
  set_lp_num_threads();
  ctx_ = std::make_unique<stylrun::Context>();
  const stylrun::Mesh m = stylrun::load_mesh(mesh);
  gpu_mesh_ = std::make_unique<stylrun::GpuMesh>(*ctx_, m);
  bounds_ = stylrun::bounding_sphere(m);
  // stylrun's default camera, so figures match `stylrun --repeat`.
  view_.orbit.azimuth_deg = 30;
  view_.orbit.elevation_deg = 20;
}

StyleRun::StyleRun(const Scene& scene, stylc::CompileResult compiled, uint32_t width, uint32_t height)
    : compiled_(std::move(compiled)), width_(width), height_(height) {
  plan_ = std::make_unique<stylrun::StylePlan>(stylrun::plan_from(compiled_));
  start(scene);
}

StyleRun::StyleRun(const Scene& scene, stylrun::StylePlan plan, uint32_t width, uint32_t height)
    : width_(width), height_(height) {
  plan_ = std::make_unique<stylrun::StylePlan>(std::move(plan));
  start(scene);
}

void StyleRun::start(const Scene& scene) {
  renderer_ = std::make_unique<stylrun::StyleRenderer>(scene.context(), *plan_, VkExtent2D{width_, height_});
  frame_ = renderer_->render(scene.gpu_mesh(), scene.bounds(), scene.view());
}

double StyleRun::time_once() {
  const auto ms = renderer_->rerun_style();
  if (!ms) throw std::runtime_error("the device has no timestamp queries: nothing to time");
  return *ms;
}

std::vector<float> quantize_unorm8(const std::vector<float>& values) {
  std::vector<float> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    out[i] = std::isnan(v) ? v : std::round(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f) / 255.0f;
  }
  return out;
}

std::vector<float> StyleRun::output8() const { return quantize_unorm8(renderer_->color().pixels); }

void write_png(const std::string& path, const stylrun::FloatImage& image) { stylrun::write_png(path, image); }

}  // namespace bench

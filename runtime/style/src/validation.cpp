#include "stylrun/validation.h"

#include <cstdio>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "stylrun/error.h"

namespace stylrun {
namespace {

std::vector<float> as_vector(const FloatImage& img) { return img.pixels; }

}  // namespace

bool ValidationReport::passed() const {
  for (const auto& e : entries)
    if (!e.stats.passes(tolerance)) return false;
  return !entries.empty();
}

std::string ValidationReport::text() const {
  std::string out;
  char buf[128];
  for (const auto& e : entries) {
    std::snprintf(buf, sizeof buf, "%-32s ", e.what.c_str());
    out += buf + e.stats.summary() + (e.stats.passes(tolerance) ? "" : "  FAIL") + "\n";
  }
  std::snprintf(buf, sizeof buf, "tolerance %.6f (%.2f/255): %s\n", tolerance, tolerance * 255, passed() ? "passed" : "FAILED");
  return out + buf;
}

ScreenRect drawn_region(const StyleRenderer& renderer) {
  if (!renderer.scissor()) return {};
  const VkRect2D r = *renderer.scissor();
  return {r.offset.x, r.offset.y, static_cast<int>(r.extent.width), static_cast<int>(r.extent.height)};
}

ReferenceOptions bounded_reference(const StyleRenderer* renderer) {
  ReferenceOptions o;
  o.map_allowance = kStepBias;
  if (renderer) o.region = drawn_region(*renderer);
  return o;
}

GBufferImages read_gbuffer(const GBuffer& gbuffer) {
  GBufferImages g;
  g.width = static_cast<int>(gbuffer.extent().width);
  g.height = static_cast<int>(gbuffer.extent().height);
  auto take = [&](GBufferChannel c, std::vector<float>& into) {
    if (gbuffer.channels().contains(c)) into = gbuffer.read_back(c).pixels;
  };
  take(GBufferChannel::normal, g.normal);
  take(GBufferChannel::depth, g.depth);
  take(GBufferChannel::position, g.position);
  take(GBufferChannel::tangent, g.tangent);
  take(GBufferChannel::back_depth, g.back_depth);
  take(GBufferChannel::mean_curvature, g.mean_curvature);
  return g;
}

UniformValues reference_uniforms(const stylc::Style& style, const FrameUniforms& frame) {
  UniformValues u;
  for (const stylc::Light& l : style.lights) {
    auto it = frame.lights.find(l.name);
    const glm::vec4 v = it != frame.lights.end() ? it->second : glm::vec4(0.0f);
    u.lights.push_back({v.x, v.y, v.z, v.w});
  }
  u.view = {frame.view.x, frame.view.y, frame.view.z, frame.view.w};
  u.object = {frame.object.x, frame.object.y, frame.object.z, frame.object.w};
  for (const auto& [name, value] : frame.params) u.param(name) = value;
  u.shadow_matrices.resize(style.lights.size(), {});
  for (size_t i = 0; i < style.lights.size(); ++i)
    if (auto it = frame.shadow_matrices.find(style.lights[i].name); it != frame.shadow_matrices.end())
      std::memcpy(u.shadow_matrices[i].data(), glm::value_ptr(it->second), 64);
  return u;
}

void read_shadow_maps(const StyleRenderer& renderer, const stylc::Style& style, GBufferImages& g) {
  for (const PassPlan& p : renderer.plan().passes) {
    if (p.role != "shadow") continue;
    ShadowMapImage map;
    for (size_t i = 0; i < style.lights.size(); ++i)
      if (style.lights[i].name == p.light) map.light = static_cast<int>(i);
    if (map.light < 0) throw Error("shadow pass '" + p.name + "': the style has no light '" + p.light + "'");
    map.size = static_cast<int>(p.size);
    map.height = renderer.read_output(p.name).pixels;
    g.shadows.push_back(std::move(map));
  }
}

ValidationReport validate(StyleRenderer& renderer, const stylc::CompileResult& c, const FrameUniforms& frame,
                          double tolerance) {
  ValidationReport report;
  report.tolerance = tolerance;
  GBufferImages g = read_gbuffer(renderer.gbuffer());
  read_shadow_maps(renderer, c.style, g);
  const UniformValues u = reference_uniforms(c.style, frame);
  const ReferenceImage ref = evaluate_reference(c, g, u, bounded_reference(&renderer));

  for (size_t i = 0; i < c.module.layers.size(); ++i) {
    const stylc::ir::Layer& layer = c.module.layers[i];
    std::string error;
    auto spirv = stylc::compile_debug_view(c, layer.behavior, error);
    if (!spirv) throw Error("debug view of layer '" + layer.name + "': " + error);
    const FloatImage gpu = renderer.run_with(*spirv, "behavior of layer '" + layer.name + "'");
    // Behaviors are grey: compare the red channel against the reference's scalar.
    std::vector<float> red(gpu.pixels.size() / 4);
    for (size_t p = 0; p < red.size(); ++p) red[p] = gpu.pixels[p * 4];
    ErrorStats stats =
        compare_images(red, {&ref.behaviors[i], &ref.behaviors_low[i], &ref.behaviors_high[i]}, 1, g, tolerance, &ref.drawn);
    report.entries.push_back({"layer '" + layer.name + "' behavior", stats});
  }
  ErrorStats final_stats =
      compare_images(as_vector(renderer.color()), {&ref.color, &ref.color_low, &ref.color_high}, 4, g, tolerance, &ref.drawn);
  report.entries.push_back({"final image", final_stats});
  return report;
}

}  // namespace stylrun

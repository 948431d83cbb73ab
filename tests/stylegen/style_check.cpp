#include "style_check.h"

#include <cmath>
#include <exception>
#include <sstream>

#include "stylrun/validation.h"

namespace stylegen {

StyleChecker::StyleChecker(stylrun::Context& ctx, CheckSettings settings) : ctx_(ctx), settings_(settings) {}

const StyleChecker::LoadedMesh& StyleChecker::mesh(const std::string& name) {
  auto it = meshes_.find(name);
  if (it != meshes_.end()) return it->second;
  LoadedMesh m;
  m.mesh = stylrun::load_mesh(name);
  m.gpu = std::make_unique<stylrun::GpuMesh>(ctx_, m.mesh);
  m.bounds = stylrun::bounding_sphere(m.mesh);
  return meshes_.emplace(name, std::move(m)).first->second;
}

std::optional<Render> StyleChecker::render(const std::string& yaml, const Scene& scene, CheckResult& failure,
                                          const std::string& path) {
  Render r;
  stylc::CompileOptions o;
  o.style_path = path;
  o.style_text = yaml;
  o.target = "spirv";
  o.output_path = "/nonexistent/generated.spv";  // compile() never writes; siblings are named after it
  r.compiled = stylc::compile(o);
  if (!r.compiled.ok) {
    failure.stage = "compile";
    failure.message = r.compiled.diagnostics_text;
    return std::nullopt;
  }
  failure.passes = r.compiled.passes.size();
  try {
    r.plan = std::make_unique<stylrun::StylePlan>(stylrun::plan_from(r.compiled));
    r.renderer = std::make_unique<stylrun::StyleRenderer>(ctx_, *r.plan, VkExtent2D{settings_.size, settings_.size});
    const LoadedMesh& m = mesh(scene.mesh);
    stylrun::ViewSettings view;
    view.orbit.azimuth_deg = scene.azimuth_deg;
    view.orbit.elevation_deg = scene.elevation_deg;
    r.frame = r.renderer->render(*m.gpu, m.bounds, view);
    r.color = r.renderer->color();
  } catch (const std::exception& e) {
    failure.stage = "render";
    failure.message = e.what();
    return std::nullopt;
  }
  return r;
}

CheckResult StyleChecker::check(const std::string& yaml, const Scene& scene, bool compare_reference,
                                const std::string& path) {
  CheckResult result;
  const uint64_t messages_before = ctx_.validation_message_count();
  std::optional<Render> r = render(yaml, scene, result, path);
  if (!r) return result;
  size_t non_finite = 0;
  for (float v : r->color.pixels) non_finite += std::isfinite(v) ? 0 : 1;
  std::optional<stylrun::ValidationReport> report;
  if (compare_reference) {
    try {
      report = stylrun::validate(*r->renderer, r->compiled, r->frame, settings_.tolerance);
    } catch (const std::exception& e) {
      result.stage = "reference";
      result.message = std::string("validation threw: ") + e.what();
      return result;
    }
    result.reference_checked = true;
    result.max_error = report->entries.back().stats.max_abs;
  }
  // Counted after the debug views of validate() ran: they are shaders of the style too.
  const uint64_t messages = ctx_.validation_message_count() - messages_before;
  if (messages != 0) {
    result.stage = "validation layer";
    result.message = std::to_string(messages) + " validation-layer message(s), printed above on stderr";
  } else if (non_finite != 0) {
    result.stage = "non-finite";
    result.message = std::to_string(non_finite) + " non-finite values in the output image";
  } else if (report && !report->passed()) {
    result.stage = "reference";
    result.message = report->text();
  } else {
    result.ok = true;
  }
  return result;
}

std::string describe_failure(uint64_t seed, const Scene& scene, const std::string& yaml, const CheckResult& r) {
  std::ostringstream out;
  out << "generated style, seed " << seed << " (stylegen_run --print " << seed << "), mesh " << scene.mesh
      << ", orbit " << scene.azimuth_deg << "," << scene.elevation_deg << ": failed at " << r.stage << "\n"
      << r.message << "\n--- style ---\n"
      << yaml << "--- end ---\n";
  return out.str();
}

std::vector<bool> unstable_pixels(const Render& r, double tolerance) {
  const stylrun::GBufferImages g = stylrun::read_gbuffer(r.renderer->gbuffer());
  const stylrun::UniformValues u = stylrun::reference_uniforms(r.compiled.style, r.frame);
  // The same bias as stylrun::validate's step rule.
  constexpr double kBias = 1e-4;
  const stylrun::ReferenceImage below = stylrun::evaluate_reference(r.compiled, g, u, {-kBias});
  const stylrun::ReferenceImage above = stylrun::evaluate_reference(r.compiled, g, u, {+kBias});
  std::vector<bool> out(static_cast<size_t>(g.width) * g.height, false);
  for (size_t p = 0; p < out.size(); ++p)
    for (int c = 0; c < 4; ++c)
      if (std::abs(below.color[p * 4 + c] - above.color[p * 4 + c]) > tolerance) out[p] = true;
  return out;
}

}  // namespace stylegen

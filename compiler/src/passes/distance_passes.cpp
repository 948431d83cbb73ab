#include "passes/distance_passes.h"

#include <algorithm>

#include "analysis/requirements.h"
#include "emit/distance_writer.h"
#include "passes/pass_graph.h"
#include "passes/resources.h"

namespace stylc {

namespace {

// Contour, outside, sculpt and an extending layer read the contour flood; sculpt also the
// centre lines. The reach is the widest distance a live node or layer measures.
void partition_distance(const ir::Module& m, const Requirements& style_pass, PassLayout& layout, Diagnostics&) {
  DistanceWork& d = layout.distance;
  const bool contour = style_pass.ops.count(ir::Op::Contour) > 0;
  d.centre = style_pass.ops.count(ir::Op::Sculpt) > 0;
  double widest = m.widest_extend();
  d.contour = contour || d.centre || widest > 0 || style_pass.ops.count(ir::Op::Outside) > 0;
  if (!d.contour) return;
  if (contour)
    if (auto p = m.find_param("contour_width")) widest = std::max(widest, m.param(*p).value);
  d.settings.reach = distance_reach(m.quality, widest, d.centre);
  d.settings.steps = distance_steps(m.quality, d.settings.reach);
  d.settings.stride = m.quality.distance_resolution == Quality::DistanceResolution::Half ? 2 : 1;
}

bool has_distance(const PassLayout& layout) { return layout.distance.contour; }

// The seed passes read coverage and depth.
void distance_requirements(const ir::Module&, PassRequirements& r) {
  r.screen.gbuffer.insert(GBuffer::Normal);
  r.screen.gbuffer.insert(GBuffer::Depth);
}

std::string jump_name(const char* flood, size_t k) { return std::string(flood) + "_jump" + std::to_string(k); }

// One flood: its seed pass (role "contour" or "centre"), then a jump pass per step
// ("contour_jump", "centre_jump"), each reading the image before it.
void plan_flood(const ir::Module& m, const char* flood, std::vector<PassArtifact>& out) {
  const DistanceWork& d = m.passes.distance;
  const bool half = d.settings.stride == 2;
  PassArtifact seed;
  seed.kind = flood;
  seed.name = flood;
  add_image(seed.resources, "g_normal", "gbuffer:normal", gbuffer_format(GBuffer::Normal));
  add_image(seed.resources, "g_depth", "gbuffer:depth", gbuffer_format(GBuffer::Depth));
  if (std::string(flood) == "centre")
    add_image(seed.resources, "stylc_contour_flood", "pass:" + jump_name("contour", d.settings.steps.size() - 1), "rgba32f");
  seed.outputs.push_back({seed.name, "rgba32f"});
  seed.half_resolution = half;
  out.push_back(std::move(seed));
  for (size_t k = 0; k < d.settings.steps.size(); ++k) {
    PassArtifact jump;
    jump.kind = std::string(flood) + "_jump";
    jump.name = jump_name(flood, k);
    jump.index = static_cast<int>(k);
    add_image(jump.resources, "stylc_flood", "pass:" + (k ? jump_name(flood, k - 1) : std::string(flood)), "rgba32f");
    // At half resolution the full height says how rows pair (lib/screen_rows.glsl).
    if (half) add_image(jump.resources, "g_normal", "gbuffer:normal", gbuffer_format(GBuffer::Normal));
    jump.outputs.push_back({jump.name, "rgba32f"});
    jump.half_resolution = half;
    out.push_back(std::move(jump));
  }
}

void plan_distance(const ir::Module& m, std::vector<PassArtifact>& out) {
  plan_flood(m, "contour", out);
  if (m.passes.distance.centre) plan_flood(m, "centre", out);
}

// The style pass reads g_contour (and g_centre) through the inputs the writer declares for
// kNeedDistance and extending layers.
std::vector<ScreenImage> distance_style_images(const ir::Module& m) {
  const DistanceWork& d = m.passes.distance;
  std::vector<ScreenImage> out{{"g_contour", "pass:" + jump_name("contour", d.settings.steps.size() - 1), "rgba32f"}};
  if (d.centre) out.push_back({"g_centre", "pass:" + jump_name("centre", d.settings.steps.size() - 1), "rgba32f"});
  return out;
}

std::string write_distance_pass(const PassArtifact& pass, const ir::Module& m, const std::string& source_name,
                                const TemplateLibrary& templates) {
  return write_distance_glsl(DistanceInput{m, pass, source_name, templates});
}

bool reads_distance(const Requirements& r) { return (r.needs & ir::kNeedDistance) != 0; }

}  // namespace

ScreenPassKind distance_pass_kind() {
  return {"distance",
          {"contour", "contour_jump", "centre", "centre_jump"},
          partition_distance,
          has_distance,
          distance_requirements,
          plan_distance,
          distance_style_images,
          write_distance_pass,
          reads_distance,
          "measures distances to the contours, which the distance passes compute over a G-buffer: as a forward "
          "material it needs a G-buffer prepass",
          "runtime/reference/distance_twin.cpp",
          "tests/independent/distance_reference.h"};
}

}  // namespace stylc

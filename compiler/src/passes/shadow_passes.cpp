#include "passes/shadow_passes.h"

namespace stylc {

std::string shadow_pass_name(int light) { return "shadow" + std::to_string(light); }

void plan_shadow_passes(const ir::Module& m, const Requirements& all, std::vector<PassArtifact>& out) {
  for (int li : all.shadows) {
    PassArtifact p;
    p.kind = "shadow";
    p.name = shadow_pass_name(li);
    p.mesh = true;
    p.size = m.quality.shadow_resolution;
    p.light = li;
    p.varyings = {VaryingId::ModelPosition};
    p.resources = plan_resources(m, all, Requirements{}, false);
    p.outputs.push_back({p.name, "r32f"});
    out.push_back(std::move(p));
  }
}

std::vector<ScreenImage> shadow_images(const Requirements& pass) {
  std::vector<ScreenImage> out;
  for (int li : pass.shadows) out.push_back({"g_" + shadow_pass_name(li), "pass:" + shadow_pass_name(li), "r32f"});
  return out;
}

}  // namespace stylc

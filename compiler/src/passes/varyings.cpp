#include "passes/varyings.h"

#include <algorithm>

namespace stylc {

namespace {

const Varying kVaryings[] = {
    {"stylc_normal", 0, "vec3", "view-space normal (mat3(view * model) * normal for a rigid model-view)"},
    {"stylc_tangent", 1, "vec4", "view-space tangent (xyz) and the bitangent's sign (w)"},
    {"stylc_model_position", 2, "vec3", "model-space position"},
    {"stylc_view_position", 3, "vec3", "view-space position"},
    {"stylc_mean_curvature", 4, "float", "the mesh's per-vertex mean curvature, 1 / model units (docs/forward.md)"},
};

void add(std::vector<VaryingId>& out, VaryingId id) {
  if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
}

}  // namespace

const Varying& varying(VaryingId id) { return kVaryings[static_cast<int>(id)]; }

std::vector<VaryingId> material_varyings(const Requirements& style) {
  std::vector<VaryingId> out;
  if (style.needs & ir::kNeedNormal) add(out, VaryingId::Normal);
  if (style.needs & ir::kNeedPosition) add(out, VaryingId::ModelPosition);
  if (style.view_vector || (style.needs & ir::kNeedDepth)) add(out, VaryingId::ViewPosition);
  if (style.gbuffer.count(GBuffer::MeanCurvature)) add(out, VaryingId::MeanCurvature);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<VaryingId> surface_varyings(const std::vector<GBuffer>& channels) {
  std::vector<VaryingId> out;
  for (GBuffer g : channels) {
    switch (g) {
      case GBuffer::Normal: add(out, VaryingId::Normal); break;
      case GBuffer::Tangent: add(out, VaryingId::Tangent); break;
      case GBuffer::Position: add(out, VaryingId::ModelPosition); break;
      case GBuffer::Depth:
      case GBuffer::BackDepth: add(out, VaryingId::ViewPosition); break;
      case GBuffer::MeanCurvature: add(out, VaryingId::MeanCurvature); break;
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string varying_declarations(const std::vector<VaryingId>& ids) {
  std::string out;
  for (VaryingId id : ids) {
    const Varying& v = varying(id);
    out += "layout(location = " + std::to_string(v.location) + ") in " + v.type + " " + v.name + ";  // " + v.meaning + "\n";
  }
  return out;
}

}  // namespace stylc

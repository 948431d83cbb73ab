#include "manifest/manifest_writer.h"

#include <nlohmann/json.hpp>

#include "passes/pass_graph.h"
#include "stylc/shadow.h"
#include "stylc/spirv.h"

namespace stylc {
namespace {

using json = nlohmann::ordered_json;

const char* atlas_texel_format(Quality::AtlasFormat f) {
  switch (f) {
    case Quality::AtlasFormat::Unorm8: return "rgba8_unorm";
    case Quality::AtlasFormat::Unorm16: return "rgba16_unorm";
    case Quality::AtlasFormat::Float32: return "rgba32f";
  }
  return "?";
}

json uniforms(const ManifestInput& in) {
  if (!in.resources.uniforms) return nullptr;
  const UniformBlock& u = *in.resources.uniforms;
  json members = json::array();
  for (size_t i = 0; i < u.layout.members.size(); ++i) {
    const BlockMember& m = u.layout.members[i];
    const UniformSemantic& s = u.semantics[i];
    json j{{"name", m.name}, {"type", glsl_type_name(m.type)}, {"offset", m.offset}, {"size", m.size}};
    // Every member but a param is a vec4 with a vec4 default.
    const json vec4_default = {s.default_value[0], s.default_value[1], s.default_value[2], s.default_value[3]};
    switch (s.kind) {
      case UniformSemantic::Kind::Light: {
        const Light& l = in.module.lights[s.light];
        j["semantic"] = "light";
        j["light"] = l.name;
        j["world_direction"] = {l.direction[0], l.direction[1], l.direction[2]};
        j["intensity"] = l.intensity;
        j["default"] = vec4_default;
        break;
      }
      case UniformSemantic::Kind::View: j["semantic"] = "view"; j["default"] = vec4_default; break;
      case UniformSemantic::Kind::Viewport: j["semantic"] = "viewport"; j["default"] = vec4_default; break;
      case UniformSemantic::Kind::Object: j["semantic"] = "object"; j["default"] = vec4_default; break;
      case UniformSemantic::Kind::ShadowMatrix: {
        // Its value for the unit bounding sphere at the origin; an engine fills it per frame.
        const Light& l = in.module.lights[s.light];
        j["semantic"] = "shadow_matrix";
        j["light"] = l.name;
        j["default"] = shadow_matrix(l.direction, {0, 0, 0}, 1);
        break;
      }
      case UniformSemantic::Kind::Param:
        j["semantic"] = "param";
        j["param"] = s.param;
        j["default"] = s.default_value[0];
        break;
    }
    members.push_back(j);
  }
  return json{{"block", u.name}, {"set", u.set}, {"binding", u.binding}, {"size", u.layout.size}, {"members", members}};
}

json atlas(const ManifestInput& in) {
  if (!in.atlas) return nullptr;
  json rows = json::array();
  for (const AtlasRow& r : in.atlas->rows) {
    rows.push_back({{"map", in.module.maps[r.map].name},
                    {"row", r.row},
                    {"resolution", r.resolution},
                    {"kind", r.kind == MapKind::Color ? "color" : "value"},
                    {"filter", r.filter == MapFilter::Nearest ? "nearest" : "linear"}});
  }
  int binding = -1;
  for (const Binding& b : in.resources.bindings)
    if (b.resource == "atlas") binding = b.binding;
  return json{{"file", in.atlas_file},
              {"width", in.atlas->width},
              {"height", in.atlas->height},
              {"format", atlas_format_name(in.atlas->format)},
              {"texel_format", atlas_texel_format(in.atlas->format)},
              {"set", 0},
              {"binding", binding},
              {"rows", rows}};
}

json binding_json(const Binding& b, const ManifestInput& in) {
  json j = json::object();
  for (const auto& [key, number] : in.target.slot(b)) j[key] = number;
  j["type"] = b.type == Binding::Type::UniformBuffer ? "uniform_buffer" : "combined_image_sampler";
  j["name"] = b.glsl_name;
  j["resource"] = b.resource;
  if (!b.format.empty()) j["format"] = b.format;
  if (b.resource == "atlas" && in.atlas) j["format"] = atlas_texel_format(in.atlas->format);
  return j;
}

}  // namespace

std::string write_manifest(const ManifestInput& in) {
  json gbuffer = json::array();
  for (GBuffer g : in.requirements.gbuffer) gbuffer.push_back(gbuffer_name(g));
  json bindings = json::array();
  json passes = json::array();
  for (const PassArtifact& p : in.passes) {
    json inputs = json::array();
    for (const Binding& b : p.resources.bindings) {
      json j = binding_json(b, in);
      j["pass"] = p.name;
      bindings.push_back(j);
      inputs.push_back({{"resource", b.resource}, {"binding", b.binding}});
    }
    json outputs = json::array();
    for (size_t i = 0; i < p.outputs.size(); ++i) {
      json o{{"name", p.outputs[i].name}, {"location", i}, {"format", p.outputs[i].format}};
      if (is_style_pass(p)) o["alpha"] = "straight";
      outputs.push_back(o);
    }
    json pass = {{"name", p.name},
                      {"kind", p.mesh ? "mesh" : "fullscreen"},
                      {"role", p.kind},
                      {"resolution", p.size > 0 ? "fixed" : p.half_resolution ? "half" : "full"},
                      {"shader", p.shader_file},
                      {"language", std::string(in.target.name())},
                      {"stage", "fragment"},
                      {"entry_point", std::string(in.target.entry_point())},
                      {"inputs", inputs},
                      {"outputs", outputs},
                      {"spirv_instructions", spirv_instruction_count(p.spirv)}};
    if (!in.profile.empty()) pass["profile"] = in.profile;
    if (p.size > 0) {
      pass["size"] = {p.size, p.size};
      pass["light"] = in.module.lights[p.light].name;
    }
    if (p.mesh) {
      // How the engine rasterizes it: the material and the front-face prepass keep the nearest
      // front face; the back-face prepass the farthest back face.
      pass["raster"] = {{"cull", p.back_faces ? "front" : "back"},
                        {"depth_test", p.back_faces ? "greater" : "less"},
                        {"depth_clear", p.back_faces ? 0.0 : 1.0}};
      json varyings = json::array();
      for (VaryingId id : p.varyings) {
        const Varying& v = varying(id);
        json j{{"name", v.name}, {"location", v.location}, {"type", v.type}, {"meaning", v.meaning}};
        for (const auto& [key, value] : in.target.varying_slot(v.location)) j[key] = value;
        varyings.push_back(j);
      }
      pass["varyings"] = varyings;
    }
    passes.push_back(pass);
  }
  json lights = json::array();
  for (int li : in.requirements.lights) {
    const Light& l = in.module.lights[li];
    lights.push_back({{"name", l.name},
                      {"world_direction", {l.direction[0], l.direction[1], l.direction[2]}},
                      {"intensity", l.intensity}});
  }
  json out{{"stylc", 1},
           {"generator", std::string("stylc ") + STYLC_VERSION},
           {"style",
            {{"name", in.module.name},
             {"description", in.module.description},
             {"source", in.source},
             {"file", in.source_file},
             {"quality_settings", in.quality_settings}}},
           {"mode", shading_mode_name(in.mode)},
           {"gbuffer", gbuffer},
           {"lights", lights},
           {"passes", passes},
           {"uniforms", uniforms(in)},
           {"atlas", atlas(in)},
           {"bindings", bindings}};
  // A layer drawn beyond the silhouette: how far, so an engine grows its scissor or bounds by it.
  if (const double w = in.module.widest_extend(); w > 0) out["extend"] = w;
  // The surface's scale: the engine smooths the mesh's normals (and its mean curvature) at it.
  if (in.module.quality.surface_scale > 0) out["surface_scale"] = in.module.quality.surface_scale;
  return out.dump(2) + "\n";
}

}  // namespace stylc

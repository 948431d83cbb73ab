#include "emit/glsl_writer.h"

#include <charconv>

#include "diag/utf8.h"
#include "stylc/diagnostics.h"
#include "stylc/noise.h"
#include "mutants/mutants.h"
#include "passes/shadow_passes.h"
#include "stylc/shadow.h"

namespace stylc {

std::string acos_snippet(const Quality& q) {
  // exact: the degree-7 fit, within float32 rounding of acos on every driver (the built-in acos
  // has no tight precision bound in Vulkan, and a LIC amplifies its error along a streamline).
  switch (q.acos) {
    case Quality::Acos::Approx: return "acos_approx" + std::to_string(q.acos_degree);
    case Quality::Acos::Builtin: return "acos_builtin";
    case Quality::Acos::Exact: break;
  }
  return "acos_approx7";
}

std::map<std::string, std::string> snippet_choices(const Quality& q) {
  return {{"acos", acos_snippet(q)},
          {"curvature_map", q.curvature_mapping == Quality::CurvatureMapping::Rational ? "curvature_map_rational"
                                                                                       : "curvature_map_exact"},
          {"curvature_stencil", q.curvature_stencil == Quality::CurvatureStencil::Box ? "curvature_box" : "curvature_cross"}};
}

std::map<std::string, std::string> snippet_values(const Quality& q) {
  return {{"width", std::to_string(q.curvature_width)}};
}

std::string comment_text(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '\\') c = '?';
  // A file name is bytes: one that is not UTF-8 would make the shader text no text at all.
  for (size_t at = 0, bad; (bad = first_invalid_utf8(std::string_view(out).substr(at))) != std::string::npos;) {
    out[at + bad] = '?';
    at += bad + 1;
  }
  return out;
}

std::string glsl_float(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
  std::string s(buf, p);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string sampler_declarations(const ResourcePlan& resources) {
  std::string out;
  for (const Binding& b : resources.bindings)
    out += "layout(set = " + std::to_string(b.set) + ", binding = " + std::to_string(b.binding) +
           ") uniform sampler2D " + b.glsl_name + ";\n";
  return out;
}

std::string uniform_block_declaration(const ResourcePlan& resources, const ir::Module& module) {
  std::string out;
  if (const auto& u = resources.uniforms) {
    out += "layout(std140, set = " + std::to_string(u->set) + ", binding = " + std::to_string(u->binding) + ") uniform " +
           u->name + " {\n";
    for (size_t i = 0; i < u->layout.members.size(); ++i) {
      const BlockMember& m = u->layout.members[i];
      const UniformSemantic& s = u->semantics[i];
      std::string line = std::string("  ") + glsl_type_name(m.type) + " " + m.name + ";";
      line.append(line.size() < 28 ? 28 - line.size() : 1, ' ');
      line += "// offset " + std::to_string(m.offset) + ": ";
      switch (s.kind) {
        case UniformSemantic::Kind::Light:
          line += "toward light '" + comment_text(module.lights[s.light].name) + "', view space (xyz); intensity (w)";
          break;
        case UniformSemantic::Kind::View: line += "tan(fov/2) * (aspect, 1); orthographic flag"; break;
        case UniformSemantic::Kind::Viewport: line += "the image's width and height in pixels (xy)"; break;
        case UniformSemantic::Kind::Object: line += "bounding sphere: model-space centre (xyz), 1 / radius (w)"; break;
        case UniformSemantic::Kind::Param: line += "params." + s.param; break;
        case UniformSemantic::Kind::ShadowMatrix:
          line += "model space to the clip space of light '" + comment_text(module.lights[s.light].name) + "' (its shadow map)";
          break;
      }
      out += line + "\n";
    }
    out += "} u;\n";
  }
  return out;
}

namespace {

using ir::NodeId;
using ir::Op;

class Writer {
 public:
  Writer(const GlslInput& in, Diagnostics& diags) : in_(in), diags_(diags), emitted_(in.module.nodes.size(), false) {
    for (size_t r = 0; in.atlas && r < in.atlas->rows.size(); ++r) {
      if (atlas_row_.size() <= static_cast<size_t>(in.atlas->rows[r].map)) atlas_row_.resize(in.atlas->rows[r].map + 1, -1);
      atlas_row_[in.atlas->rows[r].map] = static_cast<int>(r);
    }
    opaque_base_ = first_layer_is_opaque();
  }

  std::string write() {
    if (in_.prepass) return write_prepass();
    if (in_.forward) return write_material();
    // Inputs and layers first: they decide which library functions the shader needs.
    const std::string input_block = inputs("out_color = vec4(0.0);");
    std::string layers;
    if (in_.debug_node) {
      layers = "\n  // debug view of %" + std::to_string(*in_.debug_node) + "\n";
      emit_needed(*in_.debug_node, layers);
      layers += "  " + tpl("debug_view", {{"a", operand(*in_.debug_node)}}) + "\n";
      // Keep every declared resource statically used, so the interface matches the style's.
      functions_.insert("composite");
    } else {
      for (size_t i = 0; i < in_.module.layers.size(); ++i) layers += layer(in_.module.layers[i], i);
    }
    const std::string out = output();  // before the functions: it may need the compositing ones
    std::string gbuffer;
    for (GBuffer g : in_.requirements.gbuffer) gbuffer += std::string(gbuffer.empty() ? "" : ", ") + gbuffer_name(g);
    return render(in_.templates.file("fragment.glsl"),
                  {{"version", STYLC_VERSION},
                   {"source", comment_text(in_.source_name)},
                   {"style", comment_text(in_.module.name)},
                   {"gbuffer", gbuffer},
                   {"declarations", declarations()},
                   {"functions", in_.templates.functions(functions_, snippet_choices(in_.module.quality), snippet_values(in_.module.quality))},
                   {"inputs", input_block},
                   {"layers", layers},
                   {"output", out}});
  }

 private:
  std::string tpl(const std::string& name, const std::map<std::string, std::string>& values) {
    return render(in_.templates.node(name), values);
  }

  std::string declarations() const {
    std::string out = uniform_block_declaration(in_.resources, in_.module);
    for (const Binding& b : in_.resources.bindings) {
      if (b.type != Binding::Type::CombinedImageSampler) continue;
      out += "layout(set = " + std::to_string(b.set) + ", binding = " + std::to_string(b.binding) + ") uniform sampler2D " +
             b.glsl_name + ";\n";
    }
    return out;
  }

  bool binds(const std::string& resource) const {
    for (const Binding& b : in_.resources.bindings)
      if (b.resource == resource) return true;
    return false;
  }

  bool derivative_curvature() const {
    return in_.requirements.ops.count(ir::Op::Curvature) &&
           in_.module.quality.curvature_estimator == Quality::CurvatureEstimator::Derivatives;
  }

  std::string curvature_dn(const std::string& n) {
    functions_.insert("curvature_quad");
    return tpl("input_curvature_dn", {{"n", n}});
  }

  // The forward material: stylc_shade() over a StylcSurface main() fills from the varyings.
  std::string write_material() {
    const std::string input_block = forward_inputs();  // first: it decides the noise footprint
    std::string layers;
    for (size_t i = 0; i < in_.module.layers.size(); ++i) layers += layer(in_.module.layers[i], i);
    const std::string out = output();
    std::string images;
    auto reads = [&](VaryingId id) { return std::find(in_.varyings.begin(), in_.varyings.end(), id) != in_.varyings.end(); };
    const std::string varyings = varying_declarations(in_.varyings);
    std::string surface;
    for (VaryingId id : {VaryingId::Normal, VaryingId::ViewPosition, VaryingId::ModelPosition, VaryingId::MeanCurvature})
      surface += std::string(surface.empty() ? "" : ", ") +
                 (reads(id) ? varying(id).name : id == VaryingId::MeanCurvature ? "0.0" : "vec3(0.0)");
    for (const Binding& b : in_.resources.bindings)
      if (b.resource.rfind("gbuffer:", 0) == 0 || b.resource.rfind("pass:", 0) == 0)
        images += std::string(images.empty() ? ", and sampling " : ", ") + b.resource;
    return render(in_.templates.file("material.glsl"),
                  {{"version", STYLC_VERSION},
                   {"source", comment_text(in_.source_name)},
                   {"style", comment_text(in_.module.name)},
                   {"images", images},
                   {"declarations", declarations()},
                   {"varyings", varyings},
                   {"functions", in_.templates.functions(functions_, snippet_choices(in_.module.quality), snippet_values(in_.module.quality))},
                   {"inputs", input_block},
                   {"layers", layers},
                   {"surface", surface},
                   {"output", out}});
  }

  // The material's own fragment's values, from the StylcSurface; images only for what lies at
  // other pixels (curvature's stencil) or behind (thickness).
  std::string forward_inputs() {
    const auto& g = in_.requirements.gbuffer;
    const uint32_t needs = in_.requirements.needs;
    std::vector<std::string> lines;
    footprint_ = needs_footprint();
    const DistanceWork& distance = in_.module.passes.distance;
    if (distance.contour) lines.push_back(tpl("forward_size", {}));
    else if (binds("gbuffer:normal")) lines.push_back(tpl("input_size", {}));
    if (distance.contour) {
      const std::map<std::string, std::string> values{{"contour_read", flood_read("g_contour")},
                                                      {"centre_read", flood_read("g_centre")},
                                                      {"reach", glsl_float(distance.settings.reach)}};
      lines.push_back(tpl("input_contour", values));
      if (distance.centre) lines.push_back(tpl("input_centre", values));
      functions_.insert("contour");
      if (distance.settings.stride == 2) functions_.insert("flood_seed");
    }
    if (needs & ir::kNeedNormal) {
      lines.push_back(tpl("forward_n", {}));
      functions_.insert("safe_normalize");
    }
    if (derivative_curvature()) lines.push_back(curvature_dn("n"));
    if (g.count(GBuffer::Depth)) lines.push_back(tpl("forward_depth", {}));
    if (g.count(GBuffer::BackDepth)) lines.push_back(tpl("input_back_depth", {}));
    if (g.count(GBuffer::Position)) lines.push_back(tpl("forward_position", {}));
    if (g.count(GBuffer::MeanCurvature)) lines.push_back(tpl("forward_mean_curvature", {}));
    if (g.count(GBuffer::Position) && object_space()) lines.push_back(tpl("input_noise_p", {}));
    if (screen_space()) {
      lines.push_back(tpl("input_noise_view_height", {}));
      functions_.insert("noise_zoom");
    }
    if (footprint_) {
      lines.push_back(tpl("forward_footprint", {}));
      functions_.insert("noise_footprint_quad");
    }
    if (in_.requirements.view_vector) {
      lines.push_back(tpl("forward_v", {}));
      functions_.insert("safe_normalize");
    }
    std::string out;
    for (const auto& l : lines) out += "  " + l + "\n";
    return out;
  }

  // The pre-pass of the LIC passes: each channel's scalar, four to an attachment, channel 0 of
  // each the surface key (pass_layout.h). Uncovered pixels write 0 with a NaN key, and no value
  // is NaN (every node is NaN-free): the LIC filters test the key before they use a value, so
  // they never spread a NaN along a streak.
  std::string write_prepass() {
    const PassLayout& layout = in_.module.passes;
    std::string clear, outputs, body, names;
    for (int a = 0; a < layout.attachments(); ++a) {
      clear += "stylc_pre_" + std::to_string(a) + " = vec4(uintBitsToFloat(0x7fc00000u), 0.0, 0.0, 0.0); ";
      outputs += "layout(location = " + std::to_string(a) + ") out vec4 stylc_pre_" + std::to_string(a) + ";\n";
    }
    const std::string input_block = inputs(clear);
    std::vector<std::string> values;
    for (const PrepassChannel& c : layout.channels) {
      if (c.kind == PrepassChannel::Kind::Surface) {
        values.push_back("depth");  // covered here: the input block returned where not
        names += std::string(names.empty() ? "" : ", ") + "the surface key";
      } else if (c.kind == PrepassChannel::Kind::Noise) {
        values.push_back(noise(in_.module.noises[c.noise]));
        names += std::string(names.empty() ? "" : ", ") + "noise '" + comment_text(in_.module.noises[c.noise].name) + "'";
      } else {
        emit_needed(c.node, body);
        values.push_back(operand(c.node));
        names += std::string(names.empty() ? "" : ", ") + "%" + std::to_string(c.node);
      }
    }
    for (int a = 0; a < layout.attachments(); ++a) {
      std::string v[4] = {"0.0", "0.0", "0.0", "0.0"};
      for (int ch = 0; ch < 4 && a * 4 + ch < static_cast<int>(values.size()); ++ch) v[ch] = values[a * 4 + ch];
      body += "  stylc_pre_" + std::to_string(a) + " = vec4(" + v[0] + ", " + v[1] + ", " + v[2] + ", " + v[3] + ");\n";
    }
    return render(in_.templates.file("prepass.glsl"),
                  {{"version", STYLC_VERSION},
                   {"source", comment_text(in_.source_name)},
                   {"style", comment_text(in_.module.name)},
                   {"channels", names},
                   {"declarations", declarations()},
                   {"outputs", outputs},
                   {"functions", in_.templates.functions(functions_, snippet_choices(in_.module.quality), snippet_values(in_.module.quality))},
                   {"inputs", input_block},
                   {"body", body}});
  }

  std::string inputs(const std::string& clear) {
    const auto& g = in_.requirements.gbuffer;
    const uint32_t needs = in_.requirements.needs;
    const bool needs_n = needs & ir::kNeedNormal;
    std::vector<std::string> lines;
    footprint_ = needs_footprint();
    const bool distance = !in_.prepass && in_.module.passes.distance.contour;
    if (in_.requirements.view_vector || (needs & ir::kNeedNeighbours) || footprint_ || distance) lines.push_back("input_size");
    if (distance) lines.push_back("input_contour");
    if (distance && in_.module.passes.distance.centre) lines.push_back("input_centre");
    lines.push_back("input_normal");
    if (distance && extends()) lines.push_back("input_extend");
    if (derivative_curvature()) lines.push_back("input_curvature_dn");
    lines.push_back("input_coverage");
    if (needs_n) lines.push_back("input_n");
    if (g.count(GBuffer::Depth)) lines.push_back("input_depth");
    if (g.count(GBuffer::BackDepth)) lines.push_back("input_back_depth");
    if (g.count(GBuffer::Position)) lines.push_back("input_position");
    if (g.count(GBuffer::MeanCurvature)) lines.push_back("input_mean_curvature");
    if (g.count(GBuffer::Position) && object_space()) lines.push_back("input_noise_p");
    if (screen_space()) {
      lines.push_back("input_noise_view_height");
      functions_.insert("noise_zoom");
    }
    if (footprint_) {
      lines.push_back("input_footprint");
      functions_.insert("noise_footprint");
    }
    if (in_.requirements.view_vector) {
      lines.push_back("input_v");
      functions_.insert("view_vector");
    }
    if (needs_n) functions_.insert("safe_normalize");
    if (distance) functions_.insert("contour");
    if (distance && in_.module.passes.distance.settings.stride == 2) functions_.insert("flood_seed");
    const std::map<std::string, std::string> values{{"clear", clear},
                                                    {"contour_read", flood_read("g_contour")},
                                                    {"centre_read", flood_read("g_centre")},
                                                    {"reach", glsl_float(in_.module.passes.distance.settings.reach)},
                                                    {"extend", glsl_float(in_.module.widest_extend())}};
    std::string out;
    for (const auto& l : lines)
      out += "  " + (l == "input_curvature_dn" ? curvature_dn("stylc_safe_normalize(normal_px.xyz, vec3(0.0, 0.0, 1.0))")
                                                : tpl(l, values)) + "\n";
    return out;
  }

  std::string operand(NodeId id) const {
    const ir::Node& n = in_.module.nodes[id];
    return n.op == Op::Const ? glsl_float(n.value) : "p" + std::to_string(id);
  }

  std::string map_lookup(const char* kind, int map, const std::string& arg) {
    const int row = atlas_row_.at(map);
    const AtlasRow& r = in_.atlas->rows[row];
    const bool nearest = r.filter == MapFilter::Nearest;
    functions_.insert(nearest ? "map_nearest" : "map_linear");
    return tpl(std::string(kind) + (nearest ? "_nearest" : "_linear"),
               {{"row", std::to_string(row)}, {"res", std::to_string(r.resolution)}, {"a", arg}});
  }

  // quality.noise_subpixel: drop, and a gradient noise of several octaves in this pass.
  bool needs_footprint() const {
    if (in_.module.quality.noise_subpixel != Quality::NoiseSubpixel::Drop) return false;
    for (int i : in_.requirements.noises) {
      if (in_.module.noises[i].space == Noise::Space::Screen) continue;  // its octaves follow the pixel already
      const NoiseParams p = noise_params(in_.module.noises[i], in_.module.quality);
      if (p.type == NoiseParams::Type::Gradient && p.octaves > 1) return true;
    }
    return false;
  }

  // Parameters go in as literals: they are constants of the style, and the CPU reference
  // evaluates exactly these float values (noise_params()).
  std::string noise(const Noise& nz) {
    const NoiseParams p = noise_params(nz, in_.module.quality);
    const std::string seed = std::to_string(static_cast<uint32_t>(p.seed) + (mutant("emit-noise-seed") ? 1u : 0u)) + "u";
    // In object space the position and the footprint are both scaled by 1 / radius.
    const bool object = nz.space == Noise::Space::Object;
    const std::string position = object ? "noise_p" : "position";
    if (nz.space == Noise::Space::Screen) {
      return tpl("noise_zoom", {{"frequency", glsl_float(p.frequency)}, {"octaves", std::to_string(p.octaves)},
                                {"gain", glsl_float(p.gain)}, {"amplitude", glsl_float(p.amplitude)}, {"seed", seed}});
    }
    if (p.type == NoiseParams::Type::Cellular) {
      functions_.insert("noise_cellular");
      return tpl("noise_cellular", {{"p", position}, {"frequency", glsl_float(p.frequency)}, {"regularity", glsl_float(p.regularity)},
                                    {"amplitude", glsl_float(p.amplitude)}, {"seed", seed}});
    }
    functions_.insert("noise_gradient");
    return tpl("noise_gradient", {{"p", position}, {"frequency", glsl_float(p.frequency)}, {"octaves", std::to_string(p.octaves)},
                                  {"lacunarity", glsl_float(p.lacunarity)}, {"gain", glsl_float(p.gain)},
                                  {"amplitude", glsl_float(p.amplitude)}, {"seed", seed},
                                  {"footprint", footprint_ && p.octaves > 1 ? (object ? "footprint * u.object.w" : "footprint") : "0.0"}});
  }

  // Object and screen space both read the position over the bounding sphere (noise_p).
  bool object_space() const {
    for (int i : in_.requirements.noises)
      if (in_.module.noises[i].space != Noise::Space::Model) return true;
    return false;
  }

  bool screen_space() const {
    for (int i : in_.requirements.noises)
      if (in_.module.noises[i].space == Noise::Space::Screen) return true;
    return false;
  }

  // A base parametrization is its table row's snippet, with its light's uniform if it takes one.
  std::string parametrization(const ir::Node& n) {
    const ir::OpInfo& info = ir::op_info(n.op);
    if (n.op == Op::Curvature && derivative_curvature()) {
      // The image height: the G-buffer's in a deferred pass, a uniform in a forward material.
      return tpl("curvature_derivatives", {{"height", in_.forward ? "u.viewport.y" : "float(size.y)"}});
    }
    if (n.op == Op::Curvature && in_.module.quality.curvature_estimator == Quality::CurvatureEstimator::Mesh) {
      functions_.insert("curvature_mesh");
      return tpl("curvature_mesh", {});
    }
    functions_.insert(info.snippet);
    std::map<std::string, std::string> values{{"value", glsl_float(n.value)},
                                              {"reach", glsl_float(in_.module.passes.distance.settings.reach)}};
    if (info.ref == ir::RefKind::Light) values["light"] = in_.resources.light_uniform[n.ref];
    if (n.op == Op::Shadow) {
      values["matrix"] = in_.resources.shadow_uniform[n.ref];
      values["map"] = "g_" + shadow_pass_name(n.ref);
      values["radius"] = std::to_string(shadow_filter_radius(in_.module.quality.shadow_filter));
      values["bias"] = glsl_float(in_.module.quality.shadow_bias);
    }
    return tpl(info.snippet, values);
  }

  std::string expression(NodeId id) {
    const ir::Node& n = in_.module.nodes[id];
    auto a = [&](size_t i) { return operand(n.args[i]); };
    if (ir::op_info(n.op).parametrization) return parametrization(n);
    switch (n.op) {
      case Op::Const: return glsl_float(n.value);
      case Op::Noise: return noise(in_.module.noises[n.ref]);
      case Op::Multiply: {
        std::string s;
        for (size_t i = 0; i < n.args.size(); ++i) s += (i ? " * " : "") + a(i);
        return s;
      }
      case Op::Screen: {
        std::string s = "1.0 - ";
        for (size_t i = 0; i < n.args.size(); ++i) s += (i ? " * " : "") + std::string("(1.0 - ") + a(i) + ")";
        return s;
      }
      case Op::Invert: return tpl(ir::op_info(n.op).snippet, {{"a", a(0)}});
      case Op::Map: return map_lookup("map", n.ref, a(0));
      case Op::Lic: {
        const std::string image = "g_lic" + std::to_string(in_.module.passes.lic_index(id));
        if (in_.module.quality.lic_resolution == Quality::LicResolution::Full) return tpl("lic_read", {{"image", image}});
        functions_.insert("lic_upsample");
        // The full image's height (rows pair from the top: lib/half_rows.glsl).
        return tpl("lic_read_half", {{"image", image}, {"height", in_.forward ? "int(u.viewport.y)" : "textureSize(g_normal, 0).y"}});
      }
      case Op::Offset:
        functions_.insert(ir::op_info(n.op).snippet);
        return tpl(ir::op_info(n.op).snippet, {{"a", a(0)}, {"b", a(1)}, {"value", glsl_float(n.value)}});
      default: break;  // the base parametrizations are handled above, from the table
    }
    // An operation that is neither a parametrization nor listed above: a stylc bug, reported
    // by compile() as an internal error rather than written as a wrong shader.
    throw std::logic_error(std::string("the GLSL writer has no code for operation '") + ir::op_name(n.op) + "'");
  }

  // Emits the nodes a layer needs that no earlier layer emitted, operands first.
  void emit_needed(NodeId root, std::string& out) {
    std::vector<bool> needed(root + 1, false);
    needed[root] = true;
    for (NodeId i = root + 1; i-- > 0;)
      if (needed[i] && !emitted_[i])
        for (NodeId a : in_.module.nodes[i].args) needed[a] = true;
    for (NodeId i = 0; i <= root; ++i) {
      if (!needed[i] || emitted_[i]) continue;
      emitted_[i] = true;
      const ir::Node& n = in_.module.nodes[i];
      if (n.op == Op::Const) continue;  // constants are written inline
      out += "  float p" + std::to_string(i) + " = " + expression(i) + ";\n";
    }
  }

  // The first layer hides everything below it: opacity 1 and a colour every texel of whose map
  // is opaque (after quantization), or grey. Dead-code elimination has dropped every layer under
  // an opaque one, so only the first can be.
  bool first_layer_is_opaque() const {
    if (in_.module.layers.empty() || in_.debug_node || extends()) return false;
    const ir::Layer& l = in_.module.layers[0];
    if (l.opacity != 1) return false;
    if (l.color_map < 0) return true;
    for (const Color& c : in_.atlas->texels(atlas_row_.at(l.color_map)))
      if (c[3] != 1) return false;
    return true;
  }

  // A flood's seed for pixel px: its texel, or at half resolution the nearest of the 3x3 around px / 2.
  std::string flood_read(const std::string& image) const {
    if (in_.module.passes.distance.settings.stride == 1) return "texelFetch(" + image + ", px, 0)";
    return "stylc_flood_seed_half(" + image + ", px, size.y)";
  }

  // A layer drawn beyond the silhouette (deferred only: forward refuses extend).
  bool extends() const { return !in_.forward && in_.module.widest_extend() > 0; }

  // A layer's opacity; with an extending layer in the style, 0 where the layer is not drawn:
  // beyond its own extend, or anywhere off the object for a layer without one.
  std::string opacity(const ir::Layer& l) const {
    const std::string o = glsl_float(l.opacity);
    if (!extends()) return o;
    return l.extend > 0 ? "(outside_d <= " + glsl_float(l.extend) + " ? " + o + " : 0.0)" : "(outside_d == 0.0 ? " + o + " : 0.0)";
  }

  // stylc_output() writes the stack even when no layer can show (all disabled or at opacity 0):
  // the image is then transparent.
  std::string output() {
    if (opaque_base_) return tpl("output_opaque", {});
    functions_.insert("composite");
    return tpl("output", {});
  }

  std::string layer(const ir::Layer& l, size_t index) {
    std::string out = "\n  // layer '" + comment_text(l.name) + "' (" + comment_text(in_.source_name) + ":" +
                      std::to_string(l.span.line) + ")";
    // The first layer composites onto transparent black, where every mode is source-over.
    BlendMode mode = index == 0 ? BlendMode::Normal : l.blend;
    if (mutant("emit-multiply-blend-as-normal") && mode == BlendMode::Multiply) mode = BlendMode::Normal;
    out += std::string(": ") + blend_name(l.blend) + " blend, opacity " + glsl_float(l.opacity) + ", color map " +
           (l.color_map >= 0 ? "'" + comment_text(in_.module.maps[l.color_map].name) + "'" : std::string("grey")) + "\n";
    emit_needed(l.behavior, out);
    const std::string color = "c" + std::to_string(index);
    const std::string v = operand(l.behavior);
    // quality.precision: medium: a layer's color may be fp16 (RelaxedPrecision in SPIR-V): it is
    // a map texel or a grey value bound for an 8-bit output, 11 mantissa bits are enough. The
    // behaviors, the stack, positions, depth and noise stay 32-bit.
    const bool medium = in_.module.quality.precision == Quality::Precision::Medium;
    out += std::string("  ") + (medium ? "mediump " : "") + "vec4 " + color + " = " +
           (l.color_map >= 0 ? map_lookup("color", l.color_map, v) : tpl("color_grey", {{"a", v}})) + ";\n";
    const bool opaque = opaque_base_;
    std::map<std::string, std::string> values{{"color", color}, {"opacity", opacity(l)}};
    if (index == 0 && opaque) {
      out += "  " + tpl("layer_opaque_base", values) + "\n";
    } else if (mode == BlendMode::Normal) {
      if (!opaque) functions_.insert("composite");
      out += "  " + tpl(opaque ? "layer_normal_opaque" : "layer_normal", values) + "\n";
    } else {
      if (!opaque) functions_.insert("composite");
      values["mode"] = blend_name(mode);
      // B(backdrop, source): over an opaque stack the backdrop is the stack's colour itself.
      values["cb"] = opaque ? "clamp(stack.rgb, 0.0, 1.0)" : "stylc_backdrop(stack)";
      values["cs"] = color + ".rgb";
      if (mutant("emit-overlay-swaps-operands") && mode == BlendMode::Overlay) std::swap(values["cb"], values["cs"]);
      functions_.insert(std::string("blend_") + blend_name(mode));
      out += "  " + tpl(opaque ? "layer_blend_opaque" : "layer_blend", values) + "\n";
    }
    return out;
  }

  const GlslInput& in_;
  Diagnostics& diags_;
  std::vector<bool> emitted_;
  std::vector<int> atlas_row_;  // by Module::maps index
  bool opaque_base_ = false;    // the first layer covers its pixel: the stack's alpha stays 1
  std::set<std::string> functions_;
  bool footprint_ = false;  // the pixel footprint is computed (inputs() decides)
};

}  // namespace

std::string write_glsl(const GlslInput& in, Diagnostics& diags) { return Writer(in, diags).write(); }

}  // namespace stylc

#include "layer_split.h"

#include <stdexcept>
#include <yaml-cpp/yaml.h>

namespace stylbench {

namespace {

YAML::Node layers_of(const YAML::Node& style) {
  YAML::Node layers = style["layers"];
  if (!layers || !layers.IsSequence()) throw std::runtime_error("the style has no layer list");
  return layers;
}

bool enabled(const YAML::Node& layer) { return !layer["enabled"] || layer["enabled"].as<bool>(); }

}  // namespace

std::vector<std::string> layer_names(const std::string& style_text) {
  const YAML::Node style = YAML::Load(style_text);
  std::vector<std::string> names;
  const YAML::Node layers = layers_of(style);
  for (size_t i = 0; i < layers.size(); ++i) {
    if (!enabled(layers[i])) throw std::runtime_error("layer " + std::to_string(i + 1) + " is disabled: enable every layer");
    names.push_back(layers[i]["name"] ? layers[i]["name"].as<std::string>() : "layer" + std::to_string(i + 1));
  }
  return names;
}

std::string single_layer_style(const std::string& style_text, size_t keep) {
  YAML::Node style = YAML::Load(style_text);
  YAML::Node layers = layers_of(style);
  if (keep >= layers.size()) throw std::runtime_error("the style has no layer " + std::to_string(keep));
  for (size_t i = 0; i < layers.size(); ++i)
    if (i != keep) layers[i]["enabled"] = false;
  // Maps and params only other layers use become unused: stylc drops them (dead code), so the
  // layer's shader, atlas and uniforms hold only what it needs.
  YAML::Emitter out;
  out << style;
  return std::string(out.c_str()) + "\n";
}

std::string layer_blend(const std::string& style_text, size_t index) {
  const YAML::Node layers = layers_of(YAML::Load(style_text));
  if (index >= layers.size()) throw std::runtime_error("the style has no layer " + std::to_string(index));
  return layers[index]["blend"] ? layers[index]["blend"].as<std::string>() : "normal";
}

namespace {

// W3C blend functions B(cb, cs), as templates/lib/blend_*.glsl define them.
const char* kBlendFunctions = R"(vec3 bench_blend_multiply(vec3 cb, vec3 cs) { return cb * cs; }
vec3 bench_blend_screen(vec3 cb, vec3 cs) { return cb + cs - cb * cs; }
vec3 bench_blend_add(vec3 cb, vec3 cs) { return min(cb + cs, vec3(1.0)); }
vec3 bench_blend_overlay(vec3 cb, vec3 cs) {
  return mix(bench_blend_multiply(cs, 2.0 * cb), bench_blend_screen(cs, 2.0 * cb - 1.0), greaterThan(cb, vec3(0.5)));
}
vec3 bench_backdrop(vec4 stack) { return stack.a > 0.0 ? clamp(stack.rgb / stack.a, 0.0, 1.0) : vec3(0.0); }
vec4 bench_source_over(vec4 stack, vec3 cs, float as, vec3 mixed) {
  as = clamp(as, 0.0, 1.0);
  return vec4(as * mixed + (1.0 - as) * stack.rgb, as + stack.a * (1.0 - as));
}
vec4 bench_output(vec4 stack) { return vec4(bench_backdrop(stack), clamp(stack.a, 0.0, 1.0)); }
)";

// The arguments of the call whose "(" is at `open`, split at top-level commas; `close` is
// set to its ")".
std::vector<std::string> call_arguments(const std::string& s, size_t open, size_t& close) {
  std::vector<std::string> args(1);
  int depth = 0;
  for (size_t i = open + 1; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '(') ++depth;
    if (c == ')' && depth-- == 0) {
      close = i;
      return args;
    }
    if (c == ',' && depth == 0) args.emplace_back();
    else args.back() += c;
  }
  throw std::runtime_error("unbalanced call in stylc's shader");
}

}  // namespace

// An opaque layer alone is written over an opaque base (templates/nodes.glsl, layer_opaque_base):
// stylc drops the compositing it does not need. Here the layer lies over the composite so far, so
// it is put back in the generic form, with the benchmark's own copies of the functions.
std::string generic_stack(const std::string& glsl) {
  const std::string base = "  stack = vec4(", opaque_output = "out_color = vec4(clamp(stack.rgb, 0.0, 1.0), 1.0);";
  const size_t at = glsl.find(base), out = glsl.find(opaque_output);
  if (at == std::string::npos || out == std::string::npos) return glsl;
  const size_t end = glsl.find(".rgb, 1.0);", at);
  if (end == std::string::npos) throw std::runtime_error("stylc's opaque base layer is no longer vec4(C.rgb, 1.0)");
  const std::string color = glsl.substr(at + base.size(), end - at - base.size());
  std::string s = glsl;
  s.replace(out, opaque_output.size(), "out_color = bench_output(stack);");
  s.replace(at, end + std::string(".rgb, 1.0);").size() - at,
            "  stack = stylc_source_over(stack, " + color + ".rgb, " + color + ".a * 1.0, " + color + ".rgb);");
  return s;
}

std::string start_from_previous(const std::string& original, unsigned binding, const std::string& blend) {
  // Over an opaque base, the layers above it write `stack.rgb = ...`: not a one-layer shader.
  if (original.find("  stack.rgb = ") != std::string::npos)
    throw std::runtime_error("stylc's shader composites more than one layer: this benchmark rewrites one-layer shaders");
  const std::string glsl = generic_stack(original);
  const std::string stack_init = "vec4 stack = vec4(0.0);";
  const std::string output_decl = "layout(location = 0) out vec4 out_color;";
  const std::string composite = "stack = stylc_source_over(";
  const size_t init = glsl.find(stack_init), decl = glsl.find(output_decl), call = glsl.find(composite, init);
  if (init == std::string::npos || decl == std::string::npos || call == std::string::npos ||
      glsl.find(composite, call + 1) != std::string::npos)
    throw std::runtime_error("stylc's shader no longer has the one-layer stack this benchmark rewrites");
  std::string s = glsl;
  if (blend != "normal") {
    size_t close = 0;
    const size_t open = call + composite.size() - 1;
    std::vector<std::string> args = call_arguments(s, open, close);
    if (args.size() != 4) throw std::runtime_error("stylc_source_over no longer takes four arguments");
    const std::string cs = args[1];
    args[3] = " mix(" + cs + ", bench_blend_" + blend + "(bench_backdrop(stack), " + cs + "), stack.a)";
    s.replace(open + 1, close - open - 1, args[0] + "," + args[1] + "," + args[2] + "," + args[3]);
  }
  const size_t named = s.find("stack = stylc_source_over(");
  s.replace(named, std::string("stack = stylc_source_over(").size(), "stack = bench_source_over(");
  s.replace(init, stack_init.size(),
            "vec4 bench_prev = texelFetch(bench_previous, px, 0);\n"
            "  vec4 stack = vec4(bench_prev.rgb * bench_prev.a, bench_prev.a);  // the composite so far, premultiplied");
  s.insert(decl, "layout(set = 0, binding = " + std::to_string(binding) + ") uniform sampler2D bench_previous;\n" +
                     std::string(kBlendFunctions));
  return s;
}

}  // namespace stylbench

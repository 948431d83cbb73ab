#include "stylrun/style_plan.h"

#include <set>
#include <algorithm>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "stylc/params.h"
#include "stylc/spirv.h"
#include "stylrun/error.h"
#include "stylrun/mesh_smoothing.h"
#include "spirv_reflection.h"
#include "stylrun/image_io.h"

namespace stylrun {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct Loaders {
  std::function<std::vector<uint32_t>(const std::string& file, const std::string& language)> shader;
  std::function<FloatImage(const std::string& file)> atlas;
};

// Field access that names what is wrong, since a hand-edited manifest is a user's input.
const json& field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw Error(where + ": missing \"" + key + "\"");
  return j.at(key);
}

template <class T>
T get(const json& j, const char* key, const std::string& where) {
  try {
    return field(j, key, where).get<T>();
  } catch (const json::exception&) {
    throw Error(where + ": \"" + key + "\" has the wrong type");
  }
}

// An unsigned field within [0, max]: nlohmann's get<uint32_t> would keep the low 32 bits of
// 2^40 (0, a valid location) and turn -1 into 4294967295.
uint32_t get_uint(const json& j, const char* key, const std::string& where, uint32_t max) {
  const json& v = field(j, key, where);
  if (!v.is_number_integer() || (v.is_number_unsigned() ? v.get<uint64_t>() > max : (v.get<int64_t>() < 0 || v.get<int64_t>() > max)))
    throw Error(where + ": \"" + key + "\" is " + v.dump() + ", not a whole number from 0 to " + std::to_string(max));
  return static_cast<uint32_t>(v.get<uint64_t>());
}

glm::vec3 vec3_of(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw Error(where + ": expected [x, y, z] (three numbers)");
  return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

VkFormat atlas_format(const std::string& texel_format, const std::string& where) {
  if (texel_format == "rgba8_unorm") return VK_FORMAT_R8G8B8A8_UNORM;
  if (texel_format == "rgba16_unorm") return VK_FORMAT_R16G16B16A16_UNORM;
  if (texel_format == "rgba32f") return VK_FORMAT_R32G32B32A32_SFLOAT;
  throw Error(where + ": unknown atlas texel format \"" + texel_format + "\"");
}

constexpr uint32_t kMaxUniformBytes = 16384;
constexpr uint32_t kMaxU32 = 0xffffffffu;

// The vertex stage stylrun draws with (runtime/shaders/forward.vert) writes these names, of these
// types, at these locations: the docs/forward.md interface.
struct Varying {
  const char* name;
  const char* type;
  uint32_t components;
};
constexpr Varying kVaryings[] = {{"stylc_normal", "vec3", 3},         {"stylc_tangent", "vec4", 4},
                                 {"stylc_model_position", "vec3", 3}, {"stylc_view_position", "vec3", 3},
                                 {"stylc_mean_curvature", "float", 1}};

uint32_t format_components(VkFormat format) { return format == VK_FORMAT_R32_SFLOAT ? 1 : 4; }
constexpr uint32_t kMaxBinding = 63;
constexpr size_t kMaxPassOutputs = 8;

// The manifest's claims about each pass against its shader's own declarations (SPIR-V
// reflection) and against the plan, before any Vulkan object exists: every binding the shader
// declares is listed, with a resource of the right kind that exists; the uniform block's
// members sit where the manifest says; the shader writes only outputs the pass has.
void check_interfaces(const StylePlan& plan, const std::string& where) {
  std::vector<std::string> earlier_outputs, surface_outputs;
  for (const PassPlan& pass : plan.passes) {
    const std::string w = where + " pass '" + pass.name + "'";
    const ShaderInterface shader = reflect_fragment_shader(pass.fragment_spirv, w);
    std::vector<uint32_t> seen;
    for (const auto& [binding, resource] : pass.inputs) {
      const std::string b = w + " binding " + std::to_string(binding);
      if (binding > kMaxBinding) throw Error(b + ": bindings go from 0 to " + std::to_string(kMaxBinding));
      if (std::find(seen.begin(), seen.end(), binding) != seen.end()) throw Error(b + " is listed twice");
      seen.push_back(binding);
      if (resource == "uniforms") {
        if (plan.uniform_size == 0) throw Error(b + " binds \"uniforms\", but the manifest's uniforms are null");
      } else if (resource == "atlas") {
        if (plan.atlas.width == 0) throw Error(b + " binds \"atlas\", but the manifest's atlas is null");
      } else if (resource.rfind("gbuffer:", 0) == 0) {
        GBufferChannel channel;
        try {
          channel = parse_channel(resource.substr(8));
        } catch (const std::exception&) {
          throw Error(b + ": unknown G-buffer channel \"" + resource.substr(8) + "\"");
        }
        if (!plan.gbuffer.contains(channel)) throw Error(b + " reads \"" + resource + "\", which the manifest's gbuffer lacks");
        if (plan.forward && std::find(surface_outputs.begin(), surface_outputs.end(), resource.substr(8)) == surface_outputs.end())
          throw Error(b + " reads \"" + resource + "\", which no earlier surface pass writes");
      } else if (resource.rfind("pass:", 0) == 0) {
        if (std::find(earlier_outputs.begin(), earlier_outputs.end(), resource.substr(5)) == earlier_outputs.end())
          throw Error(b + " reads \"" + resource + "\", which no earlier pass writes");
      } else {
        throw Error(b + ": unknown resource \"" + resource + "\"");
      }
    }
    for (const ShaderBinding& sb : shader.bindings) {
      const std::string b = w + ": the shader's binding " + std::to_string(sb.binding) + " ('" + sb.name + "')";
      if (sb.kind == ShaderBinding::Kind::other) throw Error(b + " is of a kind stylrun does not bind (not a uniform block or sampler)");
      if (sb.set != 0) throw Error(b + " is in descriptor set " + std::to_string(sb.set) + "; stylc uses set 0 only");
      auto it = std::find_if(pass.inputs.begin(), pass.inputs.end(), [&](const auto& in) { return in.first == sb.binding; });
      if (it == pass.inputs.end()) throw Error(b + " is not in the manifest's inputs");
      const bool wants_buffer = it->second == "uniforms";
      if (wants_buffer != (sb.kind == ShaderBinding::Kind::uniform_buffer))
        throw Error(b + " is a " + (sb.kind == ShaderBinding::Kind::uniform_buffer ? "uniform block" : "sampler") +
                    ", but the manifest binds \"" + it->second + "\" there");
      if (!wants_buffer) continue;
      if (shader.uniform_block_size > plan.uniform_size)
        throw Error(b + " is " + std::to_string(shader.uniform_block_size) + " bytes, but the manifest's uniforms are " +
                    std::to_string(plan.uniform_size));
      for (const ShaderUniformMember& sm : shader.uniform_members) {
        // By name; a module stripped of its names (spirv-opt --strip-debug) is matched by offset.
        auto m = std::find_if(plan.uniforms.begin(), plan.uniforms.end(), [&](const UniformMember& u) {
          return sm.name.empty() ? u.offset == sm.offset : u.name == sm.name;
        });
        if (m == plan.uniforms.end()) throw Error(w + ": uniform member '" + sm.name + "' of the shader is not in the manifest");
        if (m->offset != sm.offset || m->size < sm.size)
          throw Error(w + ": uniform member '" + sm.name + "' is at offset " + std::to_string(sm.offset) + " (" +
                      std::to_string(sm.size) + " bytes) in the shader, at " + std::to_string(m->offset) + " (" +
                      std::to_string(m->size) + ") in the manifest");
      }
    }
    // A varying the shader reads that the vertex stage does not write would be undefined, and so
    // would one of another type (a mat4 at location 0 also reads locations 1 to 3).
    for (const ShaderVariable& in : shader.inputs) {
      const uint32_t location = in.location;
      if (!pass.mesh || location >= 32 || !(pass.varyings & (1u << location)))
        throw Error(w + ": the shader reads input location " + std::to_string(location) + ", which the pass's " +
                    (pass.mesh ? "varyings do not list" : "full-screen triangle does not write"));
      const Varying& v = kVaryings[location];  // listed: a location of kVaryings
      if (!in.is_float || in.columns != 1 || in.array || in.vecsize != v.components)
        throw Error(w + ": the shader reads input location " + std::to_string(location) + " ('" + in.name + "') as a " +
                    in.type_name() + ", but the vertex stage writes " + v.name + " there, a " + v.type + " (docs/forward.md)");
    }
    // Outputs are attachments in location order; each must be the manifest's output there, with
    // a component for each of its format's channels.
    for (const ShaderVariable& out : shader.outputs) {
      const uint32_t location = out.location;
      if (location >= pass.outputs.size())
        throw Error(w + ": the shader writes output " + std::to_string(location) + ", but the pass has " +
                    std::to_string(pass.outputs.size()) + " output(s)");
      const std::string& name = pass.outputs[location].first;
      // stylc names a surface or style output out_NAME: one named after another of the pass's
      // outputs is at that one's location (a module stripped of its names is checked by type).
      const auto named = std::find_if(pass.outputs.begin(), pass.outputs.end(), [&](const auto& o) { return "out_" + o.first == out.name; });
      if (named != pass.outputs.end() && named->first != name)
        throw Error(w + ": the shader writes '" + out.name + "' at output location " + std::to_string(location) +
                    ", where the manifest has output \"" + name + "\" (and \"" + named->first + "\" at location " +
                    std::to_string(named - pass.outputs.begin()) + ")");
      const uint32_t components = format_components(pass.outputs[location].second);
      if (!out.is_float || out.columns != 1 || out.array || out.vecsize < components)
        throw Error(w + ": the shader writes output location " + std::to_string(location) + " ('" + out.name + "') as a " +
                    out.type_name() + ", too few components for output \"" + name + "\"'s " + std::to_string(components));
    }
    for (const auto& [name, format] : pass.outputs) {
      earlier_outputs.push_back(name);
      if (pass.role == "surface") surface_outputs.push_back(name);
    }
  }
}

StylePlan parse(const json& m, const std::string& where, const Loaders& load) {
  if (get<int>(m, "stylc", where) != 1) throw Error(where + ": not a stylc 1 manifest");
  StylePlan plan;
  plan.name = get<std::string>(field(m, "style", where), "name", where + " style");
  plan.gbuffer = GBufferChannels::parse(get<std::vector<std::string>>(m, "gbuffer", where));
  const std::string mode = m.contains("mode") ? get<std::string>(m, "mode", where) : "deferred";
  if (mode != "deferred" && mode != "forward") throw Error(where + ": unknown mode \"" + mode + "\"");
  plan.forward = mode == "forward";
  if (m.contains("extend")) {
    plan.extend = get<double>(m, "extend", where);
    if (!(plan.extend > 0 && plan.extend <= 256)) throw Error(where + ": \"extend\" must be in (0, 256]");
  }
  if (m.contains("surface_scale")) {
    plan.surface_scale = get<double>(m, "surface_scale", where);
    if (!(plan.surface_scale > 0 && plan.surface_scale <= kMaxSurfaceScale))
      throw Error(where + ": \"surface_scale\" must be in (0, 1]");
  }
  for (const json& l : field(m, "lights", where)) plan.light_names.push_back(get<std::string>(l, "name", where + " lights"));

  const json& passes = field(m, "passes", where);
  if (!passes.is_array() || passes.empty()) throw Error(where + ": no passes");
  for (const json& pass : passes) {
    const std::string w = where + " pass";
    PassPlan p;
    p.name = get<std::string>(pass, "name", w);
    p.role = pass.contains("role") ? get<std::string>(pass, "role", w) : "style";
    const std::string resolution = pass.contains("resolution") ? get<std::string>(pass, "resolution", w) : "full";
    if (resolution != "full" && resolution != "half" && resolution != "fixed")
      throw Error(w + " '" + p.name + "': unknown resolution \"" + resolution + "\"");
    if ((resolution == "fixed") != (p.role == "shadow"))
      throw Error(w + " '" + p.name + "': only a shadow pass, and every one, has resolution \"fixed\"");
    if (p.role == "shadow") {
      const auto size = get<std::vector<uint32_t>>(pass, "size", w + " '" + p.name + "'");
      // quality.shadow_resolution's range: a larger map would be an unbounded allocation.
      if (size.size() != 2 || size[0] != size[1] || size[0] < 64 || size[0] > 8192)
        throw Error(w + " '" + p.name + "': \"size\" must be [N, N] with N in 64..8192");
      p.size = size[0];
      p.light = get<std::string>(pass, "light", w + " '" + p.name + "'");
      if (std::find(plan.light_names.begin(), plan.light_names.end(), p.light) == plan.light_names.end())
        throw Error(w + " '" + p.name + "': light \"" + p.light + "\" is not in the manifest's lights");
    }
    p.half_resolution = resolution == "half";
    // Only the field, LIC and distance passes' shaders address their texels as half-resolution ones.
    static const std::set<std::string> kHalfRoles{"field", "lic", "contour", "contour_jump", "centre", "centre_jump"};
    if (p.half_resolution && !kHalfRoles.count(p.role))
      throw Error(w + " '" + p.name + "': only a field, LIC or distance pass can have resolution \"half\"");
    const std::string kind = pass.contains("kind") ? get<std::string>(pass, "kind", w) : "fullscreen";
    if (kind != "fullscreen" && kind != "mesh") throw Error(w + " '" + p.name + "': unknown kind \"" + kind + "\"");
    p.mesh = kind == "mesh";
    // Only a forward style draws the mesh, in its surface and material passes, and a deferred
    // one in its shadow passes.
    if (p.mesh != (p.role == "shadow" || (plan.forward && (p.role == "surface" || p.role == "material"))))
      throw Error(w + " '" + p.name + "': a " + p.role + " pass of a " + mode + " style is not drawn as \"" + kind + "\"");
    if (p.mesh) {
      const json& raster = field(pass, "raster", w);
      const std::string cull = get<std::string>(raster, "cull", w + " raster");
      const std::string test = get<std::string>(raster, "depth_test", w + " raster");
      if (!((cull == "back" && test == "less") || (cull == "front" && test == "greater")))
        throw Error(w + " '" + p.name + "' raster: cull \"" + cull + "\" with depth_test \"" + test +
                    "\" (stylrun draws back/less, the nearest front face, or front/greater, the farthest back face)");
      p.back_faces = cull == "front";
      for (const json& v : field(pass, "varyings", w)) {
        const std::string name = get<std::string>(v, "name", w + " varying");
        const std::string vw = w + " '" + p.name + "' varying '" + name + "'";
        const uint32_t location = get_uint(v, "location", vw, kMaxU32);
        if (location >= std::size(kVaryings) || name != kVaryings[location].name)
          throw Error(w + " '" + p.name + "': varying '" + name + "' at location " + std::to_string(location) +
                      " is not in stylrun's vertex interface (docs/forward.md)");
        if (v.contains("type") && get<std::string>(v, "type", vw) != kVaryings[location].type)
          throw Error(vw + ": \"type\" is \"" + v.at("type").get<std::string>() + "\", but the vertex stage writes a " +
                      kVaryings[location].type + " (docs/forward.md)");
        if (p.varyings & (1u << location)) throw Error(vw + " is listed twice");
        p.varyings |= 1u << location;
      }
    }
    p.fragment_spirv = load.shader(get<std::string>(pass, "shader", w), get<std::string>(pass, "language", w));
    for (const json& in : field(pass, "inputs", w))
      p.inputs.emplace_back(get_uint(in, "binding", w + " '" + p.name + "' input", kMaxBinding), get<std::string>(in, "resource", w));
    const json& outputs = field(pass, "outputs", w);
    if (!outputs.is_array() || outputs.empty() || outputs.size() > kMaxPassOutputs)
      throw Error(w + " '" + p.name + "': a pass has 1 to " + std::to_string(kMaxPassOutputs) + " outputs");
    // Attachment i is the output at location i: "location" orders them (the list's order where a
    // hand-written manifest leaves it out), and every location from 0 is used once.
    std::vector<const json*> by_location(outputs.size(), nullptr);
    for (size_t i = 0; i < outputs.size(); ++i) {
      const json& out = outputs[i];
      const std::string ow = w + " '" + p.name + "' output '" + get<std::string>(out, "name", w) + "'";
      const uint32_t location = out.contains("location") ? get_uint(out, "location", ow, static_cast<uint32_t>(kMaxPassOutputs - 1))
                                                         : static_cast<uint32_t>(i);
      if (location >= outputs.size() || by_location[location])
        throw Error(ow + ": location " + std::to_string(location) + " is " + (location >= outputs.size() ? "past" : "already") +
                    " used; the pass's " + std::to_string(outputs.size()) + " output(s) are at locations 0 to " +
                    std::to_string(outputs.size() - 1) + ", each once");
      by_location[location] = &out;
    }
    for (const json* out_ptr : by_location) {
      const json& out = *out_ptr;
      const std::string format = get<std::string>(out, "format", w);
      const std::string name = get<std::string>(out, "name", w);
      if (p.role == "surface") {
        // A surface pass writes G-buffer channels, in the formats the deferred G-buffer has.
        GBufferChannel channel;
        try {
          channel = parse_channel(name);
        } catch (const std::exception&) {
          throw Error(w + " '" + p.name + "': output \"" + name + "\" is not a G-buffer channel");
        }
        if (!plan.gbuffer.contains(channel)) throw Error(w + " '" + p.name + "': writes \"" + name + "\", which the manifest's gbuffer lacks");
        if ((channel == GBufferChannel::back_depth) != p.back_faces)
          throw Error(w + " '" + p.name + "': back_depth is drawn alone, with front faces culled");
        static const std::pair<const char*, VkFormat> kFormats[] = {{"rgba16f", VK_FORMAT_R16G16B16A16_SFLOAT},
                                                                   {"r32f", VK_FORMAT_R32_SFLOAT},
                                                                   {"rgba32f", VK_FORMAT_R32G32B32A32_SFLOAT}};
        const auto known = std::find_if(std::begin(kFormats), std::end(kFormats), [&](const auto& f) { return format == f.first; });
        if (known == std::end(kFormats) || known->second != channel_format(channel))
          throw Error(w + " '" + p.name + "' output '" + name + "': format \"" + format + "\" is not the G-buffer's format for " + name);
        p.outputs.emplace_back(name, channel_format(channel));
        continue;
      }
      if (p.role == "shadow") {
        if (format != "r32f") throw Error(w + " '" + p.name + "': a shadow map's format is \"r32f\", not \"" + format + "\"");
        p.outputs.emplace_back(name, VK_FORMAT_R32_SFLOAT);
        continue;
      }
      // Every output is read back or sampled as float; 8-bit would only lose precision here.
      if (format != "rgba32f" && format != "rgba8_unorm") throw Error(w + ": unknown output format \"" + format + "\"");
      p.outputs.emplace_back(name, VK_FORMAT_R32G32B32A32_SFLOAT);
    }
    plan.passes.push_back(std::move(p));
  }

  const json& uniforms = field(m, "uniforms", where);
  if (!uniforms.is_null()) {
    plan.uniform_size = get_uint(uniforms, "size", where + " uniforms", kMaxU32);
    // Vulkan guarantees 16 KiB of uniform range; stylc's blocks are a few hundred bytes. Checked
    // before the block is allocated.
    if (plan.uniform_size > kMaxUniformBytes)
      throw Error(where + " uniforms: size " + std::to_string(plan.uniform_size) + " is more than " + std::to_string(kMaxUniformBytes) + " bytes");
    for (const json& u : field(uniforms, "members", where + " uniforms")) {
      const std::string w = where + " uniform member";
      UniformMember member;
      member.name = get<std::string>(u, "name", w);
      member.semantic = get<std::string>(u, "semantic", w);
      member.offset = get_uint(u, "offset", w + " '" + member.name + "'", kMaxU32);
      member.size = get_uint(u, "size", w + " '" + member.name + "'", kMaxU32);
      if (uint64_t{member.offset} + member.size > plan.uniform_size) throw Error(w + " '" + member.name + "' lies outside the block");
      if (member.semantic == "shadow_matrix") {
        member.light = get<std::string>(u, "light", w);
      } else if (member.semantic == "light") {
        member.light = get<std::string>(u, "light", w);
        member.world_direction = vec3_of(field(u, "world_direction", w), w);
        member.intensity = get<float>(u, "intensity", w);
      } else if (member.semantic == "param") {
        member.param = get<std::string>(u, "param", w);
        // The reference (--validate) evaluates params by name: one stylc does not know has no meaning here.
        if (!stylc::find_param_index(member.param))
          throw Error(w + " '" + member.name + "': unknown param \"" + member.param + "\" (not in stylc/params.h)");
        member.default_value = get<float>(u, "default", w);
      } else if (member.semantic != "view" && member.semantic != "viewport" && member.semantic != "object") {
        throw Error(w + " '" + member.name + "': unknown semantic \"" + member.semantic + "\"");
      }
      // The renderer writes a vec4 or a float from its own values: no other size is read from it.
      const uint32_t expected = member.semantic == "param" ? 4 : member.semantic == "shadow_matrix" ? 64 : 16;
      if (member.size != expected)
        throw Error(w + " '" + member.name + "': a " + member.semantic + " member is " + std::to_string(expected) +
                    " bytes, not " + std::to_string(member.size));
      plan.uniforms.push_back(member);
    }
  }

  const json& atlas = field(m, "atlas", where);
  if (!atlas.is_null()) {
    plan.atlas_format = atlas_format(get<std::string>(atlas, "texel_format", where + " atlas"), where);
    plan.atlas = load.atlas(get<std::string>(atlas, "file", where + " atlas"));
    if (plan.atlas.width != get_uint(atlas, "width", where + " atlas", kMaxU32) ||
        plan.atlas.height != get_uint(atlas, "height", where + " atlas", kMaxU32))
      throw Error(where + ": the atlas image's size differs from the manifest's");
  }
  check_interfaces(plan, where);

  return plan;
}

// A file a manifest names: a regular file of at most `max_bytes` (a FIFO or /dev/zero would
// block, or never end).
std::string read_regular_file(const fs::path& path, std::uintmax_t max_bytes, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw Error("cannot read " + what + " '" + path.string() + "': " + (fs::exists(path, ec) ? "not a regular file" : "no such file"));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > max_bytes)
    throw Error("cannot read " + what + " '" + path.string() + "': larger than " + std::to_string(max_bytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + what + " '" + path.string() + "'");
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::vector<uint32_t> shader_from_file(const fs::path& path, const std::string& language) {
  const std::string bytes = read_regular_file(path, std::uintmax_t{64} << 20, "shader");
  if (language == "spirv") {
    if (bytes.size() % 4 != 0 || bytes.size() < 20) throw Error("'" + path.string() + "' is not SPIR-V");
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (std::string bad = stylc::validate_spirv(words); !bad.empty()) throw Error("'" + path.string() + "': " + bad);
    return words;
  }
  if (language != "glsl") throw Error("unknown shader language \"" + language + "\"");
  std::string log;
  auto words = stylc::compile_glsl_fragment(bytes, log);
  if (!words) throw Error("'" + path.string() + "' does not compile:\n" + log);
  return *words;
}

}  // namespace

StylePlan load_plan(const fs::path& manifest) {
  const std::string text = read_regular_file(manifest, std::uintmax_t{16} << 20, "manifest");
  json m;
  try {
    m = json::parse(text);
  } catch (const json::exception& e) {
    throw Error("'" + manifest.string() + "' is not valid JSON: " + e.what());
  }
  const fs::path dir = manifest.parent_path();
  return parse(m, manifest.string(),
               {[&](const std::string& file, const std::string& language) { return shader_from_file(dir / file, language); },
                [&](const std::string& file) { return read_image(dir / file); }});
}

StylePlan plan_from(const stylc::CompileResult& c) {
  if (!c.ok) throw Error("the style did not compile");
  size_t next = 0;  // the manifest lists the passes in the order compile() made them
  return parse(json::parse(c.manifest), c.style.name + " (in memory)",
               {[&](const std::string&, const std::string&) { return c.passes.at(next++).spirv; },
                [&](const std::string&) {
                  FloatImage img(static_cast<uint32_t>(c.atlas->width), static_cast<uint32_t>(c.atlas->height), 4);
                  img.pixels = c.atlas->pixels;
                  return img;
                }});
}

}  // namespace stylrun

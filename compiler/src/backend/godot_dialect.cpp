#include "backend/godot_dialect.h"

#include <cctype>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>

namespace stylc {
namespace {

struct GodotVarying {
  const char* name;
  const char* type;
  const char* fragment_value;  // what fragment() passes for it
  const char* vertex_source;   // set in vertex() into a Godot varying, or null
};

// The forward varyings (passes/varyings.cpp) as Godot 3 gives them. NORMAL, TANGENT, BINORMAL
// and VERTEX in fragment() are view-space, interpolated; the model position is VERTEX in
// vertex() before Godot transforms it; the mean curvature (docs/forward.md) rides in UV2.x, since
// Godot 3 meshes have no custom attributes. The tangent's handedness is recovered from BINORMAL,
// which Godot builds as cross(normal, tangent) * w.
const GodotVarying kVaryings[] = {
    {"stylc_normal", "vec3", "NORMAL", nullptr},
    {"stylc_tangent", "vec4", "vec4(TANGENT, dot(cross(NORMAL, TANGENT), BINORMAL) < 0.0 ? -1.0 : 1.0)", nullptr},
    {"stylc_model_position", "vec3", "stylc_vertex_model_position", "VERTEX"},
    {"stylc_view_position", "vec3", "VERTEX", nullptr},
    {"stylc_mean_curvature", "float", "stylc_vertex_mean_curvature", "UV2.x"},
};

const GodotVarying* find_varying(const std::string& name) {
  for (const GodotVarying& v : kVaryings)
    if (name == v.name) return &v;
  return nullptr;
}

// Words of Godot's language that GLSL leaves free; an identifier spelled so gets a suffix.
const std::set<std::string> kGodotOnlyWords = {"varying", "render_mode", "shader_type", "hint_white", "hint_black",
                                               "hint_normal", "hint_aniso", "hint_albedo", "hint_black_albedo",
                                               "hint_color", "hint_range"};

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "in highp vec3 stylc_normal;" -> {"highp vec3", "stylc_normal"}.
bool split_declaration(const std::string& decl, std::string& type, std::string& name) {
  std::string d = trim(decl);
  if (d.empty() || d.back() != ';') return false;
  d.pop_back();
  const size_t space = d.find_last_of(' ');
  if (space == std::string::npos) return false;
  type = trim(d.substr(0, space));
  name = d.substr(space + 1);
  return !type.empty() && !name.empty();
}

bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The body's tokens rewritten: the block instance's members as plain uniforms, gl_FragCoord as a
// parameter, `7u` as `uint(7)` (Godot 3.2 types a suffixed literal as int; one above 2^31 - 1 is
// written as the int with the same bits, which uint() converts back exactly). Any other `gl_`
// name is an error: Godot has none of them.
bool rewrite_body(const std::string& body, const std::string& instance, const std::map<std::string, std::string>& members,
                  std::string& out, std::string& error) {
  size_t i = 0;
  while (i < body.size()) {
    const char c = body[i];
    if (std::isdigit(static_cast<unsigned char>(c)) && (i == 0 || !identifier_char(body[i - 1]))) {
      size_t j = i;
      while (j < body.size() && (identifier_char(body[j]) || body[j] == '.' ||
                                 ((body[j] == '-' || body[j] == '+') && (body[j - 1] == 'e' || body[j - 1] == 'E'))))
        ++j;
      std::string number = body.substr(i, j - i);
      if (number.size() > 1 && number.back() == 'u' && number.find_first_not_of("0123456789", 0) == number.size() - 1) {
        const std::string digits = number.substr(0, number.size() - 1);
        if (digits.size() > 10) {
          error = "unsigned literal out of range: " + number;
          return false;
        }
        const uint64_t v = std::stoull(digits);
        if (v > 0xffffffffull) {
          error = "unsigned literal out of range: " + number;
          return false;
        }
        const int64_t bits = v > 0x7fffffffull ? static_cast<int64_t>(v) - (int64_t{1} << 32) : static_cast<int64_t>(v);
        out += "uint(" + std::to_string(bits) + ")";
      } else {
        out += number;
      }
      i = j;
      continue;
    }
    if (identifier_char(c)) {
      size_t j = i;
      while (j < body.size() && identifier_char(body[j])) ++j;
      const std::string word = body.substr(i, j - i);
      if (word == instance && j < body.size() && body[j] == '.') {
        size_t k = j + 1;
        while (k < body.size() && identifier_char(body[k])) ++k;
        const auto m = members.find(body.substr(j + 1, k - j - 1));
        if (m == members.end()) {
          error = "unknown uniform member " + body.substr(i, k - i);
          return false;
        }
        out += m->second;
        i = k;
        continue;
      }
      if (word == "gl_FragCoord") {
        out += "stylc_frag_coord";
      } else if (starts_with(word, "gl_")) {
        error = word + " has no Godot equivalent in a function";
        return false;
      } else if (kGodotOnlyWords.count(word)) {
        out += word + "_";
      } else {
        out += word;
      }
      i = j;
      continue;
    }
    out += c;
    ++i;
  }
  return true;
}

// `h ^= x;` as {"h", "^", "x"}: an lvalue (a name, members, indices), one of the bitwise
// compound operators, the rest up to the final semicolon.
bool split_compound(const std::string& statement, std::string& lhs, std::string& op, std::string& rhs) {
  size_t i = 0;
  while (i < statement.size() && (identifier_char(statement[i]) || statement[i] == '.' || statement[i] == '[' ||
                                  statement[i] == ']'))
    ++i;
  if (i == 0 || std::isdigit(static_cast<unsigned char>(statement[0])) || statement.compare(i, 1, " ") != 0) return false;
  lhs = statement.substr(0, i);
  for (const char* candidate : {"<<", ">>", "^", "|", "&", "%"}) {
    const std::string o = std::string(" ") + candidate + "= ";
    if (statement.compare(i, o.size(), o) == 0 && statement.size() > i + o.size() + 1 && statement.back() == ';') {
      op = candidate;
      rhs = statement.substr(i + o.size(), statement.size() - i - o.size() - 1);
      return true;
    }
  }
  return false;
}

// Godot 3.2 parses `+=` but not the bitwise compound assignments SPIRV-Cross writes for the
// noise's hash (`h ^= h >> 16u;`): each such statement, one per line, is spelled out.
std::string expand_compound_assignments(const std::string& body) {
  std::istringstream lines(body);
  std::string line, out;
  while (std::getline(lines, line)) {
    const size_t indent = line.find_first_not_of(' ');
    std::string lhs, op, rhs;
    if (indent != std::string::npos && split_compound(line.substr(indent), lhs, op, rhs))
      line = line.substr(0, indent) + lhs + " = " + lhs + " " + op + " (" + rhs + ");";
    out += line + "\n";
  }
  return out;
}

}  // namespace

std::string godot_varying_source(const std::string& varying_name) {
  const GodotVarying* v = find_varying(varying_name);
  if (!v) return "";
  return v->vertex_source ? std::string(v->vertex_source) + " in vertex()" : v->fragment_value;
}

std::string to_godot_shader(const GodotShaderInput& in, std::string& error) {
  std::istringstream lines(in.essl);
  std::string line;
  std::vector<std::string> samplers;                         // declarations
  std::vector<std::pair<std::string, std::string>> inputs;   // varying name, type
  std::string output_name, output_type, instance;
  std::vector<std::string> block_members;                    // names, in declaration order
  std::string body;
  enum class State { Global, Block, Main } state = State::Global;
  int depth = 0;
  while (std::getline(lines, line)) {
    const std::string t = trim(line);
    if (state == State::Block) {
      if (t == "{") continue;
      if (starts_with(t, "}")) {
        instance = trim(t.substr(1));
        if (!instance.empty() && instance.back() == ';') instance.pop_back();
        state = State::Global;
        continue;
      }
      std::string type, name;
      if (!split_declaration(t, type, name)) {
        error = "unexpected line in the uniform block: " + t;
        return "";
      }
      block_members.push_back(name);
      continue;
    }
    if (state == State::Main) {
      for (char c : line) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
      body += line + "\n";
      if (depth == 0 && t == "}") state = State::Global;
      continue;
    }
    if (t.empty() || starts_with(t, "#version") || starts_with(t, "precision ")) continue;
    if (starts_with(t, "layout(std140) uniform ")) {
      state = State::Block;
      continue;
    }
    std::string type, name;
    if (starts_with(t, "uniform ") && split_declaration(t.substr(8), type, name) &&
        type.find("sampler2D") != std::string::npos) {
      samplers.push_back("uniform sampler2D " + name + ";");
      continue;
    }
    if (starts_with(t, "layout(location = 0) out ") && split_declaration(t.substr(25), type, name)) {
      output_type = type;
      output_name = name;
      continue;
    }
    if (starts_with(t, "in ") && split_declaration(t.substr(3), type, name)) {
      if (!find_varying(name)) {
        error = "unknown varying " + name;
        return "";
      }
      inputs.emplace_back(name, type);
      continue;
    }
    if (t == "void main()") {
      state = State::Main;
      depth = 0;
      continue;
    }
    error = "a global the Godot rewrite does not know: " + t;
    return "";
  }
  if (state != State::Global || body.empty() || output_name.empty()) {
    error = "no complete main() with its colour output";
    return "";
  }
  std::map<std::string, std::string> members;
  if (!block_members.empty()) {
    if (!in.uniforms || in.uniforms->members.size() != block_members.size()) {
      error = "the uniform block does not match the pass's resource plan";
      return "";
    }
    for (size_t i = 0; i < block_members.size(); ++i) members[block_members[i]] = in.uniforms->members[i].name;
  }
  std::string rewritten;
  if (!rewrite_body(body, instance, members, rewritten, error)) return "";
  rewritten = expand_compound_assignments(rewritten);

  std::string s = "// Generated by stylc (--target godot): a Godot 3 spatial shader, docs/integration.md.\n";
  s += "shader_type spatial;\n";
  // unshaded: Godot's lights, shadows and ambient light leave the style's colour alone (the style
  // does its own lighting from the uniforms); the alpha prepass keeps a translucent style's
  // nearest surface only, as stylrun's depth-tested material does.
  s += "render_mode unshaded, cull_back, depth_draw_alpha_prepass, blend_mix;\n\n";
  if (in.uniforms) {
    s += "// The manifest's uniform members, by name: material.set_shader_param(name, value).\n";
    for (const BlockMember& m : in.uniforms->members) s += "uniform highp " + std::string(glsl_type_name(m.type)) + " " + m.name + ";\n";
  }
  for (const std::string& sampler : samplers) s += sampler + "\n";
  std::string vertex, params, args;
  for (const auto& [name, type] : inputs) {
    const GodotVarying& v = *find_varying(name);
    if (v.vertex_source) {
      s += "varying highp " + std::string(v.type) + " " + v.fragment_value + ";\n";
      vertex += "  " + std::string(v.fragment_value) + " = " + v.vertex_source + ";\n";
    }
    params += type + " " + name + ", ";
    args += std::string(v.fragment_value) + ", ";
  }
  s += "\n";
  if (!vertex.empty()) s += "void vertex() {\n" + vertex + "}\n\n";
  s += "// The style: the compiled material, the varyings and the fragment coordinate as parameters.\n";
  s += "void stylc_fragment(" + params + "highp vec4 stylc_frag_coord, out " + output_type + " " + output_name + ")\n";
  s += rewritten + "\n";
  s += "// Godot shades in linear light and encodes sRGB at the end; the style's colours are display\n"
       "// values (as an 8-bit image holds them), so they are decoded here with the inverse of Godot's\n"
       "// own encoding and reach the screen unchanged under the Linear tonemap.\n";
  s += "highp vec3 stylc_display_to_linear(highp vec3 c) {\n"
       "  c = clamp(c, vec3(0.0), vec3(1.0));\n"
       "  return mix(pow((c + vec3(0.055)) / 1.055, vec3(2.4)), c / 12.92, lessThan(c, vec3(0.04045)));\n"
       "}\n\n";
  s += "void fragment() {\n  highp vec4 stylc_color;\n";
  s += "  stylc_fragment(" + args + "FRAGCOORD, stylc_color);\n";
  s += "  ALBEDO = stylc_display_to_linear(stylc_color.rgb);\n  ALPHA = stylc_color.a;\n}\n";
  return s;
}

}  // namespace stylc

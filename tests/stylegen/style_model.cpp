#include "style_model.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace stylegen {
namespace {

// Shortest text that reads back as the same double (std::to_chars' guarantee).
std::string num(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string hex_byte(double x) {
  char buf[4];
  std::snprintf(buf, sizeof buf, "%02x", static_cast<int>(std::lround(std::clamp(x, 0.0, 1.0) * 255)));
  return buf;
}

std::string value_text(const Value& v) {
  if (!v.color) return num(v.rgba[0]);
  switch (v.spelling) {
    case Value::Spelling::Hex6: return "\"#" + hex_byte(v.rgba[0]) + hex_byte(v.rgba[1]) + hex_byte(v.rgba[2]) + "\"";
    case Value::Spelling::Hex8:
      return "\"#" + hex_byte(v.rgba[0]) + hex_byte(v.rgba[1]) + hex_byte(v.rgba[2]) + hex_byte(v.rgba[3]) + "\"";
    case Value::Spelling::List3: return "[" + num(v.rgba[0]) + ", " + num(v.rgba[1]) + ", " + num(v.rgba[2]) + "]";
    case Value::Spelling::List4:
      return "[" + num(v.rgba[0]) + ", " + num(v.rgba[1]) + ", " + num(v.rgba[2]) + ", " + num(v.rgba[3]) + "]";
  }
  return "0";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

const char* kind_name(Expr::Kind k) {
  switch (k) {
    case Expr::Kind::Diffuse: return "diffuse";
    case Expr::Kind::Specular: return "specular";
    case Expr::Kind::Silhouette: return "silhouette";
    case Expr::Kind::Curvature: return "curvature";
    case Expr::Kind::Thickness: return "thickness";
    case Expr::Kind::Multiply: return "multiply";
    case Expr::Kind::Screen: return "screen";
    case Expr::Kind::Invert: return "invert";
    case Expr::Kind::Map: return "map";
    case Expr::Kind::Offset: return "offset";
    case Expr::Kind::Texture: return "texture";
    case Expr::Kind::Contour: return "contour";
    case Expr::Kind::Outside: return "outside";
    case Expr::Kind::Sculpt: return "sculpt";
    case Expr::Kind::Constant: return "";
  }
  return "";
}

std::string expr_text(const Expr& e) {
  using K = Expr::Kind;
  std::string s;
  switch (e.kind) {
    case K::Constant: s = e.constant_text.empty() ? num(e.value) : e.constant_text; break;
    case K::Diffuse:
    case K::Specular:
      if (e.ref.empty()) s = std::string(kind_name(e.kind)) + (e.bare ? "" : "()");
      else s = std::string(kind_name(e.kind)) + "(" + e.ref + ")";
      break;
    case K::Silhouette:
    case K::Curvature:
    case K::Thickness:
    case K::Contour:
    case K::Outside:
    case K::Sculpt: s = std::string(kind_name(e.kind)) + (e.bare ? "" : "()"); break;
    case K::Multiply:
    case K::Screen:
    case K::Invert:
      if (e.kind == K::Multiply && e.infix && e.args.size() >= 2) {
        for (size_t i = 0; i < e.args.size(); ++i) s += (i ? " * " : "") + expr_text(e.args[i]);
      } else {
        s = std::string(kind_name(e.kind)) + "(";
        for (size_t i = 0; i < e.args.size(); ++i) s += (i ? ", " : "") + expr_text(e.args[i]);
        s += ")";
      }
      break;
    case K::Map: s = "map(" + expr_text(e.args[0]) + ", " + e.ref + ")"; break;
    case K::Texture: s = "texture(" + expr_text(e.args[0]) + ", " + e.ref + ")"; break;
    case K::Offset:
      s = "offset(" + expr_text(e.args[0]) + ", " + e.ref + ", " + (e.constant_text.empty() ? num(e.value) : e.constant_text) + ")";
      break;
  }
  return e.parenthesized ? "(" + s + ")" : s;
}

void write_map(std::string& y, const MapDef& m) {
  std::string stops = "[";
  for (size_t i = 0; i < m.stops.size(); ++i)
    stops += std::string(i ? ", " : "") + "[" + num(m.stops[i].position) + ", " + value_text(m.stops[i].value) + "]";
  stops += "]";
  std::vector<std::pair<std::string, std::string>> kv;
  kv.emplace_back("stops", stops);
  if (m.interpolation) kv.emplace_back("interpolation", *m.interpolation);
  if (m.resolution) kv.emplace_back("resolution", std::to_string(*m.resolution));
  std::string paint;
  if (!m.paint.empty()) {
    paint = "[";
    for (size_t i = 0; i < m.paint.size(); ++i) {
      const PaintOp& p = m.paint[i];
      paint += i ? ", " : "";
      std::string range = "range: [" + num(p.from_param) + ", " + num(p.to_param) + "]";
      switch (p.tool) {
        case PaintOp::Tool::Flat: paint += "{ tool: flat, " + range + ", value: " + value_text(p.value) + " }"; break;
        case PaintOp::Tool::Gradient:
          paint += "{ tool: gradient, " + range + ", from: " + value_text(p.from) + ", to: " + value_text(p.to) + " }";
          break;
        case PaintOp::Tool::Blur: paint += "{ tool: blur, " + range + ", sigma: " + num(p.sigma) + " }"; break;
      }
    }
    paint += "]";
    kv.emplace_back("paint", paint);
  }
  if (m.flow) {
    y += "  " + m.name + ": {";
    for (size_t i = 0; i < kv.size(); ++i) y += (i ? ", " : " ") + kv[i].first + ": " + kv[i].second;
    y += " }\n";
  } else {
    y += "  " + m.name + ":\n";
    for (const auto& [k, v] : kv) y += "    " + k + ": " + v + "\n";
  }
}

void write_noise(std::string& y, const NoiseDef& n) {
  y += "  " + n.name + ": { type: " + (n.cellular ? "cellular" : "gradient");
  if (n.frequency) y += ", frequency: " + num(*n.frequency);
  if (n.octaves) y += ", octaves: " + std::to_string(*n.octaves);
  if (n.lacunarity) y += ", lacunarity: " + num(*n.lacunarity);
  if (n.gain) y += ", gain: " + num(*n.gain);
  if (n.amplitude) y += ", amplitude: " + num(*n.amplitude);
  if (n.regularity) y += ", regularity: " + num(*n.regularity);
  if (n.seed) y += ", seed: " + std::to_string(*n.seed);
  if (n.space) y += ", space: " + *n.space;
  if (n.lic) {
    std::vector<std::string> kv;
    if (n.lic->field) kv.push_back("field: " + *n.lic->field);
    if (n.lic->rotate) kv.push_back("rotate: " + std::to_string(*n.lic->rotate));
    if (n.lic->length) kv.push_back("length: " + num(*n.lic->length));
    if (n.lic->steps) kv.push_back("steps: " + std::to_string(*n.lic->steps));
    y += ", lic: {";
    for (size_t i = 0; i < kv.size(); ++i) y += (i ? ", " : " ") + kv[i];
    y += kv.empty() ? "}" : " }";
  }
  y += " }\n";
}

void write_layer(std::string& y, const Layer& l) {
  std::vector<std::pair<std::string, std::string>> kv;
  if (l.name) kv.emplace_back("name", quoted(*l.name));
  // Flow mappings need behaviors with commas quoted; block style takes them plain.
  const std::string behavior = expr_text(l.behavior);
  kv.emplace_back("behavior", l.flow ? quoted(behavior) : behavior);
  if (!l.perturb.empty()) {
    std::string p = "[";
    for (size_t i = 0; i < l.perturb.size(); ++i) {
      const Perturb& q = l.perturb[i];
      p += i ? ", " : "";
      p += q.offset ? "{ offset: { noise: " + q.noise + ", scale: " + num(q.scale) + " } }"
                    : "{ texture: { noise: " + q.noise + " } }";
    }
    kv.emplace_back("perturb", p + "]");
  }
  if (l.value_map) kv.emplace_back("value_map", *l.value_map);
  if (l.color_map) kv.emplace_back("color_map", *l.color_map);
  if (l.blend) kv.emplace_back("blend", *l.blend);
  if (l.opacity) kv.emplace_back("opacity", num(*l.opacity));
  if (l.enabled) kv.emplace_back("enabled", *l.enabled ? "true" : "false");
  if (l.extend) kv.emplace_back("extend", num(*l.extend));
  if (l.flow) {
    y += "  - {";
    for (size_t i = 0; i < kv.size(); ++i) y += (i ? ", " : " ") + kv[i].first + ": " + kv[i].second;
    y += " }\n";
  } else {
    for (size_t i = 0; i < kv.size(); ++i) y += (i ? "    " : "  - ") + kv[i].first + ": " + kv[i].second + "\n";
  }
}

bool has_distance_op(const Expr& e) {
  if (e.kind == Expr::Kind::Contour || e.kind == Expr::Kind::Outside || e.kind == Expr::Kind::Sculpt) return true;
  return std::any_of(e.args.begin(), e.args.end(), has_distance_op);
}

}  // namespace

const MapDef* StyleModel::find_map(const std::string& n) const {
  for (const MapDef& m : maps)
    if (m.name == n) return &m;
  return nullptr;
}

const NoiseDef* StyleModel::find_noise(const std::string& n) const {
  for (const NoiseDef& x : noises)
    if (x.name == n) return &x;
  return nullptr;
}

std::string to_text(const Expr& e) { return expr_text(e); }

std::string to_yaml(const StyleModel& s) {
  std::string y = "stylc: 1\n";
  if (s.name) y += "name: " + quoted(*s.name) + "\n";
  if (s.description) y += "description: " + quoted(*s.description) + "\n";
  if (!s.lights.empty()) {
    y += "lights:\n";
    for (const Light& l : s.lights) {
      y += "  " + l.name + ": { ";
      if (l.angles) y += "azimuth: " + num(l.azimuth) + ", elevation: " + num(l.elevation);
      else y += "direction: [" + num(l.direction[0]) + ", " + num(l.direction[1]) + ", " + num(l.direction[2]) + "]";
      if (l.intensity) y += ", intensity: " + num(*l.intensity);
      y += " }\n";
    }
  }
  if (!s.params.empty()) {
    y += "params:\n";
    for (const auto& [name, value] : s.params) y += "  " + name + ": " + num(value) + "\n";
  }
  if (!s.maps.empty()) {
    y += "maps:\n";
    for (const MapDef& m : s.maps) write_map(y, m);
  }
  if (!s.noises.empty()) {
    y += "noise:\n";
    for (const NoiseDef& n : s.noises) write_noise(y, n);
  }
  if (s.quality) {
    const Quality& q = *s.quality;
    std::string body;
    if (q.map_resolution) body += "  map_resolution: " + std::to_string(*q.map_resolution) + "\n";
    if (q.atlas_format) body += "  atlas_format: " + *q.atlas_format + "\n";
    if (q.acos) body += "  acos: " + *q.acos + "\n";
    if (q.acos_degree) body += "  acos_degree: " + std::to_string(*q.acos_degree) + "\n";
    if (q.precision) body += "  precision: " + *q.precision + "\n";
    if (q.noise_octaves_max) body += "  noise_octaves_max: " + std::to_string(*q.noise_octaves_max) + "\n";
    if (q.lic_steps_scale) body += "  lic_steps_scale: " + num(*q.lic_steps_scale) + "\n";
    if (q.lic_field) body += "  lic_field: " + *q.lic_field + "\n";
    if (q.noise_subpixel) body += "  noise_subpixel: " + *q.noise_subpixel + "\n";
    if (q.map_filter) body += "  map_filter: " + *q.map_filter + "\n";
    if (q.curvature_stencil) body += "  curvature_stencil: " + *q.curvature_stencil + "\n";
    if (q.curvature_width) body += "  curvature_width: " + std::to_string(*q.curvature_width) + "\n";
    if (q.distance_max) body += "  distance_max: " + num(*q.distance_max) + "\n";
    if (q.distance_passes) body += "  distance_passes: " + *q.distance_passes + "\n";
    if (q.distance_resolution) body += "  distance_resolution: " + *q.distance_resolution + "\n";
    if (q.surface_scale) body += "  surface_scale: " + num(*q.surface_scale) + "\n";
    y += body.empty() ? "quality: {}\n" : "quality:\n" + body;
  }
  y += "layers:\n";
  for (const Layer& l : s.layers) write_layer(y, l);
  return y;
}

bool uses_distance(const StyleModel& s) {
  return std::any_of(s.layers.begin(), s.layers.end(),
                     [](const Layer& l) { return l.extend || has_distance_op(l.behavior); });
}

bool reference_exact(const StyleModel& s) {
  if (!s.quality || s.quality->acos.value_or("exact") != "approx") return true;
  return s.quality->acos_degree.value_or(3) >= 3;
}

}  // namespace stylegen

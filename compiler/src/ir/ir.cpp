// Printing and verifying the IR (stylc/ir.h). The text form is what ir_parse.cpp reads back.
#include <algorithm>
#include "stylc/ir.h"

#include "ir/ir_text.h"
#include "resolve/values.h"

namespace stylc::ir {

std::optional<ParamId> Module::find_param(std::string_view name) const {
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return ParamId(static_cast<uint32_t>(i));
  return std::nullopt;
}

double Module::widest_extend() const {
  double w = 0;
  for (const Layer& l : layers) w = std::max(w, l.extend);
  return w;
}

Module Module::declarations() const {
  Module m;
  m.name = name;
  m.description = description;
  m.quality = quality;
  m.lights = lights;
  m.params = params;
  m.maps = maps;
  m.noises = noises;
  return m;
}

namespace {

template <class T>
std::string name_at(const std::vector<T>& items, int i) {
  return i >= 0 && i < static_cast<int>(items.size()) ? text::name(items[i].name) : "?";
}

std::string ref_name(const Module& m, const Node& n) {
  switch (n.ref_kind()) {
    case RefKind::Light: return name_at(m.lights, n.ref);
    case RefKind::Map: return name_at(m.maps, n.ref);
    case RefKind::Noise: return name_at(m.noises, n.ref);
    case RefKind::None: break;
  }
  return "";
}

void pad_to(std::string& s, size_t column) {
  if (s.size() < column) s.append(column - s.size(), ' ');
  else s += ' ';
}

void end_line(std::string& out, std::string line, const Span& span, bool with_spans) {
  if (with_spans && span.valid()) {
    pad_to(line, 36);
    line += "; " + std::to_string(span.line) + ":" + std::to_string(span.column);
  }
  out += line + '\n';
}

// A value map's texel (v, v, v, 1) is written as v; a colour as (r, g, b, a).
std::string color_text(const Color& c, MapKind kind) {
  if (kind == MapKind::Value && c[0] == c[1] && c[1] == c[2] && c[3] == 1) return format_number(c[0]);
  return "(" + format_number(c[0]) + ", " + format_number(c[1]) + ", " + format_number(c[2]) + ", " +
         format_number(c[3]) + ")";
}

std::string range_text(const PaintOp& p) {
  return "[" + format_number(p.from_param) + ", " + format_number(p.to_param) + "]";
}

std::string map_line(const Map& map) {
  std::string line = "map " + text::name(map.name) + (map.kind == MapKind::Value ? " value " : " color ") +
                     text::kInterpolations[static_cast<int>(map.interpolation)] + " resolution " +
                     std::to_string(map.resolution);
  if (!map.image.empty()) {
    line += " image " + text::quoted(map.image) + " row " + std::to_string(map.row);
  } else {
    line += " stops";
    for (size_t i = 0; i < map.stops.size(); ++i)
      line += (i ? ", " : " ") + format_number(map.stops[i].position) + " " + color_text(map.stops[i].value, map.kind);
  }
  for (const PaintOp& p : map.paint) {
    switch (p.tool) {
      case PaintOp::Tool::Flat: line += " paint flat " + range_text(p) + " " + color_text(p.value, map.kind); break;
      case PaintOp::Tool::Gradient:
        line += " paint gradient " + range_text(p) + " " + color_text(p.from, map.kind) + " " + color_text(p.to, map.kind);
        break;
      case PaintOp::Tool::Blur: line += " paint blur " + range_text(p) + " sigma " + format_number(p.sigma); break;
    }
  }
  return line;
}

std::string noise_line(const Noise& n) {
  std::string line = "noise " + text::name(n.name) + (n.type == Noise::Type::Cellular ? " cellular" : " gradient") +
                     " frequency " + format_number(n.frequency) + " octaves " + std::to_string(n.octaves) +
                     " lacunarity " + format_number(n.lacunarity) + " gain " + format_number(n.gain) + " amplitude " +
                     format_number(n.amplitude) + " regularity " + format_number(n.regularity) + " seed " +
                     std::to_string(n.seed);
  // Only screen is written: object and model print as they did, so their IR text is unchanged.
  if (n.space == Noise::Space::Screen) line += " space screen";
  if (n.lic) {
    line += std::string(" lic ") + (n.lic->field == Lic::Field::Tangent ? "tangent" : "gradient") + " rotate " +
            std::to_string(n.lic->rotate) + " length " + format_number(n.lic->length) + " steps " +
            std::to_string(n.lic->steps);
  }
  return line;
}

}  // namespace

std::string print(const Module& m, bool with_spans) {
  std::string out = "style " + text::quoted(m.name) + "\n";
  if (auto settings = quality_settings(m.quality); !settings.empty()) {
    std::string line = "quality";
    for (const std::string& s : settings) line += " " + s;
    out += line + "\n";
  }
  for (const Light& l : m.lights)
    end_line(out,
             "light " + text::name(l.name) + " direction " + format_number(l.direction[0]) + " " +
                 format_number(l.direction[1]) + " " + format_number(l.direction[2]) + " intensity " +
                 format_number(l.intensity),
             l.span, with_spans);
  for (const Param& p : m.params) end_line(out, "param " + text::name(p.name) + " " + format_number(p.value), p.span, with_spans);
  for (const Map& map : m.maps) end_line(out, map_line(map), map.span, with_spans);
  for (const Noise& n : m.noises) end_line(out, noise_line(n), n.span, with_spans);
  for (NodeId id = 0; id < m.nodes.size(); ++id) {
    const Node& n = m.nodes[id];
    std::string line = "%" + std::to_string(id) + " = " + op_name(n.op);
    std::string sep = " ";
    if (n.op == Op::Const) line += " " + format_number(n.value);
    for (NodeId a : n.args) {
      line += sep + "%" + std::to_string(a);
      sep = ", ";
    }
    std::string ref = ref_name(m, n);
    if (!ref.empty()) line += sep + ref;
    if (n.op == Op::Offset) line += ", scale " + format_number(n.value);
    if (n.op == Op::Outside) line += " width " + format_number(n.value);
    end_line(out, line, n.span, with_spans);
  }
  for (const Layer& l : m.layers) {
    out += "layer " + text::quoted(l.name);
    if (with_spans && l.span.valid()) out += " (" + std::to_string(l.span.line) + ":" + std::to_string(l.span.column) + ")";
    out += ": %" + std::to_string(l.behavior);
    out += " color_map " + (l.color_map >= 0 ? text::map_name(name_at(m.maps, l.color_map)) : std::string("grey"));
    out += std::string(" blend ") + blend_name(l.blend) + " opacity " + format_number(l.opacity);
    if (!l.enabled) out += " disabled";
    if (l.extend > 0) out += " extend " + format_number(l.extend);
    out += '\n';
  }
  return out;
}

namespace {

template <class T>
std::string duplicate_name(const std::vector<T>& items, const char* kind) {
  for (size_t i = 0; i < items.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (items[i].name == items[j].name) return std::string(kind) + " '" + items[i].name + "' declared twice";
  return {};
}

}  // namespace

std::string verify(const Module& m) {
  for (const std::string& dup : {duplicate_name(m.lights, "light"), duplicate_name(m.params, "param"),
                                 duplicate_name(m.maps, "map"), duplicate_name(m.noises, "noise")})
    if (!dup.empty()) return dup;
  for (const Map& map : m.maps) {
    if (map.resolution < 1 || map.resolution > 16384)
      return "map '" + map.name + "': resolution " + std::to_string(map.resolution) + " outside [1, 16384]";
    if (map.image.empty() && map.stops.empty()) return "map '" + map.name + "': no stops and no image";
  }
  for (const Noise& n : m.noises)
    if (n.lic && (n.lic->steps < 1 || !(n.lic->length > 0))) return "noise '" + n.name + "': lic without steps or length";
  auto bad = [](NodeId id, const std::string& what) { return "%" + std::to_string(id) + ": " + what; };
  for (NodeId id = 0; id < m.nodes.size(); ++id) {
    const Node& n = m.nodes[id];
    const OpInfo& info = op_info(n.op);
    for (NodeId a : n.args)
      if (a >= id) return bad(id, "operand %" + std::to_string(a) + " does not precede its user");
    if (n.op == Op::Const && !(n.value >= 0 && n.value <= 1)) return bad(id, "constant outside [0, 1]");
    // Only constants, offsets and `outside` (its width) have a payload: a stray one would keep CSE
    // from merging nodes that print the same.
    if (n.op != Op::Const && n.op != Op::Offset && n.op != Op::Outside && n.value != 0)
      return bad(id, std::string(info.name) + " with a value");
    if (n.op == Op::Outside && !(n.value > 0 && n.value <= 256)) return bad(id, "outside without a width in (0, 256]");
    if (info.param && !m.find_param(info.param))
      return bad(id, std::string(info.name) + " reads param '" + info.param + "', which the module does not declare");
    const size_t max_args = info.max_args < 0 ? SIZE_MAX : static_cast<size_t>(info.max_args);
    if (n.args.size() < static_cast<size_t>(info.min_args) || n.args.size() > max_args)
      return bad(id, std::string(info.name) + " with " + std::to_string(n.args.size()) + " operands");
    size_t refs = 0;
    switch (info.ref) {
      case RefKind::Light: refs = m.lights.size(); break;
      case RefKind::Map: refs = m.maps.size(); break;
      case RefKind::Noise: refs = m.noises.size(); break;
      case RefKind::None:
        if (n.ref != -1) return bad(id, std::string(info.name) + " with a reference");
        break;
    }
    if (info.ref != RefKind::None && (n.ref < 0 || static_cast<size_t>(n.ref) >= refs))
      return bad(id, "reference out of range");
    if (n.op == Op::Map && m.maps[n.ref].kind != MapKind::Value) return bad(id, "map of a color map");
    if (n.op == Op::Offset && m.nodes[n.args[1]].op != Op::Noise && m.nodes[n.args[1]].op != Op::Lic)
      return bad(id, "offset of a non-noise");
    if (n.op == Op::Lic && !m.noises[n.ref].lic) return bad(id, "lic of a noise without lic");
    if (n.op == Op::Lic && n.args.size() != (m.noises[n.ref].lic->field == Lic::Field::Gradient ? 1u : 0u))
      return bad(id, "lic with a guide that does not match its field (gradient: one, tangent: none)");
    if (n.op == Op::Noise && m.noises[n.ref].lic) return bad(id, "plain read of a noise with lic");
  }
  for (const Layer& l : m.layers) {
    if (l.behavior >= m.nodes.size()) return "layer '" + l.name + "': behavior out of range";
    if (l.color_map < -1 || l.color_map >= static_cast<int>(m.maps.size()))
      return "layer '" + l.name + "': color map out of range";
    if (l.color_map >= 0 && m.maps[l.color_map].kind != MapKind::Color)
      return "layer '" + l.name + "': color map '" + m.maps[l.color_map].name + "' is a value map";
    if (!(l.opacity >= 0 && l.opacity <= 1)) return "layer '" + l.name + "': opacity outside [0, 1]";
    if (!(l.extend >= 0 && l.extend <= 256)) return "layer '" + l.name + "': extend outside [0, 256]";
  }
  return {};
}

}  // namespace stylc::ir

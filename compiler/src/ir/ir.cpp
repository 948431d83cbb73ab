#include "ir/ir.h"

#include "resolve/values.h"

namespace stylc::ir {

const char* op_name(Op op) {
  switch (op) {
    case Op::Const: return "const";
    case Op::Diffuse: return "diffuse";
    case Op::Specular: return "specular";
    case Op::Silhouette: return "silhouette";
    case Op::Curvature: return "curvature";
    case Op::Thickness: return "thickness";
    case Op::Noise: return "noise";
    case Op::Multiply: return "multiply";
    case Op::Screen: return "screen";
    case Op::Invert: return "invert";
    case Op::Map: return "map";
    case Op::Offset: return "offset";
    case Op::Lic: return "lic";
  }
  return "?";
}

bool is_commutative(Op op) { return op == Op::Multiply || op == Op::Screen; }

namespace {

std::string ref_name(const Node& n, const Style& style) {
  switch (n.op) {
    case Op::Diffuse:
    case Op::Specular:
      return n.ref >= 0 && n.ref < static_cast<int>(style.lights.size()) ? style.lights[n.ref].name : "?";
    case Op::Map:
      return n.ref >= 0 && n.ref < static_cast<int>(style.maps.size()) ? style.maps[n.ref].name : "?";
    case Op::Noise:
    case Op::Lic:
      return n.ref >= 0 && n.ref < static_cast<int>(style.noises.size()) ? style.noises[n.ref].name : "?";
    default: return "";
  }
}

void pad_to(std::string& s, size_t column) {
  if (s.size() < column) s.append(column - s.size(), ' ');
  else s += ' ';
}

}  // namespace

std::string print(const Module& m, const Style& style, bool with_spans) {
  std::string out;
  for (NodeId id = 0; id < m.nodes.size(); ++id) {
    const Node& n = m.nodes[id];
    std::string line = "%" + std::to_string(id) + " = " + op_name(n.op);
    std::string sep = " ";
    if (n.op == Op::Const) line += " " + format_number(n.value);
    for (NodeId a : n.args) {
      line += sep + "%" + std::to_string(a);
      sep = ", ";
    }
    std::string ref = ref_name(n, style);
    if (!ref.empty()) line += sep + ref;
    if (n.op == Op::Offset) line += ", scale " + format_number(n.value);
    if (with_spans && n.span.valid()) {
      pad_to(line, 36);
      line += "; " + std::to_string(n.span.line) + ":" + std::to_string(n.span.column);
    }
    out += line + '\n';
  }
  for (const Layer& l : m.layers) {
    out += "layer '" + l.name + "'";
    if (with_spans && l.span.valid()) out += " (" + std::to_string(l.span.line) + ":" + std::to_string(l.span.column) + ")";
    out += ": %" + std::to_string(l.behavior);
    out += " color_map " + (l.color_map >= 0 ? style.maps[l.color_map].name : std::string("grey"));
    out += std::string(" blend ") + blend_name(l.blend) + " opacity " + format_number(l.opacity);
    if (!l.enabled) out += " disabled";
    out += '\n';
  }
  return out;
}

std::string verify(const Module& m, const Style& style) {
  auto bad = [](NodeId id, const std::string& what) { return "%" + std::to_string(id) + ": " + what; };
  for (NodeId id = 0; id < m.nodes.size(); ++id) {
    const Node& n = m.nodes[id];
    for (NodeId a : n.args)
      if (a >= id) return bad(id, "operand %" + std::to_string(a) + " does not precede its user");
    size_t want_min = 0, want_max = 0;
    int refs = 0;
    switch (n.op) {
      case Op::Const:
        if (!(n.value >= 0 && n.value <= 1)) return bad(id, "constant outside [0, 1]");
        break;
      case Op::Diffuse:
      case Op::Specular: refs = static_cast<int>(style.lights.size()); break;
      case Op::Noise: refs = static_cast<int>(style.noises.size()); break;
      case Op::Silhouette:
      case Op::Curvature:
      case Op::Thickness: break;
      case Op::Multiply:
      case Op::Screen: want_min = 1; want_max = SIZE_MAX; break;
      case Op::Invert: want_min = want_max = 1; break;
      case Op::Map: want_min = want_max = 1; refs = static_cast<int>(style.maps.size()); break;
      case Op::Offset: want_min = want_max = 2; break;
      case Op::Lic: want_max = 1; refs = static_cast<int>(style.noises.size()); break;
    }
    if (n.args.size() < want_min || n.args.size() > want_max)
      return bad(id, std::string(op_name(n.op)) + " with " + std::to_string(n.args.size()) + " operands");
    if (refs && (n.ref < 0 || n.ref >= refs)) return bad(id, "reference out of range");
    if (n.op == Op::Map && style.maps[n.ref].kind != MapKind::Value) return bad(id, "map of a color map");
    if (n.op == Op::Offset && m.nodes[n.args[1]].op != Op::Noise && m.nodes[n.args[1]].op != Op::Lic)
      return bad(id, "offset of a non-noise");
    if (n.op == Op::Lic && !style.noises[n.ref].lic) return bad(id, "lic of a noise without lic");
  }
  for (const Layer& l : m.layers) {
    if (l.behavior >= m.nodes.size()) return "layer '" + l.name + "': behavior out of range";
    if (l.color_map >= static_cast<int>(style.maps.size())) return "layer '" + l.name + "': color map out of range";
  }
  return {};
}

}  // namespace stylc::ir

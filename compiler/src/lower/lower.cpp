#include "lower/lower.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

using ir::NodeId;
using ir::Op;

// `extend`: the layer's, which `outside` is measured against.
NodeId lower_behavior(ir::Module& m, const Behavior& b, double extend) {
  std::vector<NodeId> args;
  for (const Behavior& a : b.args) args.push_back(lower_behavior(m, a, extend));
  ir::Node n;
  n.span = b.span;
  switch (b.op) {
    case Behavior::Op::Constant: n.op = Op::Const; n.value = b.value; break;
    case Behavior::Op::Parametrization:
      n.op = b.parametrization;
      if (ir::op_info(n.op).ref != ir::RefKind::None) n.ref = b.ref;
      if (n.op == Op::Outside) n.value = extend;
      break;
    case Behavior::Op::Multiply: n.op = Op::Multiply; break;
    case Behavior::Op::Screen: n.op = Op::Screen; break;
    case Behavior::Op::Invert: n.op = Op::Invert; break;
    case Behavior::Op::Map: n.op = Op::Map; n.ref = b.ref; break;
    case Behavior::Op::Offset:
    case Behavior::Op::Texture: {
      // Both read the noise at the pixel; the noise is its own node so two perturbations by one
      // noise evaluate it once after CSE. A noise with `lic` is smeared along the gradient of
      // the expression it perturbs (or along the tangents): that expression is its guide.
      ir::Node d;
      d.span = b.span;
      d.ref = b.ref;
      const auto& lic = m.noises[b.ref].lic;
      d.op = lic ? Op::Lic : Op::Noise;
      if (lic && lic->field == Lic::Field::Gradient) d.args.push_back(args[0]);
      args.push_back(m.add(d));
      if (b.op == Behavior::Op::Offset) {
        n.op = Op::Offset;
        n.value = b.value;
      } else {
        n.op = Op::Multiply;  // texture(a, N) = a * d_N
      }
      break;
    }
  }
  n.args = std::move(args);
  return m.add(std::move(n));
}

}  // namespace

ir::Module lower(const Style& style) {
  ir::Module m;
  // The declarations the back half reads, copied so that the module stands alone (its indices
  // are the style's).
  m.name = style.name;
  m.description = style.description;
  m.quality = style.quality;
  m.lights = style.lights;
  m.maps = style.maps;
  m.noises = style.noises;
  for (size_t i = 0; i < kParamCount; ++i) {
    const Param& p = style.params.at(i);
    const bool flip = i == param_index("curvature_scale") && mutant("lower-flips-curvature");
    m.params.push_back({kParamTable[i].name, (flip ? -1 : 1) * p.value, p.span});
  }
  for (const Layer& l : style.layers) {
    ir::Layer out;
    out.name = l.name;
    out.span = l.span;
    out.behavior = lower_behavior(m, l.behavior, l.extend);
    out.color_map = l.color_map;
    out.blend = l.blend;
    out.opacity = mutant("lower-drops-opacity") ? 1.0 : l.opacity;
    out.enabled = l.enabled || mutant("lower-keeps-disabled");
    out.extend = l.extend;
    m.layers.push_back(std::move(out));
  }
  return m;
}

}  // namespace stylc

// Constant folding and algebraic simplification: products and screens are flattened and their
// constants merged (x * 1 = x, x * 0 = 0, screen(x, 0) = x, screen(x, 1) = 1), double inversions
// cancel, map(constant) becomes the constant the shader would have looked up, and an offset by
// scale 0 is its operand.
#include "transforms/rebuilder.h"
#include "transforms/transform.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

using ir::Node;
using ir::NodeId;
using ir::Op;

NodeId constant(Rebuilder& b, double v, Span span) {
  Node c;
  c.op = Op::Const;
  c.value = v;
  c.span = span;
  return b.add(c);
}

NodeId fold_nary(Rebuilder& b, Node n) {
  const ir::Module& cur = b.current();
  const bool mul = n.op == Op::Multiply;
  // Screen merges constants through their complements: 1 - prod(1 - c).
  double keep = 1;  // product of c (multiply) or of (1 - c) (screen)
  std::vector<NodeId> rest;
  std::vector<NodeId> work(n.args.rbegin(), n.args.rend());
  while (!work.empty()) {
    NodeId a = work.back();
    work.pop_back();
    const Node& an = cur[a];
    if (an.op == n.op) {
      for (auto it = an.args.rbegin(); it != an.args.rend(); ++it) work.push_back(*it);
    } else if (an.op == Op::Const) {
      keep *= mul || mutant("fold-screen-as-product") ? an.value : 1 - an.value;
    } else {
      rest.push_back(a);
    }
  }
  const double c = mul ? keep : 1 - keep;
  const double absorbing = mul ? 0 : 1, neutral = mul ? 1 : 0;
  if (c == absorbing || rest.empty()) return constant(b, c, n.span);
  if (c != neutral) rest.push_back(constant(b, c, n.span));
  if (rest.size() == 1) return rest[0];
  n.args = std::move(rest);
  return b.add(std::move(n));
}

}  // namespace

ir::Module fold_constants(const ir::Module& m, TransformContext& ctx) {
  Rebuilder b(m);
  return b.run([&](Node n) -> NodeId {
    const ir::Module& cur = b.current();
    switch (n.op) {
      case Op::Multiply:
      case Op::Screen: return fold_nary(b, std::move(n));
      case Op::Invert: {
        const Node& a = cur[n.args[0]];
        if (a.op == Op::Const) return constant(b, 1 - a.value, n.span);
        if (a.op == Op::Invert) return a.args[0];
        break;
      }
      case Op::Map: {
        const Node& a = cur[n.args[0]];
        if (a.op != Op::Const) break;
        if (mutant("fold-map-of-constant")) return n.args[0];
        const BakedMap* baked = ctx.maps.baked(n.ref);
        const auto* texels = ctx.maps.quantized(n.ref);
        if (!baked || !texels) break;
        return constant(b, lookup(*texels, baked->filter, a.value)[0], n.span);
      }
      case Op::Offset:
        if (n.value == 0) return n.args[0];
        break;
      default: break;
    }
    return b.add(std::move(n));
  });
}

}  // namespace stylc

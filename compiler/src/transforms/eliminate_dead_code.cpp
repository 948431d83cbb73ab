// Dead code: layers that cannot show (disabled, opacity 0, a color map transparent everywhere,
// or under an opaque layer that reaches as far beyond the silhouette, which source-over makes
// independent of what lies below), then every
// node no remaining layer reaches. Lights, maps and G-buffer inputs of dead code disappear with it,
// since writers declare only what analyze() finds in live nodes.
#include "transforms/rebuilder.h"
#include "transforms/transform.h"
#include "mutants/mutants.h"

namespace stylc {
namespace {

// Alpha of every texel the layer can show, after quantization: all 0 or all 1.
bool color_alpha_is(int map, double alpha, TransformContext& ctx) {
  const auto* texels = ctx.maps.quantized(map);
  if (!texels) return false;
  for (const Color& c : *texels)
    if (c[3] != alpha) return false;
  return true;
}

bool invisible(const ir::Layer& l, TransformContext& ctx) {
  if (mutant("dce-drops-screen-layers") && l.blend == BlendMode::Screen) return true;
  return !l.enabled || l.opacity == 0 || (l.color_map >= 0 && color_alpha_is(l.color_map, 0, ctx));
}

bool opaque(const ir::Layer& l, TransformContext& ctx) {
  return l.blend == BlendMode::Normal && (l.opacity == 1 || mutant("dce-ignores-opacity")) &&
         (l.color_map < 0 || color_alpha_is(l.color_map, 1, ctx));
}

}  // namespace

ir::Module eliminate_dead_code(const ir::Module& m, TransformContext& ctx) {
  ir::Module pruned = m;
  pruned.layers.clear();
  for (const auto& l : m.layers)
    if (!invisible(l, ctx)) pruned.layers.push_back(l);
  // An opaque layer hides the layers below it where it is drawn: on the object, and beyond the
  // silhouette up to its own extend. A lower layer that extends farther still shows there.
  for (size_t i = pruned.layers.size(); i-- > 1;) {
    if (opaque(pruned.layers[i], ctx)) {
      const double reach = pruned.layers[i].extend;
      std::vector<ir::Layer> kept;
      for (size_t j = 0; j < pruned.layers.size(); ++j)
        if (j >= i || pruned.layers[j].extend > reach) kept.push_back(pruned.layers[j]);
      pruned.layers = std::move(kept);
      break;
    }
  }
  std::vector<bool> live(pruned.nodes.size(), false);
  for (const auto& l : pruned.layers) live[l.behavior] = true;
  for (size_t i = pruned.nodes.size(); i-- > 0;)
    if (live[i])
      for (auto a : pruned.nodes[i].args) live[a] = true;
  Rebuilder b(pruned);
  ir::NodeId index = 0;
  return b.run([&](ir::Node n) -> ir::NodeId {
    // Dead nodes map to 0; nothing live refers to them, so the value is never read.
    return live[index++] ? b.add(std::move(n)) : 0;
  });
}

}  // namespace stylc

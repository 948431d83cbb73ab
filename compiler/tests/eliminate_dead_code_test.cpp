#include "transform_test_util.h"

namespace stylc::test {

TEST(EliminateDeadCode, DisabledTransparentAndHiddenLayersGo) {
  PassFixture f(
      "stylc: 1\n"
      "lights: { key: { azimuth: 0, elevation: 0 }, unused: { azimuth: 9, elevation: 9 } }\n"
      "maps:\n"
      "  clear: { stops: [[0, \"#ff000000\"], [1, \"#00ff0000\"]] }\n"
      "  solid: { stops: [[0, \"#000000\"], [1, \"#ffffff\"]] }\n"
      "  glass: { stops: [[0, \"#00000080\"], [1, \"#ffffff80\"]] }\n"
      "layers:\n"
      "  - { name: hidden, behavior: curvature }\n"
      "  - { name: base, behavior: diffuse(key), color_map: solid }\n"
      "  - { name: off, behavior: thickness, enabled: false }\n"
      "  - { name: zero, behavior: specular(unused), opacity: 0 }\n"
      "  - { name: invisible, behavior: silhouette, color_map: clear }\n"
      "  - { name: top, behavior: silhouette, color_map: glass }\n");
  EXPECT_EQ(f.show(eliminate_dead_code(f.lowered.module, f.ctx)),
            "%0 = diffuse key\n"
            "%1 = silhouette\n"
            "layer 'base': %0 color_map solid blend normal opacity 1\n"
            "layer 'top': %1 color_map glass blend normal opacity 1\n");
}

TEST(EliminateDeadCode, TranslucentOrBlendedLayersKeepWhatIsBelow) {
  PassFixture f(
      "stylc: 1\n"
      "layers:\n"
      "  - { name: a, behavior: curvature }\n"
      "  - { name: b, behavior: silhouette, opacity: 0.5 }\n"
      "  - { name: c, behavior: thickness, blend: multiply }\n");
  ir::Module m = eliminate_dead_code(f.lowered.module, f.ctx);
  EXPECT_EQ(m.layers.size(), 3u);
}

TEST(EliminateDeadCode, UnreachableNodesAreRemovedAndIdsStayTopological) {
  PassFixture f(style_with("silhouette"));
  ir::Module m = f.lowered.module;
  ir::Node dead;
  dead.op = ir::Op::Curvature;
  m.nodes.insert(m.nodes.begin(), dead);
  m.layers[0].behavior += 1;
  EXPECT_EQ(f.show(eliminate_dead_code(m, f.ctx)),
            "%0 = silhouette\n"
            "layer 'layer1': %0 color_map grey blend normal opacity 1\n");
}

}  // namespace stylc::test

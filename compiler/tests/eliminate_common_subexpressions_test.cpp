#include "transform_test_util.h"

namespace stylc::test {

TEST(EliminateCommonSubexpressions, OneDiffuseSharedByThreeLayers) {
  PassFixture f(
      "stylc: 1\n"
      "lights: { key: { azimuth: 0, elevation: 0 } }\n"
      "maps: { t: { stops: [[0, 0], [1, 0.5]] } }\n"
      "layers:\n"
      "  - behavior: diffuse(key)\n"
      "  - behavior: map(diffuse(key), t)\n"
      "  - behavior: diffuse * silhouette\n");
  EXPECT_EQ(f.before(),
            "%0 = diffuse key\n"
            "%1 = diffuse key\n"
            "%2 = map %1, t\n"
            "%3 = diffuse key\n"
            "%4 = silhouette\n"
            "%5 = multiply %3, %4\n"
            "layer 'layer1': %0 color_map grey blend normal opacity 1\n"
            "layer 'layer2': %2 color_map grey blend normal opacity 1\n"
            "layer 'layer3': %5 color_map grey blend normal opacity 1\n");
  EXPECT_EQ(f.show(eliminate_common_subexpressions(f.lowered.module)),
            "%0 = diffuse key\n"
            "%1 = map %0, t\n"
            "%2 = silhouette\n"
            "%3 = multiply %0, %2\n"
            "layer 'layer1': %0 color_map grey blend normal opacity 1\n"
            "layer 'layer2': %1 color_map grey blend normal opacity 1\n"
            "layer 'layer3': %3 color_map grey blend normal opacity 1\n");
}

TEST(EliminateCommonSubexpressions, CommutedOperandsAreOneValue) {
  PassFixture f(
      "stylc: 1\n"
      "layers:\n"
      "  - behavior: silhouette * curvature\n"
      "  - behavior: multiply(curvature, silhouette)\n"
      "  - behavior: screen(curvature, silhouette) * screen(silhouette, curvature)\n");
  ir::Module m = eliminate_common_subexpressions(f.lowered.module);
  EXPECT_EQ(m.layers[0].behavior, m.layers[1].behavior);
  const ir::Node& third = m.nodes[m.layers[2].behavior];
  ASSERT_EQ(third.args.size(), 2u);
  EXPECT_EQ(third.args[0], third.args[1]);
  EXPECT_EQ(m.nodes.size(), 5u) << f.show(m);  // silhouette, curvature, multiply, screen, multiply
}

TEST(EliminateCommonSubexpressions, DifferentPayloadsStayApart) {
  PassFixture f(
      "stylc: 1\n"
      "lights: { a: { azimuth: 0, elevation: 0 }, b: { azimuth: 90, elevation: 0 } }\n"
      "layers:\n"
      "  - behavior: diffuse(a) * diffuse(b) * 0.5 * 0.25\n");
  ir::Module m = eliminate_common_subexpressions(f.lowered.module);
  EXPECT_EQ(m.nodes.size(), f.lowered.module.nodes.size());
}

}  // namespace stylc::test

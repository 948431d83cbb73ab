#include "transform_test_util.h"

namespace stylc::test {

TEST(FoldConstants, MultiplyByOneAndMergedConstants) {
  PassFixture f(style_with("diffuse * 1 * (0.5 * silhouette) * 0.5"));
  EXPECT_EQ(f.before(),
            "%0 = diffuse key\n"
            "%1 = const 1\n"
            "%2 = const 0.5\n"
            "%3 = silhouette\n"
            "%4 = multiply %2, %3\n"
            "%5 = const 0.5\n"
            "%6 = multiply %0, %1, %4, %5\n"
            "layer 'layer1': %6 color_map grey blend normal opacity 1\n");
  EXPECT_EQ(f.show(fold_constants(f.lowered.module, f.ctx)),
            "%0 = diffuse key\n"
            "%1 = const 1\n"
            "%2 = const 0.5\n"
            "%3 = silhouette\n"
            "%4 = const 0.5\n"
            "%5 = multiply %3, %4\n"
            "%6 = const 0.5\n"
            "%7 = const 0.25\n"
            "%8 = multiply %0, %3, %7\n"
            "layer 'layer1': %8 color_map grey blend normal opacity 1\n");
}

TEST(FoldConstants, MultiplyByZeroIsZeroAndScreenByOneIsOne) {
  PassFixture f(style_with("screen(diffuse * 0, silhouette, 0) * screen(curvature, 1)"));
  std::string out = f.show(fold_constants(f.lowered.module, f.ctx));
  // diffuse * 0 -> 0; screen(0, silhouette, 0) -> silhouette; screen(curvature, 1) -> 1; s * 1 -> s.
  EXPECT_NE(out.find("layer 'layer1': %3 "), std::string::npos) << out;
  EXPECT_NE(out.find("%3 = silhouette\n"), std::string::npos) << out;
}

TEST(FoldConstants, InversionsCancelAndConstantsInvert) {
  PassFixture f(style_with("invert(invert(silhouette)) * invert(0.25)"));
  std::string out = f.show(fold_constants(f.lowered.module, f.ctx));
  EXPECT_NE(out.find("= const 0.75\n"), std::string::npos) << out;
  EXPECT_NE(out.find("= multiply %0, "), std::string::npos) << out;  // silhouette is %0
}

TEST(FoldConstants, MapOfAConstantIsTheQuantizedLookup) {
  PassFixture f(style_with("map(0.75, toon) * map(0.25, toon) * silhouette"));
  std::string out = f.show(fold_constants(f.lowered.module, f.ctx));
  // toon steps from 0 to 1 at 0.5: 0.75 -> 1, 0.25 -> 0, and the product is 0.
  EXPECT_NE(out.find("layer 'layer1': %"), std::string::npos);
  ir::Module m = fold_constants(f.lowered.module, f.ctx);
  const ir::Node& root = m.nodes[m.layers[0].behavior];
  EXPECT_EQ(root.op, ir::Op::Const);
  EXPECT_EQ(root.value, 0);
}

TEST(FoldConstants, ScreenMergesConstantsThroughComplements) {
  PassFixture f(style_with("screen(0.5, silhouette, 0.5)"));
  ir::Module m = fold_constants(f.lowered.module, f.ctx);
  const ir::Node& root = m.nodes[m.layers[0].behavior];
  ASSERT_EQ(root.op, ir::Op::Screen);
  ASSERT_EQ(root.args.size(), 2u);
  EXPECT_EQ(m.nodes[root.args[1]].value, 0.75);  // 1 - 0.5 * 0.5
}

}  // namespace stylc::test

#include "emit/glsl_writer.h"

#include <gtest/gtest.h>

#include "stylc/spirv.h"
#include "test_util.h"

namespace stylc::test {

TEST(GlslWriter, FloatLiteralsRoundTrip) {
  EXPECT_EQ(glsl_float(1), "1.0");
  EXPECT_EQ(glsl_float(0.5), "0.5");
  EXPECT_EQ(glsl_float(0.1), "0.1");
  EXPECT_EQ(glsl_float(1e-7), "1e-07");
  EXPECT_EQ(glsl_float(0), "0.0");
}

TEST(GlslWriter, LayerBlocksCarryTheirNameAndLine) {
  CompileResult r = compile_text(
      "stylc: 1\n"
      "layers:\n"
      "  - name: rim\n"
      "    behavior: silhouette\n"
      "  - name: lumps\n"
      "    behavior: curvature\n"
      "    blend: overlay\n"
      "    opacity: 0.5\n",
      "styles/x.yaml");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  EXPECT_NE(r.glsl.find("// layer 'rim' (styles/x.yaml:3): normal blend"), std::string::npos) << r.glsl;
  EXPECT_NE(r.glsl.find("// layer 'lumps' (styles/x.yaml:5): overlay blend, opacity 0.5"), std::string::npos);
  EXPECT_NE(r.glsl.find("stylc_blend_overlay(stylc_backdrop(stack)"), std::string::npos);
  // overlay is built from multiply and screen: both come along, once each.
  EXPECT_EQ(r.glsl.find("vec3 stylc_blend_screen("), r.glsl.rfind("vec3 stylc_blend_screen("));
  EXPECT_NE(r.glsl.find("vec3 stylc_blend_multiply("), std::string::npos);
}

TEST(GlslWriter, FirstLayerBlendIsSourceOver) {
  CompileResult r = compile_text("stylc: 1\nlayers:\n  - { behavior: silhouette, blend: multiply }\n");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.glsl.find("stylc_blend_multiply"), std::string::npos);
}

TEST(GlslWriter, IdentifiersFromStyleNamesAreValidGlsl) {
  CompileResult r = compile_text(
      "stylc: 1\n"
      "lights: { rim-light: { azimuth: 0, elevation: 0 }, rim_light: { azimuth: 9, elevation: 0 }, a__b: { direction: [0, 1, 0] } }\n"
      "layers:\n  - behavior: diffuse(rim-light) * diffuse(rim_light) * specular(a__b)\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;  // compiled and validated, so the names are legal
  EXPECT_NE(r.glsl.find("vec4 light_rim_light;"), std::string::npos);
  EXPECT_NE(r.glsl.find("vec4 light_rim_light_2;"), std::string::npos);
  EXPECT_NE(r.glsl.find("vec4 light_a_b;"), std::string::npos);
}

TEST(GlslWriter, StepMapsUseNearestLookups) {
  CompileResult r = compile_text(
      "stylc: 1\nmaps: { bands: { stops: [[0, 0], [0.5, 1]], interpolation: constant } }\n"
      "layers:\n  - behavior: map(silhouette, bands)\n");
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.glsl.find("stylc_map_nearest(0, 256, p0)"), std::string::npos) << r.glsl;
  EXPECT_EQ(r.glsl.find("stylc_map_linear"), std::string::npos);
}

}  // namespace stylc::test

namespace stylc::test {

TEST(GlslWriter, DebugViewsOfEveryNodeCompileWithTheSameBindings) {
  CompileResult r = compile_text(
      "stylc: 1\nlights: { key: { azimuth: 20, elevation: 30 } }\n"
      "maps: { t: { stops: [[0, 0], [1, 1]], interpolation: smooth }, c: { stops: [[0, \"#000000\"], [1, \"#ffffff\"]] } }\n"
      "layers:\n  - { behavior: \"map(diffuse, t) * silhouette\", color_map: c }\n  - behavior: curvature\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  for (ir::NodeId id = 0; id < r.module.nodes.size(); ++id) {
    std::string error;
    auto words = compile_debug_view(r, id, error);
    ASSERT_TRUE(words) << id << ": " << error;
    const std::string text = disassemble_spirv(*words);
    EXPECT_NE(text.find("OpDecorate %g_normal Binding 1"), std::string::npos) << text.substr(0, 2000);
  }
  std::string error;
  EXPECT_FALSE(compile_debug_view(r, 999, error));
}

}  // namespace stylc::test

#include "emit/glsl_writer.h"

#include <gtest/gtest.h>

#include <cstdio>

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
  // Over the grey (opaque) base, the backdrop is the stack's own colour.
  EXPECT_NE(r.glsl.find("stylc_blend_overlay(clamp(stack.rgb, 0.0, 1.0), c1.rgb)"), std::string::npos) << r.glsl;
  // overlay is built from multiply and screen: both come along, once each.
  EXPECT_EQ(r.glsl.find("vec3 stylc_blend_screen("), r.glsl.rfind("vec3 stylc_blend_screen("));
  EXPECT_NE(r.glsl.find("vec3 stylc_blend_multiply("), std::string::npos);
}

// An opaque first layer keeps the stack's alpha at 1: the layers above mix straight colours, the
// output divides by nothing, and the premultiplied compositing functions are not even emitted.
// A first layer that can let the background through keeps them.
TEST(GlslWriter, AnOpaqueBaseLayerDropsTheAlphaCompositing) {
  const char* layers = "  - { behavior: diffuse, color_map: base%s }\n  - { behavior: silhouette, blend: screen, opacity: 0.5 }\n";
  const auto style = [&](const char* base_stops, const char* opacity) {
    char buf[512];
    std::snprintf(buf, sizeof buf, layers, opacity);
    return std::string("stylc: 1\nlights: { key: { azimuth: 10, elevation: 20 } }\nmaps: { base: { stops: ") + base_stops +
           " } }\nlayers:\n" + buf;
  };
  CompileResult opaque = compile_text(style("[[0, \"#203040\"], [1, \"#ffeedd\"]]", ""));
  ASSERT_TRUE(opaque.ok) << opaque.diagnostics_text;
  EXPECT_NE(opaque.glsl.find("stack = vec4(c0.rgb, 1.0);"), std::string::npos) << opaque.glsl;
  EXPECT_NE(opaque.glsl.find("stack.rgb = mix(stack.rgb, stylc_blend_screen(clamp(stack.rgb, 0.0, 1.0), c1.rgb), clamp(c1.a * 0.5, 0.0, 1.0));"),
            std::string::npos) << opaque.glsl;
  EXPECT_NE(opaque.glsl.find("out_color = vec4(clamp(stack.rgb, 0.0, 1.0), 1.0);"), std::string::npos);
  EXPECT_EQ(opaque.glsl.find("stylc_source_over"), std::string::npos);
  EXPECT_EQ(opaque.glsl.find("stylc_output"), std::string::npos);
  // One texel with alpha below 1, or an opacity below 1: the base can show what is under it.
  for (const CompileResult& generic : {compile_text(style("[[0, \"#203040\"], [1, \"#ffeeddfe\"]]", "")),
                                       compile_text(style("[[0, \"#203040\"], [1, \"#ffeedd\"]]", ", opacity: 0.99"))}) {
    ASSERT_TRUE(generic.ok) << generic.diagnostics_text;
    EXPECT_NE(generic.glsl.find("stack = stylc_source_over(stack, c0.rgb"), std::string::npos) << generic.glsl;
    EXPECT_NE(generic.glsl.find("stylc_blend_screen(stylc_backdrop(stack), c1.rgb)"), std::string::npos);
    EXPECT_NE(generic.glsl.find("out_color = stylc_output(stack);"), std::string::npos);
  }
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

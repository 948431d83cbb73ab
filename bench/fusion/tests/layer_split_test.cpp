// The per-layer variant of bench/fusion: splitting a style into one-layer styles and making
// stylc's one-layer shader composite over the previous layer's output. It rewrites generated
// GLSL, so a template change that breaks the rewrite must fail here, not in a benchmark run.
#include <gtest/gtest.h>

#include <stdexcept>
#include <yaml-cpp/yaml.h>

#include "stylc/spirv.h"
#include "layer_split.h"
#include "stylc/compiler.h"

namespace {

using namespace stylbench;

const char* kStyle = R"(stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  rim: { stops: [[0.0, 1.0], [0.45, 0.0], [1.0, 0.0]] }
  cyan: { stops: [[0.0, [0.0, 0.9, 1.0, 0.0]], [1.0, [0.0, 0.9, 1.0, 1.0]]] }
  orange: { stops: [[0.0, "#3a1c0b"], [1.0, "#ff9a3c"]] }
layers:
  - name: base
    behavior: diffuse(key)
    color_map: orange
  - name: edge
    behavior: map(silhouette, rim)
    color_map: cyan
    blend: screen
  - behavior: specular(key)
    blend: add
)";

stylc::CompileResult compile(const std::string& text) {
  stylc::CompileOptions o;
  o.style_path = "split.yaml";
  o.style_text = text;
  o.output_path = "split.glsl";
  return stylc::compile(o);
}

TEST(LayerSplit, NamesEveryLayerBottomToTop) {
  EXPECT_EQ(layer_names(kStyle), (std::vector<std::string>{"base", "edge", "layer3"}));
}

TEST(LayerSplit, RefusesStylesWithDisabledLayers) {
  YAML::Node style = YAML::Load(kStyle);
  style["layers"][1]["enabled"] = false;
  YAML::Emitter out;
  out << style;
  EXPECT_THROW(layer_names(out.c_str()), std::runtime_error);
}

TEST(LayerSplit, KeepsOnlyTheChosenLayer) {
  for (size_t keep = 0; keep < 3; ++keep) {
    const YAML::Node one = YAML::Load(single_layer_style(kStyle, keep));
    for (size_t i = 0; i < 3; ++i) {
      const YAML::Node enabled = one["layers"][i]["enabled"];
      EXPECT_EQ(!enabled || enabled.as<bool>(), i == keep) << "keep " << keep << ", layer " << i;
    }
    const stylc::CompileResult r = compile(single_layer_style(kStyle, keep));
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    EXPECT_EQ(r.module.layers.size(), 1u);
  }
  EXPECT_THROW(single_layer_style(kStyle, 3), std::runtime_error);
}

TEST(LayerSplit, ReadsEachLayersBlendMode) {
  EXPECT_EQ(layer_blend(kStyle, 0), "normal");
  EXPECT_EQ(layer_blend(kStyle, 1), "screen");
  EXPECT_EQ(layer_blend(kStyle, 2), "add");
}

TEST(LayerSplit, StartsTheStackFromThePreviousCompositeAndBlendsOverIt) {
  for (size_t keep = 1; keep < 3; ++keep) {
    const stylc::CompileResult r = compile(single_layer_style(kStyle, keep));
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    const std::string glsl = start_from_previous(r.passes.back().glsl, 7, layer_blend(kStyle, keep));
    EXPECT_NE(glsl.find("binding = 7) uniform sampler2D bench_previous;"), std::string::npos);
    EXPECT_EQ(glsl.find("vec4 stack = vec4(0.0);"), std::string::npos);
    // stylc writes a bottom layer as if over nothing; the rewrite must put the blend back.
    EXPECT_NE(glsl.find("bench_blend_" + layer_blend(kStyle, keep) + "(bench_backdrop(stack)"), std::string::npos);
    std::string log;
    EXPECT_TRUE(stylc::compile_glsl_fragment(glsl, log)) << log << glsl;
  }
}

TEST(LayerSplit, RefusesShadersWithoutTheStackItRewrites) {
  EXPECT_THROW(start_from_previous("#version 450\nvoid main() {}\n", 3, "normal"), std::runtime_error);
  const stylc::CompileResult two = compile(kStyle);  // three layers: more than one compositing call
  ASSERT_TRUE(two.ok) << two.diagnostics_text;
  EXPECT_THROW(start_from_previous(two.passes.back().glsl, 5, "screen"), std::runtime_error);
}

}  // namespace

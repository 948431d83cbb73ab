// --mode forward (docs/forward.md): which prepasses a style gets, what its material samples and
// reads from the vertex stage, and the located refusal when the engine can draw no prepass.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace stylc::test {
namespace {

CompileResult compile_forward(const std::string& yaml, bool prepasses = true) {
  CompileOptions o;
  o.style_path = "test.yaml";
  o.style_text = yaml;
  o.output_path = "/nonexistent/out.glsl";
  o.mode = ShadingMode::Forward;
  o.prepasses = prepasses;
  return compile(o);
}

std::string one_layer(const std::string& behavior, const std::string& quality = "") {
  return "stylc: 1\nlights: { key: { azimuth: 30, elevation: 30 } }\n" + quality + "layers:\n  - name: only\n    behavior: " +
         behavior + "\n";
}

struct Pass {
  std::string name, kind, role;
  std::vector<std::string> inputs, outputs, varyings;
};

std::vector<Pass> passes(const CompileResult& r) {
  std::vector<Pass> out;
  const nlohmann::json manifest = nlohmann::json::parse(r.manifest);
  for (const auto& p : manifest["passes"]) {
    Pass q{p["name"], p["kind"], p["role"], {}, {}, {}};
    for (const auto& i : p["inputs"]) q.inputs.push_back(i["resource"]);
    for (const auto& o : p["outputs"]) q.outputs.push_back(o["name"]);
    for (const auto& v : p.value("varyings", nlohmann::json::array())) q.varyings.push_back(v["name"]);
    out.push_back(q);
  }
  return out;
}

using Names = std::vector<std::string>;

TEST(ForwardMode, ADiffuseStyleIsOneMaterialReadingTheNormalOnly) {
  const CompileResult r = compile_forward(one_layer("diffuse(key)"));
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const auto p = passes(r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind, "mesh");
  EXPECT_EQ(p[0].role, "material");
  EXPECT_EQ(p[0].inputs, Names{"uniforms"});
  EXPECT_EQ(p[0].varyings, Names{"stylc_normal"});
  EXPECT_EQ(nlohmann::json::parse(r.manifest)["gbuffer"], nlohmann::json::array());
  EXPECT_EQ(nlohmann::json::parse(r.manifest)["mode"], "forward");
  // The function an engine pastes, and a main() that fills it from the varyings.
  EXPECT_NE(r.glsl.find("vec4 stylc_shade(StylcSurface s)"), std::string::npos);
  EXPECT_NE(r.glsl.find("StylcSurface(stylc_normal, vec3(0.0), vec3(0.0), 0.0, ivec2(gl_FragCoord.xy))"), std::string::npos);
  EXPECT_EQ(r.glsl.find("texelFetch"), std::string::npos) << "no image to read";
}

TEST(ForwardMode, SpecularAndNoiseReadTheViewAndModelPositions) {
  const CompileResult r = compile_forward(
      "stylc: 1\nlights: { key: { azimuth: 30, elevation: 30 } }\nnoise: { grain: { type: gradient, frequency: 4 } }\n"
      "layers:\n  - behavior: offset(specular(key), grain, 0.2)\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const auto p = passes(r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].varyings, (Names{"stylc_normal", "stylc_model_position", "stylc_view_position"}));
}

TEST(ForwardMode, StencilCurvatureGetsANormalDepthPrepassThatTheMaterialSamples) {
  const CompileResult r = compile_forward(one_layer("curvature"));
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const auto p = passes(r);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "surface");
  EXPECT_EQ(p[0].kind, "mesh");
  EXPECT_EQ(p[0].outputs, (Names{"normal", "depth"}));
  EXPECT_EQ(p[0].varyings, (Names{"stylc_normal", "stylc_view_position"}));
  EXPECT_EQ(p[1].inputs, (Names{"uniforms", "gbuffer:normal", "gbuffer:depth"}));
  EXPECT_EQ(nlohmann::json::parse(r.manifest)["gbuffer"], (nlohmann::json{"normal", "depth"}));
}

TEST(ForwardMode, ThicknessGetsABackFacePrepass) {
  const CompileResult r = compile_forward(one_layer("thickness"));
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const auto p = passes(r);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "back");
  EXPECT_EQ(p[0].outputs, Names{"back_depth"});
  const auto m = nlohmann::json::parse(r.manifest);
  EXPECT_EQ(m["passes"][0]["raster"]["cull"], "front");
  EXPECT_EQ(m["passes"][0]["raster"]["depth_test"], "greater");
  EXPECT_EQ(m["passes"][1]["raster"]["cull"], "back");
  EXPECT_EQ(p[1].inputs, (Names{"uniforms", "gbuffer:back_depth"}));
}

TEST(ForwardMode, LicGetsTheGBufferItsFullScreenPassesRead) {
  const CompileResult r = compile_forward(
      "stylc: 1\nlights: { key: { azimuth: 30, elevation: 30 } }\n"
      "noise: { strokes: { type: gradient, frequency: 40, lic: { field: tangent, length: 12 } } }\n"
      "layers:\n  - behavior: offset(diffuse(key), strokes, 0.5)\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  Names names;
  for (const Pass& p : passes(r)) names.push_back(p.name + ":" + p.kind);
  EXPECT_EQ(names, (Names{"surface:mesh", "pre:fullscreen", "lic0:fullscreen", "material:mesh"}));
  EXPECT_EQ(passes(r)[0].outputs, (Names{"normal", "depth", "position", "tangent"}));
}

TEST(ForwardMode, WithoutPrepassesEachLayerThatNeedsOneIsALocatedError) {
  const std::string style =
      "stylc: 1\nlights: { key: { azimuth: 30, elevation: 30 } }\n"
      "layers:\n"
      "  - name: lit\n    behavior: diffuse(key)\n"
      "  - name: edges\n    behavior: curvature\n    blend: multiply\n"
      "  - name: body\n    behavior: thickness\n    blend: multiply\n";
  const CompileResult r = compile_forward(style, false);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.diagnostics_text.find("test.yaml:6:5: error: layer 'edges' reads curvature"), std::string::npos)
      << r.diagnostics_text;
  EXPECT_NE(r.diagnostics_text.find("note: quality.curvature_estimator: derivatives"), std::string::npos);
  EXPECT_NE(r.diagnostics_text.find("test.yaml:9:5: error: layer 'body' reads thickness"), std::string::npos)
      << r.diagnostics_text;
  EXPECT_EQ(r.diagnostics_text.find("'lit'"), std::string::npos) << "diffuse needs no prepass";
}

TEST(ForwardMode, DerivativeCurvatureNeedsNoPrepassAndReadsTheImageHeightFromAUniform) {
  const CompileResult r =
      compile_forward(one_layer("curvature", "quality: { curvature_estimator: derivatives }\n"), false);
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const auto p = passes(r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].inputs, Names{"uniforms"});
  bool viewport = false;
  const nlohmann::json manifest = nlohmann::json::parse(r.manifest);
  for (const auto& m : manifest["uniforms"]["members"]) viewport = viewport || m["semantic"] == "viewport";
  EXPECT_TRUE(viewport);
  EXPECT_NE(r.glsl.find("dFdx(n.x)"), std::string::npos);
}

TEST(ForwardMode, DeferredDerivativeCurvatureTakesTheDerivativesBeforeTheCoverageReturn) {
  CompileOptions o;
  o.style_path = "test.yaml";
  o.style_text = one_layer("curvature", "quality: { curvature_estimator: derivatives }\n");
  o.output_path = "/nonexistent/out.glsl";
  const CompileResult r = compile(o);
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  // Derivatives are undefined after a non-uniform return.
  const size_t dn = r.glsl.find("vec2 curvature_dn"), ret = r.glsl.find("return; }");
  ASSERT_NE(dn, std::string::npos);
  ASSERT_NE(ret, std::string::npos);
  EXPECT_LT(dn, ret);
  EXPECT_EQ(r.glsl.find("viewport"), std::string::npos) << "a deferred pass measures its G-buffer";
}

}  // namespace
}  // namespace stylc::test

namespace stylc::test {
namespace {

TEST(ForwardMode, MeshCurvatureIsAVaryingInForwardAndAGBufferChannelInDeferred) {
  const std::string style = one_layer("curvature", "quality: { curvature_estimator: mesh }\n");
  const CompileResult forward = compile_forward(style, false);
  ASSERT_TRUE(forward.ok) << forward.diagnostics_text;
  const auto p = passes(forward);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].varyings, (Names{"stylc_normal", "stylc_view_position", "stylc_mean_curvature"}));
  EXPECT_EQ(p[0].inputs, Names{"uniforms"});
  CompileOptions o;
  o.style_path = "test.yaml";
  o.style_text = style;
  o.output_path = "/nonexistent/out.glsl";
  const CompileResult deferred = compile(o);
  ASSERT_TRUE(deferred.ok) << deferred.diagnostics_text;
  const auto m = nlohmann::json::parse(deferred.manifest);
  EXPECT_EQ(m["gbuffer"], (nlohmann::json{"normal", "depth", "mean_curvature"}));
  EXPECT_EQ(deferred.glsl.find("g_depth, q"), std::string::npos) << "no neighbour is read";
  EXPECT_NE(deferred.glsl.find("stylc_curvature_mesh(mean_curvature, depth, u.view, u.curvature_scale)"), std::string::npos);
}

}  // namespace
}  // namespace stylc::test

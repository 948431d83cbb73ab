// --target godot (backend/godot_target.cpp, godot_dialect.cpp): the rewrite of cross-compiled
// GLSL ES into Godot 3's shading language on small inputs, and what the target writes and refuses
// for whole styles. Whether Godot itself accepts every example style's shader is checked by
// running Godot (examples/clients_test.cpp, clients.GodotShaders.*).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "backend/godot_dialect.h"
#include "backend/target.h"
#include "test_util.h"

namespace stylc::test {
namespace {

const char* kEssl = R"(#version 300 es
precision highp float;
precision highp int;

layout(std140) uniform StyleUniforms
{
    vec4 light_key;
    vec4 object;
} u;

uniform highp sampler2D stylc_atlas;

layout(location = 0) out vec4 out_color;
in vec3 stylc_normal;
in vec3 stylc_model_position;

void main()
{
    uvec4 h = uvec4(7u, 2654435769u, 0u, 1u);
    h ^= (h >> uvec4(16u));
    vec3 p = (stylc_model_position - u.object.xyz) * u.object.w;
    float d = dot(stylc_normal, u.light_key.xyz) + float(h.x & 1u) + gl_FragCoord.x * 0.0;
    out_color = vec4(d, p.x, 0.0, 1.0);
}
)";

BlockLayout layout_of(const std::vector<std::string>& names) {
  BlockLayout l;
  for (const std::string& n : names) {
    BlockMember m;
    m.name = n;
    m.type = GlslType::Vec4;
    l.members.push_back(m);
  }
  return l;
}

TEST(GodotDialect, RewritesWhatGodotThreeDoesNotParse) {
  const BlockLayout block = layout_of({"light_key", "object"});
  std::string error;
  const std::string s = to_godot_shader({kEssl, &block}, error);
  ASSERT_FALSE(s.empty()) << error;
  EXPECT_NE(s.find("shader_type spatial;\nrender_mode unshaded, cull_back, depth_draw_alpha_prepass, blend_mix;"),
            std::string::npos) << s;
  // The block's members as plain uniforms, read by name.
  EXPECT_NE(s.find("uniform highp vec4 light_key;\nuniform highp vec4 object;\n"), std::string::npos) << s;
  EXPECT_NE(s.find("(stylc_model_position - object.xyz) * object.w"), std::string::npos) << s;
  EXPECT_EQ(s.find("u."), std::string::npos) << s;
  // Suffixed literals as uint(), one above 2^31 - 1 as the int with the same bits.
  EXPECT_NE(s.find("uvec4(uint(7), uint(-1640531527), uint(0), uint(1))"), std::string::npos) << s;
  EXPECT_FALSE(std::regex_search(s, std::regex("[0-9]u\\b"))) << s;
  // The bitwise compound assignment spelled out.
  EXPECT_NE(s.find("h = h ^ ((h >> uvec4(uint(16))));"), std::string::npos) << s;
  EXPECT_EQ(s.find("^="), std::string::npos) << s;
  // main() as a function of the varyings and the fragment coordinate; fragment() passes Godot's.
  EXPECT_NE(s.find("void stylc_fragment(vec3 stylc_normal, vec3 stylc_model_position, highp vec4 stylc_frag_coord, "
                   "out vec4 out_color)"),
            std::string::npos) << s;
  EXPECT_EQ(s.find("gl_"), std::string::npos) << s;
  EXPECT_NE(s.find("stylc_frag_coord.x"), std::string::npos) << s;
  EXPECT_NE(s.find("varying highp vec3 stylc_vertex_model_position;"), std::string::npos) << s;
  EXPECT_NE(s.find("void vertex() {\n  stylc_vertex_model_position = VERTEX;\n}"), std::string::npos) << s;
  EXPECT_NE(s.find("stylc_fragment(NORMAL, stylc_vertex_model_position, FRAGCOORD, stylc_color);"), std::string::npos) << s;
  EXPECT_NE(s.find("ALBEDO = stylc_display_to_linear(stylc_color.rgb);\n  ALPHA = stylc_color.a;"), std::string::npos);
  EXPECT_EQ(s.find('#'), std::string::npos) << "Godot 3 has no preprocessor";
  EXPECT_EQ(s.find("layout"), std::string::npos) << s;
}

TEST(GodotDialect, RefusesWhatItDoesNotKnow) {
  const BlockLayout block = layout_of({"light_key", "object"});
  const std::string base = kEssl;
  const auto refused = [&](const std::string& essl, const std::string& why) {
    std::string error;
    EXPECT_TRUE(to_godot_shader({essl, &block}, error).empty()) << why;
    EXPECT_NE(error.find(why), std::string::npos) << error;
  };
  refused(std::regex_replace(base, std::regex("void main\\(\\)"), "struct S { float x; };\nvoid main()"), "a global the Godot rewrite");
  refused(std::regex_replace(base, std::regex("gl_FragCoord.x"), "float(gl_FrontFacing)"), "gl_FrontFacing");
  refused(std::regex_replace(base, std::regex("in vec3 stylc_normal;"), "in vec3 stylc_albedo;"), "unknown varying stylc_albedo");
  refused(std::regex_replace(base, std::regex("u.light_key.xyz"), "u.ambient.xyz"), "unknown uniform member u.ambient");
  refused(std::regex_replace(base, std::regex("7u"), "42949672960u"), "unsigned literal out of range");
  std::string error;
  const BlockLayout one = layout_of({"light_key"});
  EXPECT_TRUE(to_godot_shader({kEssl, &one}, error).empty());
  EXPECT_NE(error.find("does not match the pass's resource plan"), std::string::npos) << error;
}

TEST(GodotDialect, EachVaryingHasItsGodotSource) {
  EXPECT_EQ(godot_varying_source("stylc_normal"), "NORMAL");
  EXPECT_EQ(godot_varying_source("stylc_view_position"), "VERTEX");
  EXPECT_EQ(godot_varying_source("stylc_model_position"), "VERTEX in vertex()");
  EXPECT_EQ(godot_varying_source("stylc_mean_curvature"), "UV2.x in vertex()");
  EXPECT_NE(godot_varying_source("stylc_tangent").find("BINORMAL"), std::string::npos);
  EXPECT_EQ(godot_varying_source("stylc_albedo"), "");
}

CompileResult compile_godot(const std::string& style_file, ShadingMode mode = ShadingMode::Forward,
                            const std::vector<std::string>& quality = {}) {
  CompileOptions o;
  o.style_path = std::string(STYLC_SOURCE_DIR) + "/styles/" + style_file;
  o.output_path = "/nonexistent/out.shader";
  o.target = "godot";
  o.mode = mode;
  o.quality.settings = quality;
  return compile(o);
}

TEST(GodotTarget, WritesOneMaterialWithItsNamesAsTheBindingTable) {
  ASSERT_NE(find_backend("godot"), nullptr);
  EXPECT_TRUE(find_backend("godot")->material_only());
  EXPECT_EQ(find_backend("godot")->extension(), ".shader");
  EXPECT_TRUE(target_takes_material_only("godot"));
  EXPECT_FALSE(target_takes_material_only("essl300"));
  const CompileResult r = compile_godot("toon-jitter.yaml");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  ASSERT_EQ(r.passes.size(), 1u);
  const std::string& s = r.passes[0].file;
  EXPECT_EQ(s.find("// Generated by stylc (--target godot)"), 0u) << s;
  EXPECT_NE(s.find("uniform highp vec4 light_key;"), std::string::npos);
  EXPECT_NE(s.find("uniform highp vec4 object;"), std::string::npos);
  EXPECT_NE(s.find("uniform sampler2D stylc_atlas;"), std::string::npos);
  // Flattened: the noise's helper functions and the struct are gone, no macro is left.
  EXPECT_EQ(s.find("struct"), std::string::npos);
  EXPECT_EQ(s.find("#"), std::string::npos);
  EXPECT_EQ(s.find("stylc_shade("), std::string::npos);
  const auto m = nlohmann::json::parse(r.manifest);
  EXPECT_EQ(m["mode"], "forward");
  EXPECT_EQ(m["passes"][0]["language"], "godot");
  EXPECT_EQ(m["passes"][0]["role"], "material");
  EXPECT_EQ(m["passes"][0]["entry_point"], "fragment");
  EXPECT_EQ(m["passes"][0]["varyings"][0]["godot"], "NORMAL");
  EXPECT_EQ(m["passes"][0]["varyings"][1]["godot"], "VERTEX in vertex()");
  for (const auto& b : m["bindings"]) {
    EXPECT_FALSE(b.contains("unit") || b.contains("binding") || b.contains("binding_point")) << b.dump();
    EXPECT_NE(s.find(b["type"] == "uniform_buffer" ? "uniform highp" : "sampler2D " + b["name"].get<std::string>()),
              std::string::npos) << b.dump();
  }
}

TEST(GodotTarget, RefusesDeferredAndEveryLayerThatNeedsAPrepass) {
  const CompileResult deferred = compile_godot("toon.yaml", ShadingMode::Deferred);
  EXPECT_FALSE(deferred.ok);
  EXPECT_NE(deferred.diagnostics_text.find("target 'godot' takes only a forward material"), std::string::npos)
      << deferred.diagnostics_text;
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"woven.yaml", "smears noise by line integral convolution"},
      {"translucent.yaml", "reads thickness"},
      {"edge-light.yaml", "reads curvature from neighbouring pixels"},
  };
  for (const auto& [style, what] : refused) {
    const CompileResult r = compile_godot(style);
    EXPECT_FALSE(r.ok) << style;
    EXPECT_TRUE(std::regex_search(r.diagnostics_text, std::regex("styles/" + style + ":[0-9]+:[0-9]+: error: layer '[a-z_]+' " + what)))
        << r.diagnostics_text;
    EXPECT_NE(r.diagnostics_text.find("which --target godot rules out"), std::string::npos) << r.diagnostics_text;
    EXPECT_TRUE(r.passes.empty() || r.passes[0].file.empty()) << style << ": nothing is written";
  }
  // The estimators that need no prepass are the way out for curvature.
  for (const char* estimator : {"mesh", "derivatives"}) {
    const CompileResult r = compile_godot("edge-light.yaml", ShadingMode::Forward,
                                          {std::string("curvature_estimator=") + estimator});
    EXPECT_TRUE(r.ok) << estimator << "\n" << r.diagnostics_text;
  }
}

}  // namespace
}  // namespace stylc::test

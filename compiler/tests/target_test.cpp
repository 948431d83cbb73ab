// The back ends (backend/target.h): the registry, what each target writes, and the binding
// table the manifest gets from it.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <thread>
#include <nlohmann/json.hpp>

#include "backend/target.h"
#include "stylc/spirv.h"
#include "test_util.h"

namespace stylc::test {
namespace {

CompileResult compile_for(const std::string& target) {
  CompileOptions o;
  o.style_path = "t.yaml";
  o.style_text = style_with("diffuse(key)", "    color_map: warm\n");
  o.output_path = "/nonexistent/out";
  o.target = target;
  return compile(o);
}

TEST(Targets, TheRegistryListsEveryTargetWithItsExtension) {
  EXPECT_EQ(target_names(), (std::vector<std::string>{"glsl", "spirv", "glsl330", "essl300", "hlsl", "msl", "godot"}));
  ASSERT_NE(find_backend("glsl"), nullptr);
  EXPECT_EQ(find_backend("glsl")->extension(), ".glsl");
  EXPECT_EQ(find_backend("spirv")->extension(), ".spv");
  EXPECT_EQ(find_backend("glsl330")->extension(), ".frag");
  EXPECT_EQ(find_backend("essl300")->extension(), ".es.frag");
  EXPECT_EQ(find_backend("hlsl")->extension(), ".hlsl");
  EXPECT_EQ(find_backend("msl")->extension(), ".metal");
  EXPECT_EQ(find_backend("dxil"), nullptr);
}

// Every example style for every cross-compiled target: emit() checks each output as its driver
// would (glslang in OpenGL or ES mode, glslang's HLSL front end and SPIRV-Tools), so a compile
// that succeeds has passed its target's check; MSL is held by goldens (tests/golden/msl).
TEST(Targets, EveryExampleStyleCompilesForEveryTarget) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(STYLC_SOURCE_DIR) + "/styles")) {
    for (const std::string target : {"glsl330", "essl300", "hlsl", "msl"}) {
      CompileOptions o;
      o.style_path = entry.path().string();
      o.output_path = "/nonexistent/" + entry.path().stem().string() + std::string(target_extension(target));
      o.target = target;
      const CompileResult r = compile(o);
      EXPECT_TRUE(r.ok) << entry.path() << " for " << target << ":\n" << r.diagnostics_text;
      for (const PassArtifact& p : r.passes) EXPECT_FALSE(p.file.empty()) << entry.path() << " " << target << " " << p.name;
    }
  }
}

// The binding tables engines read: per target the keys its API binds with, the numbers the
// Vulkan binding numbers (stable across targets, runs and versions), the names the ones the
// source declares (OpenGL binds by name).
TEST(Targets, EachTargetsBindingTableMatchesItsSource) {
  const std::map<std::string, std::pair<std::vector<std::string>, std::vector<std::string>>> keys = {
      // target: (uniform block keys, sampler keys)
      {"glsl330", {{"binding_point"}, {"unit"}}},
      {"essl300", {{"binding_point"}, {"unit"}}},
      {"hlsl", {{"register_b", "space"}, {"register_t", "register_s", "space"}}},
      {"msl", {{"buffer"}, {"texture", "sampler"}}},
  };
  for (const auto& [target, expected] : keys) {
    CompileResult r = compile_for(target);
    ASSERT_TRUE(r.ok) << target << "\n" << r.diagnostics_text;
    const auto m = nlohmann::json::parse(r.manifest);
    EXPECT_EQ(m["passes"][0]["language"], target);
    EXPECT_EQ(m["passes"][0]["entry_point"], target == "msl" ? "main0" : "main");
    ASSERT_EQ(m["bindings"].size(), r.resources.bindings.size());
    const std::string& source = r.passes.back().file;
    for (size_t i = 0; i < r.resources.bindings.size(); ++i) {
      const Binding& b = r.resources.bindings[i];
      const auto& j = m["bindings"][i];
      const bool block = b.type == Binding::Type::UniformBuffer;
      for (const std::string& key : block ? expected.first : expected.second) {
        ASSERT_TRUE(j.contains(key)) << target << " " << j.dump();
        EXPECT_EQ(j[key], key == "space" ? 0 : b.binding) << target << " " << key;
      }
      EXPECT_FALSE(j.contains("set")) << target << ": Vulkan's keys are not this target's";
      // The name an engine looks up is declared in the source.
      const std::string declared = block ? r.resources.uniforms->name : b.glsl_name;
      if (target == "glsl330" || target == "essl300") {
        EXPECT_NE(source.find((block ? "uniform " : "sampler2D ") + declared), std::string::npos) << target << " " << declared;
      }
      if (target == "hlsl") {
        EXPECT_NE(source.find(block ? "register(b" + std::to_string(b.binding) + ", space0)"
                                    : declared + " : register(t" + std::to_string(b.binding) + ", space0)"),
                  std::string::npos) << source;
      }
      if (target == "msl" && !block) {
        EXPECT_NE(source.find(declared + " [[texture(" + std::to_string(b.binding) + ")]]"), std::string::npos) << source;
      }
    }
  }
}

// HLSL's shader model: 6.0 by default, 5.1 on request; the manifest names the profile to compile
// it with, and both compile back through glslang's HLSL front end (emit checks them).
TEST(Targets, HlslShaderModelIsSixByDefaultAndFivePointOneOnRequest) {
  for (const int model : {60, 51}) {
    CompileOptions o;
    o.style_path = std::string(STYLC_SOURCE_DIR) + "/styles/woven.yaml";
    o.output_path = "/nonexistent/w.hlsl";
    o.target = "hlsl";
    if (model == 51) o.target_options.hlsl_shader_model = 51;
    const CompileResult r = compile(o);
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    const auto m = nlohmann::json::parse(r.manifest);
    for (const auto& pass : m["passes"]) EXPECT_EQ(pass["profile"], model == 60 ? "ps_6_0" : "ps_5_1");
  }
  EXPECT_FALSE(nlohmann::json::parse(compile_for("glsl").manifest)["passes"][0].contains("profile"));
}

// A two-dot extension (".es.frag") is the target's whole extension: the siblings are named after
// what comes before it.
TEST(Targets, SiblingsAreNamedAfterTheStemBeforeTheTargetsExtension) {
  CompileOptions o;
  o.style_path = std::string(STYLC_SOURCE_DIR) + "/styles/woven.yaml";
  o.output_path = "/nonexistent/w.es.frag";
  o.target = "essl300";
  const CompileResult r = compile(o);
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  EXPECT_EQ(r.manifest_path, "/nonexistent/w.json");
  EXPECT_EQ(r.atlas_path, "/nonexistent/w.atlas.png");
  std::vector<std::string> paths;
  for (const PassArtifact& p : r.passes) paths.push_back(p.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"/nonexistent/w.pre.es.frag", "/nonexistent/w.lic0.es.frag",
                                             "/nonexistent/w.lic1.es.frag", "/nonexistent/w.es.frag"}));
}

// SPIRV-Cross's defaults are not what an engine wants (HLSL shader model 3.0, MSL 1.2, mediump in
// ESSL): each target sets its own.
TEST(Targets, CrossCompiledTargetsSetTheirOptions) {
  const CompileResult es = compile_for("essl300"), gl = compile_for("glsl330");
  ASSERT_TRUE(es.ok && gl.ok);
  EXPECT_EQ(es.passes.back().file.rfind("#version 300 es\nprecision highp float;\nprecision highp int;\n", 0), 0u)
      << es.passes.back().file.substr(0, 80);
  EXPECT_EQ(gl.passes.back().file.rfind("#version 330\n", 0), 0u);
  // GL 3.3 and ES 3.0 have no layout(binding = N): they bind by name.
  EXPECT_EQ(gl.passes.back().file.find("binding ="), std::string::npos);
  EXPECT_EQ(gl.passes.back().file.find("420pack"), std::string::npos);
  // The checks are real: a source the driver would refuse is reported.
  EXPECT_NE(check_gl_fragment("#version 330\nvoid main() { undeclared = 1.0; }\n", 330, false), "");
  EXPECT_EQ(check_gl_fragment("#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", 300, true), "");
  EXPECT_NE(check_gl_fragment("#version 300 es\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", 300, true), "")
      << "ES needs a float precision";
  EXPECT_NE(check_hlsl_fragment("float4 main() : SV_Target0 { return undeclared; }\n"), "");
  EXPECT_EQ(check_hlsl_fragment("float4 main() : SV_Target0 { return float4(1, 0, 0, 1); }\n"), "");
}

TEST(Targets, GlslWritesTheCheckedSourceAndSpirvTheWords) {
  CompileResult glsl = compile_for("glsl"), spirv = compile_for("spirv");
  ASSERT_TRUE(glsl.ok && spirv.ok) << glsl.diagnostics_text << spirv.diagnostics_text;
  EXPECT_EQ(glsl.passes.back().file, glsl.glsl);
  const std::vector<uint32_t>& words = spirv.passes.back().spirv;
  ASSERT_EQ(spirv.passes.back().file.size(), words.size() * 4);
  EXPECT_EQ(std::memcmp(spirv.passes.back().file.data(), words.data(), words.size() * 4), 0);
  // The same checked pass underneath.
  EXPECT_EQ(glsl.glsl, spirv.glsl);
}

TEST(Targets, TheManifestNamesTheLanguageAndTheVulkanSlots) {
  for (const std::string t : {"glsl", "spirv"}) {
    CompileResult r = compile_for(t);
    ASSERT_TRUE(r.ok) << r.diagnostics_text;
    const auto m = nlohmann::json::parse(r.manifest);
    EXPECT_EQ(m["passes"][0]["language"], t);
    ASSERT_EQ(m["bindings"].size(), r.resources.bindings.size());
    for (size_t i = 0; i < r.resources.bindings.size(); ++i) {
      EXPECT_EQ(m["bindings"][i]["set"], r.resources.bindings[i].set);
      EXPECT_EQ(m["bindings"][i]["binding"], r.resources.bindings[i].binding);
    }
  }
}

TEST(Targets, TheManifestKeepsTheStylesNameAndDescriptionThroughTheTransforms) {
  CompileResult r = compile_text("stylc: 1\nname: n\ndescription: what it is\nlayers:\n  - behavior: silhouette * 1\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const auto m = nlohmann::json::parse(r.manifest);
  EXPECT_EQ(m["style"]["name"], "n");
  EXPECT_EQ(m["style"]["description"], "what it is");
}

TEST(Targets, AnUnknownTargetIsAnError) {
  CompileResult r = compile_for("dxil");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.diagnostics_text.find("unknown target 'dxil'"), std::string::npos) << r.diagnostics_text;
}

}  // namespace
}  // namespace stylc::test

namespace stylc::test {
namespace {

// stylc --out-dir compiles on all cores: compile() from several threads at once gives what it
// gives alone.
TEST(Compile, ConcurrentCompilesGiveTheSerialResults) {
  const std::vector<std::string> styles = {"toon", "woven", "edge-light", "cross-hatching", "gooch", "glints"};
  auto one = [](const std::string& name) {
    CompileOptions o;
    o.style_path = std::string(STYLC_SOURCE_DIR) + "/styles/" + name + ".yaml";
    o.output_path = "/nonexistent/" + name + ".spv";
    o.target = "spirv";
    CompileResult r = compile(o);
    std::string all = r.manifest;
    for (const PassArtifact& p : r.passes) all += p.file;
    return all;
  };
  std::vector<std::string> serial, parallel(styles.size());
  for (const std::string& s : styles) serial.push_back(one(s));
  std::vector<std::thread> threads;
  for (size_t i = 0; i < styles.size(); ++i) threads.emplace_back([&, i] { parallel[i] = one(styles[i]); });
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < styles.size(); ++i) EXPECT_EQ(parallel[i], serial[i]) << styles[i];
}

}  // namespace
}  // namespace stylc::test

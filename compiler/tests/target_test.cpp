// The back ends (backend/target.h): the registry, what each target writes, and the binding
// table the manifest gets from it.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <nlohmann/json.hpp>

#include "backend/target.h"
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
  EXPECT_EQ(target_names(), (std::vector<std::string>{"glsl", "spirv"}));
  ASSERT_NE(find_backend("glsl"), nullptr);
  EXPECT_EQ(find_backend("glsl")->extension(), ".glsl");
  EXPECT_EQ(find_backend("spirv")->extension(), ".spv");
  EXPECT_EQ(find_backend("hlsl"), nullptr);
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
  CompileResult r = compile_for("msl");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.diagnostics_text.find("unknown target 'msl'"), std::string::npos) << r.diagnostics_text;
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

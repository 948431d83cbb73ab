// "A style pays only for what it uses": the G-buffer inputs, uniforms, atlas rows and shader code
// of a compiled style, checked on the manifest and on the SPIR-V.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "stylc/spirv.h"
#include "test_util.h"

namespace stylc::test {
namespace {

nlohmann::json manifest_of(const CompileResult& r) { return nlohmann::json::parse(r.manifest); }

std::vector<std::string> gbuffer_of(const CompileResult& r) {
  return manifest_of(r)["gbuffer"].get<std::vector<std::string>>();
}

const char* kToon =
    "stylc: 1\n"
    "lights: { key: { azimuth: 35, elevation: 40 }, fill: { azimuth: -90, elevation: 10 } }\n"
    "params: { curvature_scale: 4, thickness_range: 2 }\n"
    "maps:\n"
    "  toon: { stops: [[0, 0], [0.5, 0], [0.5, 1], [1, 1]] }\n"
    "  unused: { stops: [[0, 1], [1, 0]] }\n"
    "  warm: { stops: [[0, \"#202040\"], [1, \"#ffc080\"]] }\n"
    "layers:\n"
    "  - { behavior: \"map(diffuse(key), toon)\", color_map: warm }\n"
    "  - { behavior: \"curvature * thickness\", enabled: false }\n";

}  // namespace

TEST(PayForWhatYouUse, DiffuseToonReadsOnlyNormalsAndOneLight) {
  CompileResult r = compile_text(kToon);
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  EXPECT_EQ(gbuffer_of(r), std::vector<std::string>{"normal"});
  auto m = manifest_of(r);
  ASSERT_EQ(m["uniforms"]["members"].size(), 1u);
  EXPECT_EQ(m["uniforms"]["members"][0]["light"], "key");
  EXPECT_EQ(m["atlas"]["rows"].size(), 2u);  // toon and warm; not unused
  EXPECT_EQ(m["passes"].size(), 1u);
  // Nothing of the disabled layer's features reaches the shader.
  for (const char* absent : {"g_depth", "g_position", "g_tangent", "g_back_depth", "curvature", "thickness",
                             "light_fill", "stylc_view_vector", "specular"})
    EXPECT_EQ(r.glsl.find(absent), std::string::npos) << absent;
  const std::string spirv = disassemble_spirv(r.spirv);
  for (const char* absent : {"g_depth", "g_position", "g_tangent", "g_back_depth", "stylc_curvature", "light_fill"})
    EXPECT_EQ(spirv.find(absent), std::string::npos) << absent;
  EXPECT_NE(spirv.find("g_normal"), std::string::npos);
}

TEST(PayForWhatYouUse, EachFeatureBringsExactlyItsInputs) {
  struct Case {
    const char* behavior;
    std::vector<std::string> gbuffer;
    std::vector<std::string> uniforms;
  };
  const std::vector<Case> cases = {
      {"silhouette", {"normal", "depth"}, {"view"}},
      {"specular(fill)", {"normal", "depth"}, {"light_fill", "view"}},
      {"curvature", {"normal", "depth"}, {"curvature_scale"}},
      {"thickness", {"normal", "depth", "back_depth"}, {"thickness_range"}},
      {"0.5", {"normal"}, {}},
  };
  for (const Case& c : cases) {
    std::string yaml = std::string(kToon).substr(0, std::string(kToon).find("layers:")) + "layers:\n  - behavior: \"" +
                       c.behavior + "\"\n";
    CompileResult r = compile_text(yaml);
    ASSERT_TRUE(r.ok) << c.behavior << "\n" << r.diagnostics_text;
    EXPECT_EQ(gbuffer_of(r), c.gbuffer) << c.behavior;
    std::vector<std::string> names;
    auto m = manifest_of(r);
    if (!m["uniforms"].is_null())
      for (const auto& mem : m["uniforms"]["members"]) names.push_back(mem["name"]);
    EXPECT_EQ(names, c.uniforms) << c.behavior;
    EXPECT_TRUE(m["atlas"].is_null()) << c.behavior;  // grey layers need no map
  }
}

TEST(PayForWhatYouUse, ShaderSizeGrowsWithFeaturesUsed) {
  auto size_of = [](const std::string& behavior) {
    CompileResult r = compile_text("stylc: 1\nlights: { key: { azimuth: 0, elevation: 45 } }\nlayers:\n  - behavior: \"" +
                                   behavior + "\"\n");
    EXPECT_TRUE(r.ok) << r.diagnostics_text;
    return spirv_instruction_count(r.spirv);
  };
  const size_t diffuse = size_of("diffuse");
  const size_t two = size_of("diffuse * silhouette");
  const size_t three = size_of("diffuse * silhouette * curvature");
  EXPECT_LT(diffuse, two);
  EXPECT_LT(two, three);
}

TEST(PayForWhatYouUse, RepeatedParametrizationIsComputedOnce) {
  CompileResult r = compile_text(
      "stylc: 1\nlights: { key: { azimuth: 0, elevation: 45 } }\n"
      "maps: { t: { stops: [[0, 0], [1, 0.5]] } }\n"
      "layers:\n  - behavior: diffuse * diffuse(key)\n  - behavior: map(diffuse(), t)\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const std::string spirv = disassemble_spirv(r.spirv);
  size_t calls = 0;
  for (size_t at = spirv.find("OpFunctionCall %float %stylc_diffuse"); at != std::string::npos;
       at = spirv.find("OpFunctionCall %float %stylc_diffuse", at + 1))
    ++calls;
  EXPECT_EQ(calls, 1u) << r.glsl;
}

}  // namespace stylc::test

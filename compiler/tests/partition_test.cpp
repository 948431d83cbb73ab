// Pass partitioning, checked on the manifest: 1 pass without LIC; with LIC a pre-pass, one LIC
// pass per distinct (noise, field, guide), and the style pass.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace stylc::test {
namespace {

const std::string kHead =
    "stylc: 1\nlights: { key: { azimuth: 30, elevation: 30 } }\n"
    "noise:\n"
    "  plain: { type: gradient, frequency: 5 }\n"
    "  strokes: { type: gradient, frequency: 40, lic: { field: gradient, length: 12 } }\n"
    "  hatch: { type: gradient, frequency: 40, lic: { field: gradient, rotate: 90, length: 12 } }\n"
    "  brushed: { type: gradient, frequency: 30, lic: { field: tangent } }\n"
    "layers:\n";

nlohmann::json passes_of(const std::string& layers) {
  CompileResult r = compile_text(kHead + layers);
  EXPECT_TRUE(r.ok) << r.diagnostics_text;
  if (!r.ok) return nlohmann::json::array();
  auto m = nlohmann::json::parse(r.manifest);
  EXPECT_EQ(m["passes"].size(), r.passes.size());
  return m["passes"];
}

std::vector<std::string> names(const nlohmann::json& passes) {
  std::vector<std::string> out;
  for (const auto& p : passes) out.push_back(p["name"]);
  return out;
}

}  // namespace

TEST(Partition, WithoutLicOnePass) {
  auto p = passes_of("  - behavior: offset(diffuse, plain, 0.3)\n");
  EXPECT_EQ(names(p), std::vector<std::string>{"style"});
}

TEST(Partition, OneLicMakesAPrePassALicPassAndTheStylePass) {
  auto p = passes_of("  - behavior: texture(diffuse, strokes)\n");
  EXPECT_EQ(names(p), (std::vector<std::string>{"pre", "lic0", "style"}));
  EXPECT_EQ(p[0]["outputs"].size(), 1u);  // noise and guide packed into one attachment
  EXPECT_EQ(p[1]["inputs"][0]["resource"], "pass:pre0");
  EXPECT_EQ(p[2]["inputs"].back()["resource"], "pass:lic0");
}

TEST(Partition, TwoIdenticalUsesShareOneLicPass) {
  auto p = passes_of("  - behavior: texture(diffuse, strokes)\n  - behavior: offset(diffuse(key), strokes, 0.4)\n    blend: multiply\n");
  EXPECT_EQ(names(p), (std::vector<std::string>{"pre", "lic0", "style"}));
}

TEST(Partition, TwoDifferentLicsGetAPassEach) {
  // Different noises on one guide: one pass each, the guide stored once.
  auto p = passes_of("  - behavior: texture(diffuse, strokes) * texture(diffuse, hatch)\n");
  EXPECT_EQ(names(p), (std::vector<std::string>{"pre", "lic0", "lic1", "style"}));
  // One noise along two guides: two passes, the noise stored once (3 channels, 1 attachment).
  p = passes_of("  - behavior: texture(diffuse, strokes)\n  - behavior: texture(silhouette, strokes)\n    blend: screen\n");
  EXPECT_EQ(names(p), (std::vector<std::string>{"pre", "lic0", "lic1", "style"}));
  EXPECT_EQ(p[0]["outputs"].size(), 1u);
  // Five scalars need two attachments.
  p = passes_of(
      "  - behavior: texture(diffuse, strokes) * texture(silhouette, hatch)\n"
      "  - behavior: texture(specular, strokes) * texture(0.5, brushed)\n    blend: screen\n");
  EXPECT_EQ(p.size(), 6u);  // pre, 4 LICs, style
  EXPECT_EQ(p[0]["outputs"].size(), 2u);
}

TEST(Partition, TangentFieldsNeedTangentsAndNoGuide) {
  CompileResult r = compile_text(kHead + "  - behavior: offset(silhouette, brushed, 0.3)\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  auto m = nlohmann::json::parse(r.manifest);
  const auto gbuffer = m["gbuffer"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(gbuffer.begin(), gbuffer.end(), "tangent"), gbuffer.end());
  EXPECT_NE(std::find(gbuffer.begin(), gbuffer.end(), "position"), gbuffer.end());
  // The LIC pass reads the noise (with the surface key beside it), coverage and tangents; no
  // guide binding, and no depth: the key is the depth.
  std::vector<std::string> inputs;
  for (const auto& in : m["passes"][1]["inputs"]) inputs.push_back(in["resource"]);
  EXPECT_EQ(inputs, (std::vector<std::string>{"pass:pre0", "gbuffer:normal", "gbuffer:tangent"}));
  // Every pass's shader compiled and validated (compile() checks each one).
  for (const auto& pass : r.passes) EXPECT_FALSE(pass.spirv.empty()) << pass.name;
}

// Channel 0 of every pre-pass attachment is the surface key, so that a LIC sample tests the
// surface and reads its noise in one fetch; nothing else lands there.
TEST(Partition, EveryAttachmentStartsWithTheSurfaceKey) {
  CompileResult r = compile_text(kHead + "  - behavior: texture(diffuse, strokes) * texture(diffuse, hatch)\n"
                                 "  - behavior: offset(silhouette, brushed, 0.3)\n    blend: screen\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const PassLayout& layout = r.module.passes;
  ASSERT_GT(layout.channels.size(), 4u);
  for (size_t k = 0; k < layout.channels.size(); ++k)
    EXPECT_EQ(layout.channels[k].kind == PrepassChannel::Kind::Surface, k % 4 == 0) << k;
  for (const LicPass& l : layout.lics) {
    EXPECT_NE(l.noise_channel % 4, 0);
    if (l.guide_channel >= 0) EXPECT_NE(l.guide_channel % 4, 0);
  }
  EXPECT_NE(r.passes[0].glsl.find("uintBitsToFloat(0x7fc00000u)"), std::string::npos) << "uncovered: a NaN key";
}

TEST(Partition, AStyleWithoutLicReadsNoPositionForLicPurposes) {
  CompileResult r = compile_text(kHead + "  - behavior: diffuse\n");
  ASSERT_TRUE(r.ok);
  auto m = nlohmann::json::parse(r.manifest);
  EXPECT_EQ(m["gbuffer"], nlohmann::json::array({"normal"}));
  EXPECT_EQ(m["passes"].size(), 1u);
}

// quality.lic_resolution: half: every LIC pass is drawn at half resolution and writes the
// surface key beside its result; the style pass upsamples against its own depth.
TEST(Partition, AHalfResolutionLicIsUpsampledByTheStylePass) {
  const std::string layers = "  - behavior: texture(diffuse, strokes)\n  - behavior: offset(silhouette, brushed, 0.3)\n    blend: screen\n";
  CompileResult r = compile_text("quality: { lic_resolution: half }\n" + kHead + layers);
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  auto m = nlohmann::json::parse(r.manifest);
  for (const auto& pass : m["passes"]) EXPECT_EQ(pass["resolution"], pass["role"] == "lic" ? "half" : "full") << pass["name"];
  const PassArtifact& style = r.passes.back();
  ASSERT_EQ(style.name, "style");
  // The full height: rows pair from the top on every target (lib/half_rows.glsl).
  EXPECT_NE(style.glsl.find("stylc_lic_upsample(g_lic0, px, depth, textureSize(g_normal, 0).y)"), std::string::npos);
  EXPECT_NE(style.glsl.find("stylc_lic_upsample(g_lic1, px, depth, textureSize(g_normal, 0).y)"), std::string::npos);
  EXPECT_NE(style.glsl.find("uniform sampler2D g_depth;"), std::string::npos) << "the upsample compares depths";
  for (int i = 1; i <= 2; ++i) {
    EXPECT_NE(r.passes[i].glsl.find("ivec2 px = stylc_half_sample(ivec2(gl_FragCoord.xy), textureSize(g_normal, 0).y);"),
              std::string::npos)
        << r.passes[i].name;
    EXPECT_NE(r.passes[i].glsl.find("texelFetch(stylc_lic_noise, px, 0).r, 0.0, 1.0);"), std::string::npos)
        << r.passes[i].name << ": the key in .g";
  }
  // At full resolution the style pass reads the texel itself, and a style without LIC is unchanged.
  CompileResult full = compile_text(kHead + layers);
  ASSERT_TRUE(full.ok);
  EXPECT_EQ(full.passes.back().glsl.find("stylc_lic_upsample"), std::string::npos);
  EXPECT_NE(full.passes.back().glsl.find("texelFetch(g_lic0, px, 0).r"), std::string::npos);
  CompileResult plain = compile_text("quality: { lic_resolution: half }\n" + kHead + "  - behavior: texture(diffuse, plain)\n");
  CompileResult plain_full = compile_text(kHead + "  - behavior: texture(diffuse, plain)\n");
  ASSERT_TRUE(plain.ok && plain_full.ok);
  EXPECT_EQ(plain.spirv, plain_full.spirv);
}

// quality.lic_field: half: one half-resolution field pass per distinct field, between the
// pre-pass and the LIC passes, which read their directions from it instead of the guide.
TEST(Partition, AHalfResolutionFieldIsAPassSharedByTheLicsItGuides) {
  const std::string half = "quality: { lic_field: half }\n";
  CompileResult r = compile_text(half + kHead + "  - behavior: texture(diffuse, strokes) * texture(diffuse, hatch)\n"
                                 "  - behavior: offset(silhouette, brushed, 0.3)\n    blend: screen\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  auto p = nlohmann::json::parse(r.manifest)["passes"];
  // strokes and hatch follow the same guide (hatch turned 90 degrees): one field for both.
  EXPECT_EQ(names(p), (std::vector<std::string>{"pre", "field0", "field1", "lic0", "lic1", "lic2", "style"}));
  for (const auto& pass : p) EXPECT_EQ(pass["resolution"], pass["role"] == "field" ? "half" : "full") << pass["name"];
  auto inputs = [&](size_t i) {
    std::vector<std::string> out;
    for (const auto& in : p[i]["inputs"]) out.push_back(in["resource"]);
    return out;
  };
  EXPECT_EQ(inputs(1), (std::vector<std::string>{"pass:pre0", "gbuffer:normal"}));
  EXPECT_EQ(inputs(2), (std::vector<std::string>{"gbuffer:normal", "gbuffer:tangent"}));
  EXPECT_EQ(inputs(3), (std::vector<std::string>{"pass:pre0", "pass:field0", "gbuffer:normal"}));
  EXPECT_EQ(inputs(4), inputs(3));
  // Channels: key, strokes, the guide, hatch | key, brushed.
  EXPECT_EQ(inputs(5), (std::vector<std::string>{"pass:pre1", "pass:field1", "gbuffer:normal"}));
  for (const auto& pass : r.passes) EXPECT_EQ(pass.half_resolution, pass.kind == "field") << pass.name;
  // The pre-pass stores the guide once, for the field pass; with full fields nothing changes.
  CompileResult full = compile_text(kHead + "  - behavior: texture(diffuse, strokes) * texture(diffuse, hatch)\n");
  ASSERT_TRUE(full.ok);
  EXPECT_EQ(names(nlohmann::json::parse(full.manifest)["passes"]), (std::vector<std::string>{"pre", "lic0", "lic1", "style"}));
}

}  // namespace stylc::test


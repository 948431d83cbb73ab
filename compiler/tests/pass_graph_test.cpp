// The pass graph (passes/pass_graph.h): the passes, their images and resources, for a plain
// style and a LIC style with a half-resolution field.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "analysis/requirements.h"
#include "passes/partition.h"
#include "passes/pass_graph.h"
#include "passes/screen_pass_kind.h"
#include "test_util.h"

namespace stylc::test {
namespace {

std::vector<std::string> resources_of(const PassArtifact& p) {
  std::vector<std::string> out;
  for (const Binding& b : p.resources.bindings) out.push_back(b.resource);
  return out;
}

TEST(PassGraph, AStyleWithoutLicIsTheStylePassAlone) {
  CompileResult r = compile_text(style_with("diffuse(key)", "    color_map: warm\n"));
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const PassRequirements req = pass_requirements(r.module);
  const std::vector<PassArtifact> plans = plan_passes(r.module, req, true);
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].name, "style");
  EXPECT_EQ(plans[0].kind, "style");
  ASSERT_EQ(plans[0].outputs.size(), 1u);
  EXPECT_EQ(plans[0].outputs[0].name, "color");
  EXPECT_EQ(plans[0].outputs[0].format, "rgba8_unorm");
  EXPECT_EQ(resources_of(plans[0]), (std::vector<std::string>{"uniforms", "gbuffer:normal", "atlas"}));
}

TEST(PassGraph, LicPassesReadThePrepassAndTheFieldAndFeedTheStylePass) {
  CompileResult r = compile_text(
      "stylc: 1\nlights: { key: { azimuth: 30, elevation: 30 } }\n"
      "quality: { lic_field: half }\n"
      "noise:\n"
      "  strokes: { type: gradient, frequency: 40, lic: { field: gradient, length: 12 } }\n"
      "  hatch: { type: gradient, frequency: 40, lic: { field: gradient, rotate: 90, length: 12 } }\n"
      "layers:\n"
      "  - behavior: offset(diffuse(key), strokes, 0.5)\n"
      "  - { behavior: \"offset(diffuse(key), hatch, 0.5)\", blend: multiply }\n");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const PassRequirements req = pass_requirements(r.module);
  const std::vector<PassArtifact> plans = plan_passes(r.module, req, false);
  std::vector<std::string> names;
  for (const PassArtifact& p : plans) names.push_back(p.name);
  // One shared field: both LICs follow the gradient of diffuse(key), one turned by 90 degrees.
  EXPECT_EQ(names, (std::vector<std::string>{"pre", "field0", "lic0", "lic1", "style"}));
  EXPECT_TRUE(plans[1].half_resolution);
  EXPECT_FALSE(plans[2].half_resolution);
  EXPECT_EQ(resources_of(plans[1]), (std::vector<std::string>{"pass:pre0", "gbuffer:normal"}));
  EXPECT_EQ(resources_of(plans[2]), (std::vector<std::string>{"pass:pre0", "pass:field0", "gbuffer:normal"}));
  const std::vector<std::string> style = resources_of(plans[4]);
  EXPECT_EQ(std::vector<std::string>(style.end() - 2, style.end()), (std::vector<std::string>{"pass:lic0", "pass:lic1"}));
  // The pre-pass evaluates the guide and the noises at the model-space position.
  EXPECT_TRUE(req.prepass.gbuffer.count(GBuffer::Position));
  EXPECT_TRUE(req.all.gbuffer.count(GBuffer::Position));
  EXPECT_FALSE(req.style.gbuffer.count(GBuffer::Position));
  // The driver produced exactly these passes.
  ASSERT_EQ(r.passes.size(), plans.size());
  for (size_t i = 0; i < plans.size(); ++i) EXPECT_EQ(r.passes[i].name, plans[i].name);
}

// Every screen pass kind's row is complete, its roles are its own, and the twin and the
// independent reference it names exist, so a new kind cannot leave one out.
TEST(PassGraph, EveryScreenPassKindIsCompleteAndNamesFilesThatExist) {
  std::set<std::string> roles{"surface", "prepass", "style", "material"}, names;
  std::vector<std::string> in_order;
  ASSERT_FALSE(screen_pass_kinds().empty());
  for (const ScreenPassKind& k : screen_pass_kinds()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    in_order.push_back(k.name);
    EXPECT_FALSE(k.roles.empty()) << k.name;
    for (const std::string& role : k.roles) {
      EXPECT_TRUE(roles.insert(role).second) << k.name << ": role '" << role << "' is another pass's";
      EXPECT_EQ(screen_pass_kind_of_role(role), &k) << role;
    }
    EXPECT_TRUE(k.partition && k.has_work && k.requirements && k.plan && k.style_images && k.write && k.used_by) << k.name;
    EXPECT_TRUE(k.without_prepass && *k.without_prepass) << k.name;
    EXPECT_TRUE(std::filesystem::is_regular_file(k.twin_file)) << k.name << ": " << k.twin_file;
    EXPECT_TRUE(std::filesystem::is_regular_file(k.independent_reference_file)) << k.name << ": " << k.independent_reference_file;
  }
  EXPECT_EQ(screen_pass_kind_names(), in_order);
  EXPECT_EQ(screen_pass_kind_of_role("style"), nullptr);
}

// A style without screen-pass work plans no pre-pass and no screen pass: each kind's has_work
// gates its passes and the pre-pass exists only for the channels a kind asked for.
TEST(PassGraph, NoKindHasWorkInAStyleWithoutScreenPasses) {
  CompileResult r = compile_text(style_with("diffuse(key)", "    color_map: warm\n"));
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  EXPECT_FALSE(has_screen_passes(r.module.passes));
  EXPECT_TRUE(r.module.passes.channels.empty());
  for (const ScreenPassKind& k : screen_pass_kinds()) EXPECT_FALSE(k.has_work(r.module.passes)) << k.name;
}

}  // namespace
}  // namespace stylc::test

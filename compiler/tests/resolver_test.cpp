#include <gtest/gtest.h>

#include <cmath>

#include "stylc/source.h"
#include "reader/yaml_reader.h"
#include "resolve/resolver.h"
#include "test_util.h"

namespace stylc {
namespace {

std::optional<Style> resolve(const std::string& yaml, Diagnostics& d) {
  Source src("t.yaml", yaml);
  auto root = read_yaml(src, d);
  if (!root) return std::nullopt;
  return resolve_style(src, *root, "t", d);
}

}  // namespace

TEST(Resolver, DefaultsAndLightDirections) {
  Diagnostics d;
  auto s = resolve(
      "stylc: 1\n"
      "lights:\n"
      "  key: { azimuth: 90, elevation: 0 }\n"
      "  top: { azimuth: 10, elevation: 90, intensity: 2 }\n"
      "  v: { direction: [0, 0, 2] }\n"
      "layers:\n"
      "  - behavior: diffuse(key)\n"
      "  - behavior: silhouette\n"
      "    name: rim\n",
      d);
  ASSERT_TRUE(s) << d.format(Source("t.yaml", ""));
  EXPECT_EQ(s->name, "t");
  ASSERT_EQ(s->lights.size(), 3u);
  // Azimuth turns from +Z toward +X; elevation lifts toward +Y.
  EXPECT_NEAR(s->lights[0].direction[0], 1, 1e-12);
  EXPECT_NEAR(s->lights[0].direction[2], 0, 1e-12);
  EXPECT_NEAR(s->lights[1].direction[1], 1, 1e-12);
  EXPECT_EQ(s->lights[1].intensity, 2);
  EXPECT_NEAR(s->lights[2].direction[2], 1, 1e-12);
  EXPECT_EQ(s->params[param_index("curvature_scale")].value, 1);
  EXPECT_EQ(s->params[param_index("thickness_range")].value, 1);
  ASSERT_EQ(s->layers.size(), 2u);
  EXPECT_EQ(s->layers[0].name, "layer1");
  EXPECT_EQ(s->layers[1].name, "rim");
  EXPECT_EQ(s->layers[0].opacity, 1);
  EXPECT_EQ(s->layers[0].blend, BlendMode::Normal);
}

TEST(Resolver, OneLightShorthandAndValueMapAndPerturbOrder) {
  Diagnostics d;
  auto s = resolve(
      "stylc: 1\n"
      "lights: { key: { azimuth: 0, elevation: 0 } }\n"
      "maps: { m: { stops: [[0, 0], [1, 1]] } }\n"
      "noise: { g: { type: gradient }, c: { type: cellular } }\n"
      "layers:\n"
      "  - behavior: diffuse\n"
      "    perturb: [ { offset: { noise: g, scale: 0.3 } }, { texture: { noise: c } } ]\n"
      "    value_map: m\n",
      d);
  ASSERT_TRUE(s);
  const Behavior& b = s->layers[0].behavior;
  // value_map(texture(offset(diffuse, g), c))
  ASSERT_EQ(b.op, Behavior::Op::Map);
  ASSERT_EQ(b.args[0].op, Behavior::Op::Texture);
  EXPECT_EQ(b.args[0].ref, 1);
  ASSERT_EQ(b.args[0].args[0].op, Behavior::Op::Offset);
  EXPECT_EQ(b.args[0].args[0].value, 0.3);
  EXPECT_EQ(b.args[0].args[0].args[0].op, Behavior::Op::Parametrization);
  EXPECT_EQ(b.args[0].args[0].args[0].parametrization, ir::Op::Diffuse);
  EXPECT_EQ(b.args[0].args[0].args[0].ref, 0);
}

TEST(Resolver, ReportsEveryErrorOfAFileInOneRun) {
  Diagnostics d;
  auto s = resolve(
      "stylc: 2\n"
      "bogus: 1\n"
      "maps: { m: { stops: [[0, 0], [1, \"#ffffff\"]] } }\n"
      "layers:\n"
      "  - behavior: silhouette\n"
      "    opacity: -1\n"
      "  - behavior: thickness\n"
      "    enabled: maybe\n",
      d);
  EXPECT_FALSE(s);
  EXPECT_EQ(d.error_count(), 5u) << d.format(Source("t.yaml", ""));
}

TEST(Resolver, KindsOfMapsAreChecked) {
  Diagnostics d;
  auto s = resolve(
      "stylc: 1\n"
      "maps: { v: { stops: [[0, 0]] }, c: { stops: [[0, \"#102030\"]] } }\n"
      "layers:\n"
      "  - { behavior: \"map(silhouette, c)\" }\n"
      "  - { behavior: silhouette, color_map: v }\n"
      "  - { behavior: silhouette, value_map: c }\n",
      d);
  EXPECT_FALSE(s);
  ASSERT_EQ(d.error_count(), 3u);
  EXPECT_EQ(d.all()[0].message, "'c' is a color map; map() takes a value map");
  EXPECT_EQ(d.all()[1].message, "'v' is a value map; 'color_map' needs a color map");
}

TEST(Resolver, NumbersFollowYamlAndRejectNonFinite) {
  Diagnostics d;
  EXPECT_FALSE(resolve("stylc: 1\nparams: { curvature_scale: .nan }\nlayers: [ { behavior: curvature } ]\n", d));
  EXPECT_EQ(d.all().at(0).message, "params.curvature_scale must be a finite number, got '.nan'");
  Diagnostics d2;
  EXPECT_FALSE(resolve("stylc: 1\nlayers: [ { behavior: curvature, opacity: \"0.5\" } ]\n", d2));
  EXPECT_EQ(d2.all().at(0).message, "expected a number for opacity, got a string");
  Diagnostics d3;
  auto s = resolve("stylc: 1\nparams: { curvature_scale: +1e3 }\nlayers: [ { behavior: curvature } ]\n", d3);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->params[param_index("curvature_scale")].value, 1000);
}

TEST(Resolver, QualityKnobsAndMapResolutionDefault) {
  Diagnostics d;
  auto s = resolve(
      "stylc: 1\n"
      "quality: { map_resolution: 64, atlas_format: unorm16, acos: approx, acos_degree: 5 }\n"
      "maps: { a: { stops: [[0, 0]] }, b: { stops: [[0, 0]], resolution: 7 } }\n"
      "layers: [ { behavior: \"map(silhouette, a) * map(silhouette, b)\" } ]\n",
      d);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->maps[0].resolution, 64);
  EXPECT_EQ(s->maps[1].resolution, 7);
  EXPECT_EQ(s->quality.atlas_format, Quality::AtlasFormat::Unorm16);
  EXPECT_EQ(s->quality.acos, Quality::Acos::Approx);
  EXPECT_EQ(s->quality.acos_degree, 5);
}

}  // namespace stylc

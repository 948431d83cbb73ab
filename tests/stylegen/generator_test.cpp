// The generator itself, without the GPU: deterministic, and its fixed-seed sample uses every
// feature of the style format (else the sample would silently test less than it claims).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rewrites.h"
#include "sample.h"
#include "style_generator.h"

namespace stylegen {
namespace {

TEST(Generator, TheSameSeedGivesTheSameStyle) {
  for (uint64_t seed : {0ull, 1ull, 77ull, 123456789ull}) {
    EXPECT_EQ(to_yaml(generate(seed)), to_yaml(generate(seed)));
    EXPECT_EQ(generate_scene(seed).mesh, generate_scene(seed).mesh);
  }
  EXPECT_NE(to_yaml(generate(1)), to_yaml(generate(2)));
}

TEST(Generator, TheSampleUsesEveryFeature) {
  std::string all;
  for (int i = 0; i < kSampleSize; ++i) all += to_yaml(generate(kSampleFirstSeed + static_cast<uint64_t>(i)));
  const std::vector<std::string> features = {
      "azimuth:", "elevation:", "direction:", "intensity:",
      "interpolation: linear", "interpolation: smooth", "interpolation: constant", "tool: flat", "tool: gradient",
      "tool: blur", "resolution:", "\"#", "type: gradient", "type: cellular", "frequency:", "octaves:", "lacunarity:",
      "gain:", "amplitude:", "regularity:", "seed:", "space: screen", "lic:", "field: gradient", "field: tangent", "rotate: 90",
      "rotate: 0", "length:", "steps:", "map_resolution:", "atlas_format: unorm8", "atlas_format: unorm16",
      "atlas_format: float32", "acos: approx", "acos: exact", "acos_degree:", "precision: medium",
      "noise_octaves_max:", "lic_steps_scale:", "lic_field: half", "noise_subpixel: drop",
      "map_filter: nearest", "map_filter: linear", "curvature_stencil: box", "curvature_width: 2", "blend: normal", "blend: multiply", "blend: screen",
      "blend: overlay", "blend: add", "opacity:", "enabled: false", "enabled: true", "value_map:", "perturb:",
      "offset: { noise", "texture: { noise", "color_map:", "diffuse(", "specular(", "silhouette", "curvature",
      "thickness", "multiply(", " * ", "screen(", "invert(", "map(", "offset(", "texture(", "name:",
      "description:", "  - {", "    behavior:", "outside", "sculpt", "extend:", "distance_max:",
      "distance_passes: jfa+1", "distance_passes: 1+jfa", "distance_resolution: half", "surface_scale:"};
  for (const std::string& f : features) EXPECT_NE(all.find(f), std::string::npos) << "no generated style has " << f;
  size_t contour = 0, contour_width = 0;  // "contour" as a behavior, not only in contour_width
  for (size_t at = all.find("contour"); at != std::string::npos; at = all.find("contour", at + 1))
    all.compare(at, 14, "contour_width:") == 0 ? ++contour_width : ++contour;
  EXPECT_GT(contour, 0u) << "no generated style has contour";
  for (const ParamGrammar& p : param_grammar())
    EXPECT_NE(all.find(std::string("  ") + p.name + ": "), std::string::npos) << "no generated style sets " << p.name;
}

TEST(Generator, LicStaysRare) {
  // LIC adds passes and a CPU convolution: the sample keeps it to a few styles.
  int with_lic = 0;
  for (int i = 0; i < kSampleSize; ++i)
    with_lic += to_yaml(generate(kSampleFirstSeed + static_cast<uint64_t>(i))).find("lic:") != std::string::npos;
  EXPECT_GT(with_lic, 0);
  EXPECT_LT(with_lic, kSampleSize / 10);
}

TEST(Generator, DistanceStaysAMinority) {
  // The distance passes cost a style up to 28 passes: they stay a minority of the sample, which
  // still draws them often enough to exercise them.
  int with_distance = 0;
  for (int i = 0; i < kSampleSize; ++i)
    with_distance += uses_distance(generate(kSampleFirstSeed + static_cast<uint64_t>(i)));
  EXPECT_GT(with_distance, 0);
  EXPECT_LT(with_distance, kSampleSize / 5);
}

TEST(Rewrites, EveryKindAppliesInThePairSample) {
  std::string all;
  int unchanged = 0;
  for (int i = 0; i < kPairCount; ++i) {
    const uint64_t seed = kPairFirstSeed + static_cast<uint64_t>(i);
    const StyleModel s = generate(seed);
    const RewrittenStyle r = rewrite(s, seed);
    for (const std::string& a : r.applied) all += a + "\n";
    unchanged += to_yaml(r.style) == to_yaml(s);
  }
  EXPECT_EQ(unchanged, 0) << "every pair should differ in its text";
  for (const char* kind : {"commute:", "identity map around", "identity value_map", "invert(invert(", "split opacity"})
    EXPECT_NE(all.find(kind), std::string::npos) << "no pair applies " << kind;
}

}  // namespace
}  // namespace stylegen

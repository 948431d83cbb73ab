// Style edits that must not change the image (metamorphic pairs), rendered on the GPU.
#include <cmath>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

double max_difference(const FloatImage& a, const FloatImage& b) {
  EXPECT_EQ(a.pixels.size(), b.pixels.size());
  double worst = 0;
  for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(a.pixels[i] - b.pixels[i])));
  return worst;
}

const std::string kHead =
    "stylc: 1\nlights: { key: { azimuth: 35, elevation: 40 }, back: { azimuth: 200, elevation: 10 } }\n"
    "params: { curvature_scale: 0.2 }\n"
    "maps:\n"
    "  warm: { stops: [[0, \"#301810\"], [0.6, \"#c06030\"], [1, \"#ffd0a0\"]] }\n"
    "  identity: { stops: [[0, 0], [1, 1]] }\n"
    "  rim: { stops: [[0, 1], [0.3, 0], [1, 0]], interpolation: smooth }\n"
    "  cyan: { stops: [[0, \"#00ffff00\"], [1, \"#00ffffff\"]] }\n"
    "  ice: { stops: [[0, \"#006080\"], [1, \"#e0ffff\"]] }\n";

void expect_same_image(const std::string& a, const std::string& b, double tolerance) {
  for (const char* mesh : {"builtin:knot", "builtin:torus"}) {
    Rendered ra = render(compile_text(kHead + a), mesh, 96);
    Rendered rb = render(compile_text(kHead + b), mesh, 96);
    EXPECT_LE(max_difference(ra.color, rb.color), tolerance) << mesh << "\n--- a\n" << a << "--- b\n" << b;
  }
}

}  // namespace

class Metamorphic : public GpuTest {};

TEST_F(Metamorphic, ReorderingAMultiplyOrScreen) {
  expect_same_image("layers:\n  - { behavior: \"diffuse(key) * map(silhouette, rim) * curvature\", color_map: warm }\n",
                    "layers:\n  - { behavior: \"multiply(curvature, map(silhouette, rim), diffuse(key))\", color_map: warm }\n",
                    1e-6);
  expect_same_image("layers:\n  - { behavior: \"screen(specular(back), diffuse(key))\", color_map: warm }\n",
                    "layers:\n  - { behavior: \"screen(diffuse(key), specular(back))\", color_map: warm }\n", 1e-6);
}

TEST_F(Metamorphic, AnIdentityValueMap) {
  // The identity map is removed at compile time; with unorm8 at 256 texels it was exact anyway.
  expect_same_image("layers:\n  - { behavior: \"diffuse(key)\", value_map: identity, color_map: warm }\n",
                    "layers:\n  - { behavior: \"diffuse(key)\", color_map: warm }\n", 1e-6);
}

TEST_F(Metamorphic, DoubleInversion) {
  expect_same_image("layers:\n  - { behavior: \"invert(invert(silhouette)) * diffuse(key)\", color_map: warm }\n",
                    "layers:\n  - { behavior: \"silhouette * diffuse(key)\", color_map: warm }\n", 1e-6);
}

TEST_F(Metamorphic, SplittingALayerIntoTwoThatCompositeTheSame) {
  // Source-over twice with alpha a' composites like once with alpha a when (1 - a')^2 = 1 - a:
  // with an opaque colour map, two copies at opacity 0.5 equal one at 0.75.
  expect_same_image(
      "layers:\n  - { behavior: diffuse(key), color_map: warm }\n"
      "  - { behavior: \"map(silhouette, rim)\", color_map: ice, opacity: 0.75 }\n",
      "layers:\n  - { behavior: diffuse(key), color_map: warm }\n"
      "  - { behavior: \"map(silhouette, rim)\", color_map: ice, opacity: 0.5 }\n"
      "  - { behavior: \"map(silhouette, rim)\", color_map: ice, opacity: 0.5 }\n",
      2e-6);
}

TEST_F(Metamorphic, ALayerUnderAnOpaqueOneDoesNotMatter) {
  expect_same_image("layers:\n  - { behavior: curvature }\n  - { behavior: diffuse(key), color_map: warm }\n",
                    "layers:\n  - { behavior: diffuse(key), color_map: warm }\n", 0);
}

}  // namespace stylrun::test

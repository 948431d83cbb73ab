// p exactly 0 and exactly 1 on the GPU: into value maps and colour maps (linear and stepped,
// with hard steps at the very ends), and through multiply, screen, invert and offset. The exact
// ends come from `offset(diffuse, grain, 16)`, which clamps most pixels to exactly 0 or 1 at run
// time (a constant argument would be folded by the compiler and never reach the shader). Every
// pixel is finite and matches the reference; at p = 0 a map reads its first texel, at p = 1 its
// last; the operators give their exact identities there.
#include <cmath>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

constexpr uint32_t kSize = 40;

const std::string kHead = R"yaml(stylc: 1
lights: { key: { direction: [0.5, 0.4, 1] } }
noise: { grain: { type: gradient, frequency: 5, octaves: 2, seed: 17 } }
maps:
  # Hard steps exactly at 0 and 1: the later stop holds there, so 0.3 at 0 and 0.95 at 1.
  lin: { stops: [[0, 0.1], [0, 0.3], [0.5, 0.9], [1, 0.7], [1, 0.95]], resolution: 8 }
  stp: { stops: [[0, 0.2], [0.4, 0.6], [1, 0.8]], interpolation: constant, resolution: 5 }
  clin: { stops: [[0, "#ff000000"], [0, "#20c0407f"], [1, "#4080ffff"], [1, "#c0a020ff"]], resolution: 16 }
  cstp: { stops: [[0, "#102030ff"], [0.5, "#8090a0ff"], [1, "#f0e0d0ff"]], interpolation: constant, resolution: 3 }
layers:
  - behavior: "offset(diffuse, grain, 16)"
)yaml";

FloatImage view(Rendered& r, stylc::ir::NodeId node) {
  std::string error;
  auto spirv = stylc::compile_debug_view(r.compiled, node, error);
  EXPECT_TRUE(spirv) << error;
  return r.renderer->run_with(*spirv, "node view");
}

// The quantized texels of a map, as the atlas (and so the GPU) holds them.
std::vector<stylc::Color> texels(const stylc::CompileResult& c, const std::string& name) {
  int map = -1;
  for (size_t i = 0; i < c.style.maps.size(); ++i)
    if (c.style.maps[i].name == name) map = static_cast<int>(i);
  for (size_t r = 0; r < c.atlas->rows.size(); ++r)
    if (c.atlas->rows[r].map == map) return c.atlas->texels(static_cast<int>(r));
  ADD_FAILURE() << "no atlas row for " << name;
  return {};
}

bool finite(const FloatImage& img) {
  for (float v : img.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

// unorm8 texels read back as floats: within rounding of k / 255.
constexpr double kTexel = 1e-6;

}  // namespace

class HardCasesMaps : public GpuTest {};

TEST_F(HardCasesMaps, ValueMapsReadTheirFirstAndLastTexelAtPExactly0And1) {
  Rendered r = render(compile_text(kHead + "  - { behavior: \"map(offset(diffuse, grain, 16), lin)\", blend: add }\n"
                                           "  - { behavior: \"map(offset(diffuse, grain, 16), stp)\", blend: add }\n"),
                      "builtin:sphere", kSize);
  ASSERT_EQ(r.compiled.module.layers.size(), 3u);
  ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
  ASSERT_TRUE(finite(r.color));
  const FloatImage e = view(r, r.compiled.module.layers[0].behavior);
  const FloatImage lin = view(r, r.compiled.module.layers[1].behavior), stp = view(r, r.compiled.module.layers[2].behavior);
  ASSERT_TRUE(finite(e) && finite(lin) && finite(stp));
  const auto tl = texels(r.compiled, "lin"), ts = texels(r.compiled, "stp");
  ASSERT_EQ(tl.size(), 8u);
  ASSERT_EQ(ts.size(), 5u);
  // The baker applies the later stop of a step at 0 and 1 (the format's rule).
  EXPECT_NEAR(tl.front()[0], 0.3, 0.501 / 255);  // 76.5 / 255 rounds to 77 / 255
  EXPECT_NEAR(tl.back()[0], 0.95, 0.501 / 255);
  int zeros = 0, ones = 0, between = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      if (e.at(x, y, 3) == 0) continue;  // debug views leave the background transparent
      const float p = e.at(x, y, 0);
      ASSERT_GE(p, 0.0f);
      ASSERT_LE(p, 1.0f);
      if (p == 0.0f) {
        ++zeros;
        EXPECT_NEAR(lin.at(x, y, 0), tl.front()[0], kTexel) << x << "," << y;
        EXPECT_NEAR(stp.at(x, y, 0), ts.front()[0], kTexel) << x << "," << y;
      } else if (p == 1.0f) {
        ++ones;
        EXPECT_NEAR(lin.at(x, y, 0), tl.back()[0], kTexel) << x << "," << y;
        EXPECT_NEAR(stp.at(x, y, 0), ts.back()[0], kTexel) << x << "," << y;
      } else {
        ++between;
      }
    }
  EXPECT_GT(zeros, 50);
  EXPECT_GT(ones, 50);
  EXPECT_GT(between, 5);
}

TEST_F(HardCasesMaps, ColorMapsReadTheirFirstAndLastTexelAtPExactly0And1) {
  for (const char* map : {"clin", "cstp"}) {
    SCOPED_TRACE(map);
    // The one layer, normal over transparent black: the output is the looked-up colour itself.
    std::string style = kHead;
    style.replace(style.find("  - behavior"), std::string::npos,
                  std::string("  - { behavior: \"offset(diffuse, grain, 16)\", color_map: ") + map + " }\n");
    Rendered r = render(compile_text(style), "builtin:sphere", kSize);
    ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
    ASSERT_TRUE(finite(r.color));
    const FloatImage e = view(r, r.compiled.module.layers[0].behavior);
    const auto t = texels(r.compiled, map);
    int ends = 0;
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        if (e.at(x, y, 3) == 0) continue;
        const float p = e.at(x, y, 0);
        if (p != 0.0f && p != 1.0f) continue;
        const stylc::Color& want = p == 0.0f ? t.front() : t.back();
        // Straight colour: the alpha as looked up, the RGB after the divide by it (alpha > 0).
        EXPECT_NEAR(r.color.at(x, y, 3), want[3], kTexel) << x << "," << y;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.color.at(x, y, c), want[c], 1e-5) << x << "," << y << " channel " << c;
        ++ends;
      }
    EXPECT_GT(ends, 100);
    if (std::string(map) == "clin") {
      EXPECT_NEAR(t.front()[3], 127 / 255.0, 1e-9) << "the later stop of the step at 0";
    }
  }
}

TEST_F(HardCasesMaps, ExactZeroAndOneThroughMultiplyScreenInvertOffset) {
  const std::string e = "offset(diffuse, grain, 16)";
  Rendered r = render(compile_text(kHead + "  - { behavior: \"multiply(" + e + ", specular)\", blend: add }\n" +
                                   "  - { behavior: \"screen(" + e + ", specular)\", blend: add }\n" +
                                   "  - { behavior: \"invert(" + e + ")\", blend: add }\n" +
                                   "  - { behavior: \"offset(" + e + ", grain, 0.3)\", blend: add }\n" +
                                   "  - { behavior: \"offset(1, grain, 0.3)\", blend: add }\n" +
                                   "  - { behavior: \"offset(0, grain, -0.3)\", blend: add }\n" +
                                   "  - { behavior: \"specular\", blend: add }\n"),
                      "builtin:sphere", kSize);
  ASSERT_EQ(r.compiled.module.layers.size(), 8u);
  ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
  ASSERT_TRUE(finite(r.color));
  std::vector<FloatImage> v;
  for (const auto& l : r.compiled.module.layers) {
    v.push_back(view(r, l.behavior));
    ASSERT_TRUE(finite(v.back()));
  }
  const FloatImage &p = v[0], &mul = v[1], &scr = v[2], &inv = v[3], &off = v[4], &off1 = v[5], &off0 = v[6], &spec = v[7];
  int zeros = 0, ones = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      if (p.at(x, y, 3) == 0) continue;
      const float a = p.at(x, y, 0), s = spec.at(x, y, 0);
      for (const FloatImage* img : {&mul, &scr, &inv, &off, &off1, &off0}) {
        ASSERT_GE(img->at(x, y, 0), 0.0f) << x << "," << y;
        ASSERT_LE(img->at(x, y, 0), 1.0f) << x << "," << y;
      }
      EXPECT_LE(off0.at(x, y, 0), 0.15f + 1e-6f);  // 0 + 0.3 (d - 0.5) <= 0.15, clamped at 0
      EXPECT_GE(off1.at(x, y, 0), 0.85f - 1e-6f);
      if (a == 0.0f) {
        ++zeros;
        EXPECT_EQ(mul.at(x, y, 0), 0.0f);
        EXPECT_NEAR(scr.at(x, y, 0), s, 6e-8);  // 1 - (1 - s): s up to one rounding
        EXPECT_EQ(inv.at(x, y, 0), 1.0f);
        EXPECT_LE(off.at(x, y, 0), 0.15f + 1e-6f);
      } else if (a == 1.0f) {
        ++ones;
        EXPECT_EQ(mul.at(x, y, 0), s);
        EXPECT_EQ(scr.at(x, y, 0), 1.0f);
        EXPECT_EQ(inv.at(x, y, 0), 0.0f);
        EXPECT_GE(off.at(x, y, 0), 0.85f - 1e-6f);
      }
    }
  EXPECT_GT(zeros, 50);
  EXPECT_GT(ones, 50);
}

TEST_F(HardCasesMaps, ConstantZeroAndOneFoldToTheFormulasOnTheGpu) {
  // The compiler folds these; on the GPU the folded forms must equal what the formulas give:
  // x * 1 = screen(x, 0) = invert(invert(x)) = offset(x, N, 0) = x, x * 0 = 0, screen(x, 1) = 1.
  Rendered r = render(compile_text(kHead + "  - { behavior: \"diffuse\", blend: add }\n"
                                           "  - { behavior: \"multiply(diffuse, 1)\", blend: add }\n"
                                           "  - { behavior: \"screen(diffuse, 0)\", blend: add }\n"
                                           "  - { behavior: \"invert(invert(diffuse))\", blend: add }\n"
                                           "  - { behavior: \"offset(diffuse, grain, 0)\", blend: add }\n"
                                           "  - { behavior: \"multiply(diffuse, 0)\", blend: multiply }\n"
                                           "  - { behavior: \"screen(diffuse, 1)\", blend: multiply }\n"
                                           "  - { behavior: \"invert(1)\", blend: screen }\n"
                                           "  - { behavior: \"invert(0)\", blend: multiply }\n"),
                      "builtin:sphere", kSize);
  ASSERT_EQ(r.compiled.module.layers.size(), 10u);
  ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
  ASSERT_TRUE(finite(r.color));
  std::vector<FloatImage> v;
  for (const auto& l : r.compiled.module.layers) v.push_back(view(r, l.behavior));
  const double expected_const[] = {0, 1, 0, 1};  // multiply(x, 0), screen(x, 1), invert(1), invert(0)
  int covered = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      if (v[1].at(x, y, 3) == 0) continue;
      ++covered;
      for (int i = 2; i <= 5; ++i) EXPECT_EQ(v[i].at(x, y, 0), v[1].at(x, y, 0)) << "layer " << i << " at " << x << "," << y;
      for (int i = 6; i <= 9; ++i) EXPECT_EQ(v[i].at(x, y, 0), expected_const[i - 6]) << "layer " << i;
    }
  EXPECT_GT(covered, 500);
}

}  // namespace stylrun::test

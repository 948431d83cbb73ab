// Alpha exactly 0 and exactly 1 in every blend mode, over a transparent and an opaque backdrop,
// on the sphere: colour-map alpha from a map with a hard alpha step (0 below 0.5, 1 above), and
// layer opacity 0 and 1. Every pixel is finite and matches the reference; an alpha-0 layer leaves
// the stack bit for bit as it was; alpha 1 over a transparent backdrop gives the layer's own
// colour whatever the mode (W3C: B only acts where the backdrop has alpha).
#include <cmath>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

constexpr uint32_t kSize = 32;
const char* kModes[] = {"normal", "multiply", "screen", "overlay", "add"};

// Two lights a quarter turn apart split the sphere into four regions: the bottom layer is opaque
// where diffuse(a) > 0.5 and transparent elsewhere, the top layer likewise with diffuse(b). The
// RGB of the transparent halves is not black, so a composite that ignored alpha would show it;
// the opaque halves' colours cross 0.5, so overlay takes both of its branches.
const std::string kHead = R"yaml(stylc: 1
lights:
  a: { direction: [-1, 0.2, 0.6] }
  b: { direction: [0.3, 1, 0.5] }
maps:
  bottom: { stops: [[0, "#20406000"], [0.5, "#20406000"], [0.5, "#2040a0ff"], [1, "#e0c060ff"]] }
  top: { stops: [[0, "#e03a7c00"], [0.5, "#e03a7c00"], [0.5, "#30d0a0ff"], [1, "#f08010ff"]] }
layers:
  - { behavior: "diffuse(a)", color_map: bottom }
)yaml";

std::string top_layer(const std::string& mode, const std::string& extra = "") {
  return "  - { behavior: \"diffuse(b)\", color_map: top, blend: " + mode + extra + " }\n";
}

struct Frame {
  Rendered r;
  ReferenceImage ref;
  GBufferImages g;
};

Frame render_style(const std::string& yaml) {
  Frame f{render(compile_text(yaml), "builtin:sphere", kSize), {}, {}};
  f.g = read_gbuffer(f.r.renderer->gbuffer());
  f.ref = evaluate_reference(f.r.compiled, f.g, reference_uniforms(f.r.compiled.style, f.r.frame));
  return f;
}

uint8_t to_8bit(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); }

}  // namespace

class HardCasesBlend : public GpuTest {};

TEST_F(HardCasesBlend, AlphaZeroAndOneFromTheColorMapInEveryModeOverBothBackdrops) {
  Frame base = render_style(kHead);
  Frame normal = render_style(kHead + top_layer("normal", ", opacity: 1"));
  for (const char* mode : kModes) {
    SCOPED_TRACE(mode);
    Frame f = render_style(kHead + top_layer(mode, ", opacity: 1"));
    ASSERT_EQ(f.r.compiled.module.layers.size(), 2u) << "both layers must reach the shader";
    ValidationReport report = validate(*f.r.renderer, f.r.compiled, f.r.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
    int regions[2][2] = {{0, 0}, {0, 0}};  // [bottom opaque][top opaque]
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(f.r.color.at(x, y, c))) << x << "," << y;
        if (!f.g.covered(x, y)) continue;
        const size_t p = f.g.pixel(x, y);
        // Clear of the one texel (1/255) where the linear map ramps across its alpha step.
        const double da = f.ref.behaviors[0][p], db = f.ref.behaviors[1][p];
        if (std::abs(da - 0.5) < 0.01 || std::abs(db - 0.5) < 0.01) continue;
        const bool bottom = da > 0.5, top = db > 0.5;
        ++regions[bottom][top];
        for (int c = 0; c < 4; ++c) {
          const float v = f.r.color.at(x, y, c);
          if (!top) {
            // Alpha 0: exactly the stack below, not only within 8 bits (0 * finite is 0).
            EXPECT_EQ(v, base.r.color.at(x, y, c)) << x << "," << y << " channel " << c;
            EXPECT_EQ(to_8bit(v), to_8bit(base.r.color.at(x, y, c)));
          } else if (!bottom) {
            // Alpha 1 over transparent black: the layer's colour, the same in every mode.
            EXPECT_EQ(v, normal.r.color.at(x, y, c)) << x << "," << y << " channel " << c;
          }
        }
        if (!top && !bottom) {
          EXPECT_EQ(f.r.color.at(x, y, 3), 0.0f) << "nothing opaque: transparent";
        } else {
          EXPECT_EQ(f.r.color.at(x, y, 3), 1.0f) << x << "," << y;
        }
      }
    }
    // Every combination of backdrop and layer alpha was seen.
    for (int b = 0; b < 2; ++b)
      for (int t = 0; t < 2; ++t) EXPECT_GT(regions[b][t], 5) << "bottom opaque " << b << ", top opaque " << t;
  }
}

TEST_F(HardCasesBlend, OpacityZeroLayersInEveryModeLeaveTheStackBitForBit) {
  // An opaque grey bottom, so the backdrop is opaque everywhere; then a layer of opacity 0 (and
  // one whose colour map is transparent everywhere) in each mode, under and over a visible layer.
  const std::string head = R"yaml(stylc: 1
lights: { key: { direction: [0.4, 0.5, 1] } }
maps:
  warm: { stops: [[0, "#402010"], [1, "#ffd080"]] }
  clear: { stops: [[0, "#ff000000"], [1, "#00ffff00"]] }
  half: { stops: [[0, "#3060ff80"], [1, "#ff6030ff"]] }
layers:
  - { behavior: "diffuse", color_map: warm }
)yaml";
  const std::string visible = "  - { behavior: \"silhouette\", color_map: half, blend: overlay }\n";
  Frame plain = render_style(head + visible);
  for (const char* mode : kModes) {
    SCOPED_TRACE(mode);
    const std::string m = mode;
    const std::string hidden = "  - { behavior: \"specular\", blend: " + m + ", opacity: 0 }\n" +
                               "  - { behavior: \"curvature\", color_map: clear, blend: " + m + " }\n";
    Frame f = render_style(head + hidden + visible + hidden);
    // The compiler drops them (dead-code elimination), so the images can be identical.
    EXPECT_EQ(f.r.compiled.module.layers.size(), plain.r.compiled.module.layers.size());
    ValidationReport report = validate(*f.r.renderer, f.r.compiled, f.r.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
    ASSERT_EQ(f.r.color.pixels.size(), plain.r.color.pixels.size());
    for (size_t i = 0; i < f.r.color.pixels.size(); ++i) {
      ASSERT_TRUE(std::isfinite(f.r.color.pixels[i]));
      ASSERT_EQ(to_8bit(f.r.color.pixels[i]), to_8bit(plain.r.color.pixels[i])) << "value " << i;
    }
  }
}

TEST_F(HardCasesBlend, OpacityOneInEveryModeOverAnOpaqueBackdropMatchesTheReference) {
  // Opacity exactly 1 on a grey layer (alpha 1 everywhere) over an opaque backdrop: the result is
  // B(Cb, Cs) itself, which the reference computes from the format's formulas.
  const std::string head = R"yaml(stylc: 1
lights: { key: { direction: [0.4, 0.5, 1] } }
maps:
  warm: { stops: [[0, "#402010"], [1, "#ffd080"]] }
layers:
  - { behavior: "diffuse", color_map: warm }
)yaml";
  for (const char* mode : kModes) {
    SCOPED_TRACE(mode);
    Frame f = render_style(head + "  - { behavior: \"silhouette\", blend: " + mode + ", opacity: 1 }\n");
    ValidationReport report = validate(*f.r.renderer, f.r.compiled, f.r.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(f.r.color.at(x, y, c)));
        if (f.g.covered(x, y)) {
          EXPECT_EQ(f.r.color.at(x, y, 3), 1.0f);
        }
      }
  }
}

}  // namespace stylrun::test

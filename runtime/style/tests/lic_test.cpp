// LIC on the GPU, through the runtime's pass chain: a constant image stays constant, a flat
// guide leaves the noise unsmeared, nothing leaks in across the silhouette, and the smeared
// image matches the CPU reference.
#include <cmath>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

const std::string kHead = "stylc: 1\nlights: { key: { azimuth: 60, elevation: 30 } }\nnoise:\n";

struct Lic {
  Rendered r;
  FloatImage pre, lic, normal;
  int channel = 0;  // the noise's channel in pre (channel 0 is the surface key)
};

Lic render_lic(const std::string& noise, const std::string& behavior, uint32_t size = 96) {
  Lic l{render(compile_text(kHead + "  n: " + noise + "\nlayers:\n  - behavior: \"" + behavior + "\"\n"), "builtin:knot", size), {}, {}, {}};
  l.pre = l.r.renderer->read_output("pre0");
  l.lic = l.r.renderer->read_output("lic0");
  l.normal = l.r.renderer->gbuffer().read_back(GBufferChannel::normal);
  l.channel = l.r.compiled.module.passes.lics.at(0).noise_channel;
  return l;
}

}  // namespace

class LicPasses : public GpuTest {};

TEST_F(LicPasses, AConstantImageStaysConstant) {
  // Amplitude 0: the noise is exactly 0.5 everywhere.
  Lic l = render_lic("{ type: gradient, frequency: 30, amplitude: 0, lic: { field: gradient, length: 20 } }", "texture(diffuse, n)");
  int covered = 0;
  for (uint32_t y = 0; y < l.lic.height; ++y)
    for (uint32_t x = 0; x < l.lic.width; ++x)
      if (l.normal.at(x, y, 3) > 0.5f) {
        ASSERT_NEAR(l.lic.at(x, y, 0), 0.5f, 1e-6f) << x << "," << y;
        ++covered;
      }
  EXPECT_GT(covered, 1000);
}

TEST_F(LicPasses, AFlatGuideLeavesTheNoiseUnsmeared) {
  // texture(0.7, n): the guide is the constant 0.7, whose gradient is zero everywhere.
  Lic l = render_lic("{ type: gradient, frequency: 30, lic: { field: gradient, length: 20 } }", "texture(0.7, n)");
  for (uint32_t y = 0; y < l.lic.height; ++y)
    for (uint32_t x = 0; x < l.lic.width; ++x)
      if (l.normal.at(x, y, 3) > 0.5f) {
        ASSERT_TRUE(std::isfinite(l.lic.at(x, y, 0)));
        ASSERT_EQ(l.lic.at(x, y, 0), l.pre.at(x, y, l.channel)) << x << "," << y;
      }
}

TEST_F(LicPasses, NothingLeaksInAcrossTheSilhouette) {
  // Noise in [0.4, 0.6] on the object; the pre-pass holds 0 on the background. A streak that
  // crossed the silhouette would pull values toward 0.
  Lic l = render_lic("{ type: gradient, frequency: 25, amplitude: 0.2, lic: { field: gradient, rotate: 90, length: 30, steps: 16 } }",
                     "texture(silhouette, n)");
  float lo = 1, hi = 0, smeared_lo = 1;
  for (uint32_t y = 0; y < l.lic.height; ++y)
    for (uint32_t x = 0; x < l.lic.width; ++x)
      if (l.normal.at(x, y, 3) > 0.5f) {
        lo = std::min(lo, l.pre.at(x, y, l.channel));
        hi = std::max(hi, l.pre.at(x, y, l.channel));
        smeared_lo = std::min(smeared_lo, l.lic.at(x, y, 0));
      }
  EXPECT_GE(lo, 0.39f);
  EXPECT_GE(smeared_lo, lo - 1e-5f);
  EXPECT_LE(hi, 0.61f);
}

TEST_F(LicPasses, SmearingIsVisibleAndMatchesTheReference) {
  Lic l = render_lic("{ type: gradient, frequency: 40, lic: { field: gradient, length: 24, steps: 12 } }", "texture(diffuse, n)", 128);
  // Smearing lowers the noise's pixel-to-pixel variation.
  double before = 0, after = 0;
  int pairs = 0;
  for (uint32_t y = 0; y < l.lic.height; ++y)
    for (uint32_t x = 0; x + 1 < l.lic.width; ++x)
      if (l.normal.at(x, y, 3) > 0.5f && l.normal.at(x + 1, y, 3) > 0.5f) {
        before += std::abs(l.pre.at(x + 1, y, l.channel) - l.pre.at(x, y, l.channel));
        after += std::abs(l.lic.at(x + 1, y, 0) - l.lic.at(x, y, 0));
        ++pairs;
      }
  EXPECT_GT(pairs, 1000);
  EXPECT_LT(after, 0.8 * before);
  ValidationReport report = validate(*l.r.renderer, l.r.compiled, l.r.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
}

// quality.lic_field: half: the field pass is drawn at ((w + 1) / 2, (h + 1) / 2) (an odd size
// here), its texel h holding the direction at pixel 2h; the LIC pass reads it at px / 2. The
// image still smears and matches the reference, which takes the same even pixel's direction.
TEST_F(LicPasses, AHalfResolutionFieldSmearsAndMatchesTheReference) {
  for (const char* field : {"gradient", "tangent"}) {
    stylc::CompileResult c = compile_text(std::string("quality: { lic_field: half }\n") + kHead +
                                          "  n: { type: gradient, frequency: 40, lic: { field: " + field +
                                          ", rotate: 90, length: 24, steps: 12 } }\nlayers:\n  - behavior: \"texture(diffuse, n)\"\n");
    const int channel = c.module.passes.lics.at(0).noise_channel;
    Rendered r = render(std::move(c), "builtin:knot", 127);
    const FloatImage directions = r.renderer->read_output("field0");
    EXPECT_EQ(directions.width, 64u);
    EXPECT_EQ(directions.height, 64u);
    const FloatImage lic = r.renderer->read_output("lic0"), pre = r.renderer->read_output("pre0");
    const FloatImage normal = r.renderer->gbuffer().read_back(GBufferChannel::normal);
    int unit = 0, smeared = 0;
    for (uint32_t y = 0; y < 127; ++y)
      for (uint32_t x = 0; x < 127; ++x) {
        if (normal.at(x, y, 3) < 0.5f) continue;
        ASSERT_TRUE(std::isfinite(lic.at(x, y, 0)));
        smeared += lic.at(x, y, 0) != pre.at(x, y, channel);
        if (x % 2 || y % 2 || directions.at(x / 2, y / 2, 2) < 0.5f) continue;
        unit += std::abs(std::hypot(directions.at(x / 2, y / 2, 0), directions.at(x / 2, y / 2, 1)) - 1.0f) < 1e-5f;
      }
    EXPECT_GT(unit, 500) << field;
    EXPECT_GT(smeared, 2000) << field;
    ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << field << "\n" << report.text();
  }
}

// quality.lic_resolution: half: the LIC pass draws a quarter of the pixels, texel h holding the
// filter at pixel 2h and its surface key; the style pass upsamples. The even pixels are the full
// filter itself, the image matches the reference (which upsamples the same way), and it stays
// close to the full-resolution image.
TEST_F(LicPasses, AHalfResolutionLicIsTheFullFilterAtEvenPixelsAndMatchesTheReference) {
  const std::string style = kHead + "  n: { type: gradient, frequency: 12, lic: { field: gradient, rotate: 90, length: 24, steps: 12 } }\n"
                                    "layers:\n  - behavior: \"texture(diffuse, n)\"\n";
  Rendered half = render(compile_text("quality: { lic_resolution: half }\n" + style), "builtin:knot", 127);
  Rendered full = render(compile_text(style), "builtin:knot", 127);
  const FloatImage h = half.renderer->read_output("lic0"), f = full.renderer->read_output("lic0");
  const FloatImage normal = full.renderer->gbuffer().read_back(GBufferChannel::normal);
  const FloatImage depth = full.renderer->gbuffer().read_back(GBufferChannel::depth);
  ASSERT_EQ(h.width, 64u);
  ASSERT_EQ(h.height, 64u);
  int even = 0;
  double sum = 0;
  int covered = 0;
  for (uint32_t y = 0; y < 127; ++y)
    for (uint32_t x = 0; x < 127; ++x) {
      const bool on = normal.at(x, y, 3) > 0.5f;
      if (x % 2 == 0 && y % 2 == 0) {
        if (on) {
          ASSERT_NEAR(h.at(x / 2, y / 2, 0), f.at(x, y, 0), 1e-6f) << x << "," << y;
          ASSERT_EQ(h.at(x / 2, y / 2, 1), depth.at(x, y, 0)) << "the key at " << x << "," << y;
          ++even;
        } else {
          ASSERT_TRUE(std::isnan(h.at(x / 2, y / 2, 1))) << "no surface at " << x << "," << y;
        }
      }
      if (!on) continue;
      ++covered;
      for (int c = 0; c < 3; ++c) sum += std::abs(half.color.at(x, y, c) - full.color.at(x, y, c)) / 3;
    }
  EXPECT_GT(even, 800);
  // Measured 4.1/255: at 127 pixels a streak is 3 pixels long and half the noise's detail is
  // finer than the half-resolution grid (at 1080 lines it is 0.7 to 2.5/255: docs/noise.md).
  std::cout << "lic_resolution half against full, 127x127: mean difference " << sum / covered * 255 << "/255\n";
  EXPECT_LT(sum / covered, 6.0 / 255) << "mean difference from the full-resolution image";
  ValidationReport report = validate(*half.renderer, half.compiled, half.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
}

}  // namespace stylrun::test

// Curvature across silhouettes and depth discontinuities at curvature_scale 1e6 and 1e-6: every
// pixel finite and matching the reference, and no leak: a pixel's curvature does not depend on
// what lies across a silhouette (the background, whatever garbage it holds) or across a depth
// jump (another surface). Checked bit for bit on purpose-built G-buffers whose other side is
// changed, and against the reference on rasterized meshes with silhouettes and self-occlusion.
#include <cmath>
#include <limits>

#include "gbuffer_fixture.h"
#include "style_test_support.h"

namespace stylrun::test {
namespace {

constexpr int kW = 24, kH = 16;
enum class Region { background, near, far };

// Rows 0..2 and columns 18.. are background (two silhouettes, a horizontal and a vertical one);
// columns 0..9 are a bump at depth 2, columns 10..17 another surface at depth 5.
Region region(int x, int y) {
  if (y < 3 || x >= 18) return Region::background;
  return x < 10 ? Region::near : Region::far;
}

// `variant` changes everything outside `keep`: the other surface's normals (and its depth,
// staying across the jump) and the background's contents, coverage kept 0.
GBufferImages gbuffer(Region keep, int variant) {
  GBufferImages g;
  g.width = kW;
  g.height = kH;
  const size_t n = static_cast<size_t>(kW) * kH;
  g.normal.assign(n * 4, 0);
  g.depth.assign(n, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t p = g.pixel(x, y);
      const Region r = region(x, y);
      const bool changed = variant != 0 && r != keep;
      float nx = 0, ny = 0, nz = 1, depth = 0, cover = 1;
      if (r == Region::near) {
        nx = (x - 4.5f) / 9, ny = (9.5f - y) / 9;
        depth = 2;
        if (changed) nx = -nx * 1.7f, ny = std::sin(0.7f * x * y), depth = 1.5f + 0.01f * x;
      } else if (r == Region::far) {
        nx = (13.5f - x) / 6, ny = (y - 8.5f) / 12;  // a saddle-free dip: concave
        depth = 5;
        if (changed) nx = std::cos(1.3f * x + y), ny = -ny, depth = 6 + 0.02f * y;
      } else {
        cover = 0;
        if (changed) {
          // What a careless engine might leave behind: huge, NaN and denormal garbage.
          nx = (x + y) % 3 == 0 ? nan : 1e30f, ny = -3, nz = 1e-40f;
          depth = (x + y) % 2 ? nan : 2.0f;
        } else {
          nz = 0;  // the G-buffer pass's background: 0 in every channel
        }
      }
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      const bool unit = r != Region::background && std::isfinite(len);
      g.normal[p * 4] = unit ? nx / len : nx;
      g.normal[p * 4 + 1] = unit ? ny / len : ny;
      g.normal[p * 4 + 2] = unit ? nz / len : nz;
      g.normal[p * 4 + 3] = cover;
      g.depth[p] = depth;
    }
  return g;
}

UniformValues ortho(float scale) {
  UniformValues u;
  u.view = {1, 1, 1, 0};
  u.param("curvature_scale") = scale;
  return u;
}

}  // namespace

class HardCasesCurvature : public GpuTest {};

TEST_F(HardCasesCurvature, NoLeakAcrossSilhouettesOrDepthJumpsAtScales1e6And1eMinus6) {
  const stylc::CompileResult c = compile_text("stylc: 1\nlayers:\n  - behavior: curvature\n");
  for (const float scale : {1e6f, 1e-6f}) {
    SCOPED_TRACE(scale);
    for (const Region keep : {Region::near, Region::far}) {
      GBufferFixture a(c, gbuffer(keep, 0), ortho(scale));
      GBufferFixture b(c, gbuffer(keep, 1), ortho(scale));
      const FloatImage ca = a.color(), cb = b.color();
      ASSERT_TRUE(all_finite(ca));
      ASSERT_TRUE(all_finite(cb));
      // Both match the reference, garbage background included.
      ValidationReport ra = a.validate(), rb = b.validate();
      EXPECT_TRUE(ra.passed()) << ra.text();
      EXPECT_TRUE(rb.passed()) << rb.text();
      int kept = 0, saturated = 0;
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          if (region(x, y) != keep) continue;
          ++kept;
          // Bit for bit: not one ulp of the other side gets in, even at scale 1e-6 where p is
          // 0.5 plus a few 1e-6 and any contribution would show.
          for (int ch = 0; ch < 4; ++ch)
            ASSERT_EQ(ca.at(x, y, ch), cb.at(x, y, ch)) << x << "," << y << " channel " << ch;
          saturated += std::abs(ca.at(x, y, 0) - 0.5f) > 0.49f;
        }
      EXPECT_GT(kept, 50);
      // The regions really are curved: at 1e6 they saturate, at 1e-6 they stay near 0.5.
      if (scale > 1) EXPECT_GT(saturated, kept / 2);
      else EXPECT_EQ(saturated, 0);
    }
  }
}

TEST_F(HardCasesCurvature, BackgroundGarbageNeverReachesTheImage) {
  // The background pixels themselves stay transparent black however garbled their G-buffer is.
  const stylc::CompileResult c = compile_text("stylc: 1\nlayers:\n  - behavior: curvature\n");
  GBufferFixture f(c, gbuffer(Region::near, 1), ortho(1e6f));
  const FloatImage out = f.color();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (region(x, y) == Region::background)
        for (int ch = 0; ch < 4; ++ch) ASSERT_EQ(out.at(x, y, ch), 0.0f) << x << "," << y;
}

TEST_F(HardCasesCurvature, RasterizedSilhouettesAndSelfOcclusionMatchTheReference) {
  // The knot crosses in front of itself (depth jumps) and has silhouettes all round; the sphere
  // is convex everywhere, so at 1e6 every pixel but the one-sided rim saturates to 1.
  for (const char* mesh : {"builtin:knot", "builtin:sphere"}) {
    for (const char* scale : {"1000000", "0.000001"}) {
      SCOPED_TRACE(std::string(mesh) + " at scale " + scale);
      Rendered r = render(compile_text(std::string("stylc: 1\nparams: { curvature_scale: ") + scale +
                                       " }\nlayers:\n  - behavior: curvature\n"),
                          mesh, 48);
      for (float v : r.color.pixels) ASSERT_TRUE(std::isfinite(v));
      ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
      EXPECT_TRUE(report.passed()) << report.text();
    }
  }
}

}  // namespace stylrun::test

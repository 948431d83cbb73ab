// LIC at critical points of its vector field, on purpose-built G-buffers (exactly symmetric, so the
// critical point sits exactly on a pixel centre): a constant guide, a cone apex (radial field at
// its centre), a smooth maximum, a saddle, and a tangent field that is zero or NaN on some pixels
// next to a NaN model position. Every pass's every pixel is finite and the image matches the
// reference; where the field vanishes the noise is left exactly as it was; no NaN spreads.
#include <cmath>
#include <limits>

#include "gbuffer_fixture.h"
#include "style_test_support.h"

namespace stylrun::test {
namespace {

constexpr int kN = 33, kC = 16;  // odd: the centre is pixel (16, 16)

enum class Field { constant, cone, smooth_max, saddle, tangent };

// Normals of an exactly mirror-symmetric field about the centre pixel (every value is computed
// from |dx|, |dy| and the signs, so mirrored pixels hold negated components bit for bit), a disc
// of radius 16 covered, depth 3, a 0.05 grid of model positions for the noise.
GBufferImages field_gbuffer(Field f) {
  GBufferImages g;
  g.width = g.height = kN;
  const size_t n = static_cast<size_t>(kN) * kN;
  g.normal.assign(n * 4, 0);
  g.depth.assign(n, 0);
  g.position.assign(n * 4, 0);
  g.tangent.assign(n * 4, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      const size_t p = g.pixel(x, y);
      const int dx = x - kC, dy = y - kC;
      const float r2 = static_cast<float>(dx * dx + dy * dy), r = std::sqrt(r2);
      if (r2 > 16 * 16) continue;  // background: a silhouette all round
      float nx = 0, ny = 0, nz = 1;
      auto tilt = [&](float theta) {  // by theta away from the eye, radially outward
        const float s = r > 0 ? std::sin(theta) / r : 0.0f;
        nx = s * static_cast<float>(std::abs(dx)) * (dx < 0 ? -1.0f : 1.0f);
        ny = s * static_cast<float>(std::abs(dy)) * (dy < 0 ? 1.0f : -1.0f);  // view +y is up
        nz = std::cos(theta);
      };
      switch (f) {
        case Field::cone: tilt(0.09f * r); break;            // angle linear in r: an apex
        case Field::smooth_max: tilt(0.006f * r2); break;    // angle quadratic in r: a smooth top
        case Field::saddle: nx = 0.0035f * static_cast<float>(dx * dx - dy * dy), nz = std::sqrt(1 - nx * nx); break;
        default: tilt(0.05f * r); break;
      }
      g.normal[p * 4] = nx, g.normal[p * 4 + 1] = ny, g.normal[p * 4 + 2] = nz, g.normal[p * 4 + 3] = 1;
      g.depth[p] = 3;
      const bool nan_position = f == Field::tangent && x == kC + 3 && y == kC;
      g.position[p * 4] = nan_position ? nan : 0.05f * x;
      g.position[p * 4 + 1] = nan_position ? nan : -0.05f * y;
      g.position[p * 4 + 2] = 0.3f, g.position[p * 4 + 3] = 1;
      // A swirl, zero in a 3 x 3 block at the centre, NaN at one pixel beside it.
      float tx = -static_cast<float>(dy), ty = -static_cast<float>(dx);
      const float tl = std::sqrt(tx * tx + ty * ty);
      tx = tl > 0 ? tx / tl : 0, ty = tl > 0 ? ty / tl : 0;
      if (std::abs(dx) <= 1 && std::abs(dy) <= 1) tx = ty = 0;
      if (dx == -2 && dy == 0) tx = ty = nan;
      g.tangent[p * 4] = tx, g.tangent[p * 4 + 1] = ty, g.tangent[p * 4 + 3] = 1;
    }
  return g;
}

std::string style(Field f) {
  const std::string guide = f == Field::constant ? "0.7" : f == Field::saddle ? "diffuse(side)" : "silhouette";
  const std::string field = f == Field::tangent ? "tangent" : "gradient";
  return "stylc: 1\nlights: { side: { direction: [1, 0, 0] } }\n"
         "noise: { n: { type: gradient, frequency: 10, lic: { field: " + field + ", length: 256, steps: 8 } } }\n"
         "layers:\n  - behavior: \"texture(" + guide + ", n)\"\n";
}

const char* name(Field f) {
  switch (f) {
    case Field::constant: return "constant";
    case Field::cone: return "cone";
    case Field::smooth_max: return "smooth maximum";
    case Field::saddle: return "saddle";
    case Field::tangent: return "tangent";
  }
  return "";
}

UniformValues ortho() {
  UniformValues u;
  u.lights = {{1, 0, 0, 1}};
  u.view = {1, 1, 1, 0};
  return u;
}

}  // namespace

class HardCasesLic : public GpuTest {};

TEST_F(HardCasesLic, CriticalPointsAreFiniteUnsmearedAndMatchTheReference) {
  for (const Field f : {Field::constant, Field::cone, Field::smooth_max, Field::saddle, Field::tangent}) {
    SCOPED_TRACE(name(f));
    const stylc::CompileResult c = compile_text(style(f));
    ASSERT_TRUE(c.ok);
    ASSERT_EQ(c.module.passes.lics.size(), 1u);
    const int channel = c.module.passes.lics[0].noise_channel;
    ASSERT_LT(channel, 4);
    const GBufferImages g = field_gbuffer(f);
    GBufferFixture fx(c, g, ortho());
    const FloatImage pre = fx.output("pre0"), lic = fx.output("lic0"), color = fx.color();
    ASSERT_TRUE(prepass_values_finite(pre, fx.seen()));
    ASSERT_TRUE(all_finite(lic));
    ASSERT_TRUE(all_finite(color));
    ValidationReport report = fx.validate();
    EXPECT_TRUE(report.passed()) << report.text();
    // At the critical point the field vanishes exactly: the noise stays as it was.
    EXPECT_EQ(lic.at(kC, kC, 0), pre.at(kC, kC, channel));
    int smeared = 0, covered = 0;
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x) {
        if (!g.covered(x, y)) continue;
        ++covered;
        smeared += lic.at(x, y, 0) != pre.at(x, y, channel);
        if (f == Field::constant) EXPECT_EQ(lic.at(x, y, 0), pre.at(x, y, channel)) << "a flat guide smears nothing";
        if (f == Field::tangent && (std::abs(x - kC) <= 1 && std::abs(y - kC) <= 1 || (x == kC - 2 && y == kC)))
          EXPECT_EQ(lic.at(x, y, 0), pre.at(x, y, channel)) << "zero or NaN tangent at " << x << "," << y;
      }
    EXPECT_GT(covered, 700);
    // Away from the critical point the field is not degenerate: most of the disc is smeared.
    if (f != Field::constant) EXPECT_GT(smeared, covered / 2);
  }
}

}  // namespace stylrun::test

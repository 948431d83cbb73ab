// Where the math is continuous the image is continuous. A smooth style (diffuse, silhouette and
// specular through linear maps, screen and add) on the sphere: between every two neighbouring
// covered pixels away from the silhouette, each behavior and the final colour change by at most a
// Lipschitz bound derived from the formulas (the angle between the two pixels' normals, view and
// half vectors, times the maps' steepest quantized slope), on the GPU and in the reference alike,
// and the GPU's change exceeds the reference's own by less than one 8-bit step. A seam, a flipped
// branch or a texel misread would break one of these while staying within the 2/255 tolerance.
#include <cmath>
#include <numbers>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

constexpr uint32_t kSize = 96;
const char* kStyle = R"yaml(stylc: 1
lights: { key: { azimuth: 35, elevation: 30 } }
maps:
  base: { stops: [[0, "#102040"], [0.5, "#4070a0"], [1, "#f0e0c0"]], resolution: 32 }
  rim: { stops: [[0, "#ffa040ff"], [0.6, "#ffa04000"], [1, "#ffa04000"]], resolution: 32 }
  gloss: { stops: [[0, 0], [0.8, 0], [1, 1]], resolution: 64 }
layers:
  - { behavior: diffuse, color_map: base }
  - { behavior: silhouette, color_map: rim, blend: screen }
  - { behavior: "map(specular, gloss)", blend: add, opacity: 0.5 }
)yaml";

using Vec3 = std::array<double, 3>;
Vec3 unit(Vec3 v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double angle(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(dot(a, b), -1.0, 1.0)); }

// The steepest change per unit parameter of a map's quantized texels, over all channels.
double slope(const stylc::CompileResult& c, const std::string& name) {
  int map = -1;
  for (size_t i = 0; i < c.style.maps.size(); ++i)
    if (c.style.maps[i].name == name) map = static_cast<int>(i);
  for (size_t r = 0; r < c.atlas->rows.size(); ++r) {
    if (c.atlas->rows[r].map != map) continue;
    const auto t = c.atlas->texels(static_cast<int>(r));
    double s = 0;
    for (size_t i = 0; i + 1 < t.size(); ++i)
      for (int ch = 0; ch < 4; ++ch) s = std::max(s, std::abs(t[i + 1][ch] - t[i][ch]) * (t.size() - 1));
    return s;
  }
  ADD_FAILURE() << "no atlas row for " << name;
  return 0;
}

}  // namespace

class Continuity : public GpuTest {};

TEST_F(Continuity, NeighbouringPixelsDifferByNoMoreThanTheFormulasAllow) {
  Rendered r = render(compile_text(kStyle), "builtin:sphere", kSize);
  const stylc::CompileResult& c = r.compiled;
  ASSERT_EQ(c.module.layers.size(), 3u);
  const GBufferImages g = read_gbuffer(r.renderer->gbuffer());
  const UniformValues u = reference_uniforms(c.style, r.frame);
  const ReferenceImage ref = evaluate_reference(c, g, u);
  ValidationReport report = validate(*r.renderer, c, r.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
  std::vector<FloatImage> behavior;
  for (const auto& l : c.module.layers) {
    std::string error;
    auto spirv = stylc::compile_debug_view(c, l.behavior, error);
    ASSERT_TRUE(spirv) << error;
    behavior.push_back(r.renderer->run_with(*spirv, "behavior"));
  }
  const Vec3 l = unit({u.lights[0][0], u.lights[0][1], u.lights[0][2]});
  auto normal = [&](int x, int y) {
    const size_t p = g.pixel(x, y);
    return unit({g.normal[p * 4], g.normal[p * 4 + 1], g.normal[p * 4 + 2]});
  };
  auto view = [&](int x, int y) {  // as docs/manifest.md defines it from the depth
    const double d = g.depth[g.pixel(x, y)];
    const double nx = (x + 0.5) / kSize * 2 - 1, ny = 1 - (y + 0.5) / kSize * 2;
    return unit({-nx * u.view[0] * d, -ny * u.view[1] * d, d});
  };
  // The maps' Lipschitz constants; gloss is a value map inside the third behavior, a grey layer
  // at opacity 0.5.
  const double s_base = slope(c, "base"), s_rim = slope(c, "rim"), s_gloss = slope(c, "gloss");
  // lavapipe's acos is within 5e-5 of the double one: that much per pixel, both pixels.
  constexpr double kArith = 1e-4;
  constexpr double kPi = std::numbers::pi;
  int pairs = 0;
  double worst_ratio = 0;
  for (int y = 0; y < static_cast<int>(kSize); ++y)
    for (int x = 0; x < static_cast<int>(kSize); ++x)
      for (const auto [qx, qy] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (qx >= static_cast<int>(kSize) || qy >= static_cast<int>(kSize) || !g.covered(x, y) || !g.covered(qx, qy)) continue;
        const Vec3 np = normal(x, y), nq = normal(qx, qy), vp = view(x, y), vq = view(qx, qy);
        // Away from the silhouette, where max(n.v, 0) and the one-sided stencils live.
        if (dot(np, vp) < 0.35 || dot(nq, vq) < 0.35) continue;
        const Vec3 hp = unit({l[0] + vp[0], l[1] + vp[1], l[2] + vp[2]}), hq = unit({l[0] + vq[0], l[1] + vq[1], l[2] + vq[2]});
        const double dn = angle(np, nq), dv = angle(vp, vq), dh = angle(hp, hq);
        // |d acos(a.b)| <= angle(a_p, a_q) + angle(b_p, b_q).
        // The third behavior is map(specular, gloss): the map's slope times specular's bound.
        const double bound[3] = {dn / kPi + kArith, 2 * (dn + dv) / kPi + kArith, s_gloss * ((dn + dh) / kPi + kArith)};
        const size_t p = g.pixel(x, y), q = g.pixel(qx, qy);
        for (int i = 0; i < 3; ++i) {
          const double gpu = std::abs(behavior[i].at(x, y, 0) - behavior[i].at(qx, qy, 0));
          const double cpu = std::abs(ref.behaviors[i][p] - ref.behaviors[i][q]);
          EXPECT_LE(gpu, bound[i]) << "layer " << i << " between " << x << "," << y << " and " << qx << "," << qy;
          EXPECT_LE(cpu, bound[i]) << "reference layer " << i << " between " << x << "," << y << " and " << qx << "," << qy;
          worst_ratio = std::max(worst_ratio, gpu / bound[i]);
        }
        // The colour: an opaque bottom, then screen and add, each 1-Lipschitz in the backdrop,
        // the source colour and its alpha, so the change is at most the sum over layers of
        // (colour + alpha change), each the map's slope times its behavior's bound.
        const double final_bound = 2 * (s_base * bound[0] + s_rim * bound[1] + 0.5 * bound[2]) + kArith;
        for (int ch = 0; ch < 4; ++ch) {
          const double gpu = std::abs(r.color.at(x, y, ch) - r.color.at(qx, qy, ch));
          const double cpu = std::abs(ref.color[p * 4 + ch] - ref.color[q * 4 + ch]);
          EXPECT_LE(gpu, final_bound) << "colour channel " << ch << " between " << x << "," << y << " and " << qx << "," << qy;
          EXPECT_LE(cpu, final_bound) << "reference colour channel " << ch << " at " << x << "," << y;
          // The reference's own gradient plus one 8-bit step.
          EXPECT_LE(gpu, cpu + 1.0 / 255) << "colour channel " << ch << " between " << x << "," << y << " and " << qx << "," << qy;
        }
        ++pairs;
      }
  EXPECT_GT(pairs, 4000);
  // The bound is not vacuous: somewhere the image changes by a good part of it.
  EXPECT_GT(worst_ratio, 0.3);
}

}  // namespace stylrun::test

// The CPU reference on exact G-buffers: parametrizations equal their formulas, curvature behaves
// as RR-9225 describes it, compositing follows W3C, uniforms pack as the manifest says.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "analytic_gbuffer.h"
#include "image_compare.h"
#include "reference_evaluator.h"

namespace stylrun {
namespace {

stylc::CompileResult compile(const std::string& yaml) {
  stylc::CompileOptions o;
  o.style_path = "test.yaml";
  o.style_text = yaml;
  o.output_path = "/nonexistent/t.glsl";
  stylc::CompileResult r = stylc::compile(o);
  EXPECT_TRUE(r.ok) << r.diagnostics_text;
  return r;
}

const std::array<float, 9> kIdentity = {1, 0, 0, 0, 1, 0, 0, 0, 1};

struct Scene {
  AnalyticCamera cam;
  GBufferImages g;
  UniformValues u;
};

Scene sphere_scene(const stylc::CompileResult& c, int size = 256) {
  Scene s;
  s.cam.width = s.cam.height = size;
  s.g = sphere_gbuffer(s.cam, 1.0, 4.0);
  s.u = default_uniforms(c.style, kIdentity, static_cast<float>(s.cam.tan_half_fov_y), 1.0f);
  return s;
}

std::string one_layer(const std::string& behavior, const std::string& extra = "") {
  return "stylc: 1\nlights: { key: { direction: [0.3, 0.5, 0.8] } }\n" + extra + "layers:\n  - behavior: \"" + behavior + "\"\n";
}

}  // namespace

// Each screen pass kind the compiler has (passes/screen_pass_kind.h) has its CPU twin here, so
// --validate and the runtime tests check its passes instead of reading 0.
TEST(Reference, EveryScreenPassKindHasACpuTwin) {
  ASSERT_FALSE(stylc::screen_pass_kind_names().empty());
  for (const std::string& kind : stylc::screen_pass_kind_names()) EXPECT_TRUE(stylrun::has_screen_pass_twin(kind)) << kind;
  EXPECT_FALSE(stylrun::has_screen_pass_twin("no-such-kind"));
}

TEST(Reference, DiffuseAndSpecularEqualTheirFormulas) {
  auto c = compile(one_layer("diffuse * specular"));
  Scene s = sphere_scene(c);
  ReferenceImage ref = evaluate_reference(c, s.g, s.u, {}, true);
  const auto& l = s.u.lights[0];
  const double lv[3] = {l[0], l[1], l[2]};
  int checked = 0;
  for (int y = 20; y < 256; y += 37) {
    for (int x = 20; x < 256; x += 41) {
      if (!s.g.covered(x, y)) continue;
      const size_t p = s.g.pixel(x, y);
      double n[3], len = 0;
      for (int k = 0; k < 3; ++k) len += static_cast<double>(s.g.normal[p * 4 + k]) * s.g.normal[p * 4 + k];
      for (int k = 0; k < 3; ++k) n[k] = s.g.normal[p * 4 + k] / std::sqrt(len);
      const double nl = n[0] * lv[0] + n[1] * lv[1] + n[2] * lv[2];
      const double diffuse = 1 - std::acos(nl) / std::numbers::pi;
      // The view vector from the depth: the eye sits at the origin.
      const double ndc_x = (x + 0.5) / 128.0 - 1, ndc_y = 1 - (y + 0.5) / 128.0;
      const double z = s.g.depth[p];
      double v[3] = {-ndc_x * s.u.view[0] * z, -ndc_y * s.u.view[1] * z, z};
      double vl = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      double h[3], hl = 0;
      for (int k = 0; k < 3; ++k) hl += (lv[k] + v[k] / vl) * (lv[k] + v[k] / vl);
      for (int k = 0; k < 3; ++k) h[k] = (lv[k] + v[k] / vl) / std::sqrt(hl);
      const double specular = 1 - std::acos(n[0] * h[0] + n[1] * h[1] + n[2] * h[2]) / std::numbers::pi;
      EXPECT_NEAR(ref.behaviors[0][p], diffuse * specular, 1e-9) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(Reference, SilhouetteIsOneFacingTheEyeAndZeroAtTheRim) {
  auto c = compile(one_layer("silhouette"));
  Scene s = sphere_scene(c);
  ReferenceImage ref = evaluate_reference(c, s.g, s.u);
  EXPECT_NEAR(ref.behaviors[0][s.g.pixel(128, 128)], 1.0, 0.01);
  // The outermost covered pixel of a row through the centre.
  int rim = 0;
  for (int x = 0; x < 128; ++x)
    if (s.g.covered(x, 128)) {
      rim = x;
      break;
    }
  EXPECT_LT(ref.behaviors[0][s.g.pixel(rim, 128)], 0.15);
  EXPECT_FALSE(s.g.covered(rim - 1, 128));
}

TEST(Reference, SphereCurvatureIsPositiveUniformAndResolutionIndependent) {
  // A small scale keeps p away from saturation, so kappa can be read back from it.
  auto c = compile(one_layer("curvature", "params: { curvature_scale: 0.05 }\n"));
  auto kappa_at = [&](int size, double fx, double fy) {
    Scene s = sphere_scene(c, size);
    ReferenceImage ref = evaluate_reference(c, s.g, s.u);
    const double p = ref.behaviors[0][s.g.pixel(static_cast<int>(fx * size), static_cast<int>(fy * size))];
    return std::atanh(2 * p - 1) / 0.05;
  };
  const double centre = kappa_at(512, 0.5, 0.5);
  EXPECT_GT(centre, 0);
  for (auto [fx, fy] : std::vector<std::pair<double, double>>{{0.4, 0.5}, {0.5, 0.62}, {0.42, 0.42}, {0.58, 0.45}})
    EXPECT_NEAR(kappa_at(512, fx, fy), centre, 0.1 * centre) << fx << "," << fy;
  EXPECT_NEAR(kappa_at(1024, 0.5, 0.5), centre, 0.05 * centre);
  EXPECT_NEAR(kappa_at(1024, 0.4, 0.5), kappa_at(512, 0.4, 0.5), 0.05 * centre);
}

TEST(Reference, ThicknessIsLargestAtTheCentre) {
  auto c = compile(one_layer("thickness", "params: { thickness_range: 3 }\n"));
  Scene s = sphere_scene(c);
  ReferenceImage ref = evaluate_reference(c, s.g, s.u);
  const double centre = ref.behaviors[0][s.g.pixel(128, 128)];
  EXPECT_NEAR(centre, 2.0 / 3.0, 0.01);  // a unit sphere is 2 thick through its centre
  for (int x = 100; x < 128; x += 7) EXPECT_LT(ref.behaviors[0][s.g.pixel(x, 128)], centre);
}

TEST(Reference, CompositingFollowsW3C) {
  // Two constant layers: a 50 % red normal layer over... multiply with grey, then screen.
  auto c = compile(
      "stylc: 1\nmaps:\n  red: { stops: [[0, \"#ff000080\"], [1, \"#ff000080\"]] }\n"
      "layers:\n"
      "  - { behavior: \"0.5\", color_map: red }\n"
      "  - { behavior: \"0.4\", blend: multiply, opacity: 0.5 }\n");
  Scene s = sphere_scene(c);
  ReferenceImage ref = evaluate_reference(c, s.g, s.u);
  const size_t p = s.g.pixel(128, 128);
  // Layer 1: (1, 0, 0) at alpha 128/255.
  const double a1 = static_cast<float>(128 / 255.0);  // the atlas holds quantized floats
  // Layer 2: grey 0.4 at alpha 0.5, multiply: cs' = (1 - ab) cs + ab (cb cs).
  const double as = 0.5, ao = as + a1 * (1 - as);
  auto channel = [&](double cb) {
    const double cs = (1 - a1) * 0.4 + a1 * (cb * 0.4);
    return (as * cs + a1 * cb * (1 - as)) / ao;
  };
  EXPECT_NEAR(ref.color[p * 4 + 0], channel(1), 1e-12);
  EXPECT_NEAR(ref.color[p * 4 + 1], channel(0), 1e-12);
  EXPECT_NEAR(ref.color[p * 4 + 3], ao, 1e-12);
  EXPECT_EQ(ref.color[0], 0);  // a corner: not covered, transparent
  EXPECT_EQ(ref.color[3], 0);
}

TEST(Reference, UniformsPackAtTheManifestOffsets) {
  auto c = compile(
      "stylc: 1\nlights: { a: { direction: [0, 0, 1] }, b: { direction: [1, 0, 0], intensity: 2 } }\n"
      "params: { curvature_scale: 3 }\n"
      "layers:\n  - behavior: specular(b) * curvature\n");
  UniformValues u = default_uniforms(c.style, kIdentity, 0.5f, 2.0f);
  std::vector<uint8_t> bytes = pack_uniforms(c.resources, u);
  auto m = nlohmann::json::parse(c.manifest);
  ASSERT_EQ(bytes.size(), m["uniforms"]["size"].get<size_t>());
  for (const auto& member : m["uniforms"]["members"]) {
    float v[4];
    std::memcpy(v, bytes.data() + member["offset"].get<size_t>(), member["size"].get<size_t>());
    if (member["semantic"] == "light") {
      EXPECT_EQ(member["light"], "b");  // a is unused: not in the block
      EXPECT_FLOAT_EQ(v[0], 1);
      EXPECT_FLOAT_EQ(v[3], 2);
    } else if (member["semantic"] == "view") {
      EXPECT_FLOAT_EQ(v[0], 1.0f);  // tan * aspect
      EXPECT_FLOAT_EQ(v[1], 0.5f);
    } else {
      EXPECT_EQ(member["param"], "curvature_scale");
      EXPECT_FLOAT_EQ(v[0], 3);
    }
  }
}

TEST(Reference, CompareFindsErrorsNanAndStepPixels) {
  auto c = compile(one_layer("silhouette"));
  Scene s = sphere_scene(c, 32);
  ReferenceImage ref = evaluate_reference(c, s.g, s.u);
  std::vector<float> gpu(ref.color.begin(), ref.color.end());
  std::vector<const std::vector<double>*> refs{&ref.color};
  EXPECT_TRUE(compare_images(gpu, refs, 4, s.g, 2 / 255.0).passes(2 / 255.0));
  const size_t centre = s.g.pixel(16, 16);
  gpu[centre * 4] += 0.1f;
  ErrorStats e = compare_images(gpu, refs, 4, s.g, 2 / 255.0);
  EXPECT_NEAR(e.max_abs, 0.1, 1e-6);
  EXPECT_EQ(e.over_tolerance, 1u);
  EXPECT_EQ(e.worst_x, 16);
  std::vector<double> shifted = ref.color;
  shifted[centre * 4] += 0.1;
  refs.push_back(&shifted);
  e = compare_images(gpu, refs, 4, s.g, 2 / 255.0);
  EXPECT_EQ(e.step_pixels, 1u);
  EXPECT_LT(e.max_abs, 1e-6);
  gpu[0] = std::nanf("");
  EXPECT_EQ(compare_images(gpu, refs, 4, s.g, 2 / 255.0).non_finite, 1u);
}

}  // namespace stylrun

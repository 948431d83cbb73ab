// The base parametrizations on the GPU, on the built-in sphere with a known camera and light,
// against their formulas evaluated on the exact sphere (not on the rasterized G-buffer).
#include <cmath>
#include <numbers>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

// A grey debug view of the layer's behavior.
FloatImage behavior(Rendered& r, size_t layer = 0) {
  std::string error;
  auto spirv = stylc::compile_debug_view(r.compiled, r.compiled.module.layers[layer].behavior, error);
  EXPECT_TRUE(spirv) << error;
  return r.renderer->run_with(*spirv, "behavior");
}

struct Hit {
  bool hit = false;
  glm::vec3 n_view{0.0f};
  glm::vec3 v_view{0.0f};  // toward the eye
};

// The exact unit sphere at the origin, seen through pixel (x, y) of the frame's camera.
Hit trace(const FrameUniforms& f, uint32_t size, uint32_t x, uint32_t y) {
  const float ndc_x = (x + 0.5f) / size * 2 - 1, ndc_y = 1 - (y + 0.5f) / size * 2;
  const glm::vec3 dir_view = glm::normalize(glm::vec3(ndc_x * f.view.x, ndc_y * f.view.y, -1.0f));
  const glm::vec3 centre_view = glm::vec3(f.camera.view * glm::vec4(0, 0, 0, 1));
  const float b = glm::dot(dir_view, centre_view);
  const float disc = b * b - (glm::dot(centre_view, centre_view) - 1.0f);
  Hit h;
  if (disc < 0) return h;
  const glm::vec3 p = dir_view * (b - std::sqrt(disc));
  h.hit = true;
  h.n_view = glm::normalize(p - centre_view);
  h.v_view = -glm::normalize(p);
  return h;
}

constexpr uint32_t kSize = 256;
const char* kStyle =
    "stylc: 1\nlights: { key: { azimuth: 40, elevation: 25 } }\n"
    "layers:\n  - behavior: diffuse\n  - behavior: specular\n    blend: add\n  - behavior: silhouette\n    blend: add\n";

}  // namespace

class Parametrizations : public GpuTest {};

TEST_F(Parametrizations, DiffuseSpecularSilhouetteEqualTheirFormulas) {
  Rendered r = render(compile_text(kStyle), "builtin:sphere", kSize);
  const FloatImage diffuse = behavior(r, 0), specular = behavior(r, 1), silhouette = behavior(r, 2);
  const glm::vec3 l = glm::vec3(r.frame.lights.at("key"));
  int checked = 0;
  for (uint32_t y = 16; y < kSize; y += 23) {
    for (uint32_t x = 16; x < kSize; x += 29) {
      Hit h = trace(r.frame, kSize, x, y);
      if (!h.hit || glm::dot(h.n_view, h.v_view) < 0.2f) continue;  // the rim is checked below
      const double pi = std::numbers::pi;
      const double d = 1 - std::acos(std::clamp<double>(glm::dot(h.n_view, l), -1, 1)) / pi;
      const glm::vec3 half = glm::normalize(l + h.v_view);
      const double s = 1 - std::acos(std::clamp<double>(glm::dot(h.n_view, half), -1, 1)) / pi;
      const double sil = 1 - 2 * std::acos(std::clamp<double>(glm::dot(h.n_view, h.v_view), 0, 1)) / pi;
      // A 128 x 64 tessellation with interpolated normals: within about half a degree.
      EXPECT_NEAR(diffuse.at(x, y, 0), d, 4e-3) << x << "," << y;
      EXPECT_NEAR(specular.at(x, y, 0), s, 4e-3) << x << "," << y;
      EXPECT_NEAR(silhouette.at(x, y, 0), sil, 8e-3) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 25);
}

TEST_F(Parametrizations, SilhouetteGoesToZeroAtTheRim) {
  Rendered r = render(compile_text(kStyle), "builtin:sphere", kSize);
  const FloatImage silhouette = behavior(r, 2);
  const FloatImage normal = r.renderer->gbuffer().read_back(GBufferChannel::normal);
  int rims = 0;
  for (uint32_t y = kSize / 4; y < 3 * kSize / 4; y += 8) {
    uint32_t x = 0;
    while (x < kSize && normal.at(x, y, 3) < 0.5f) ++x;  // the first covered pixel of the row
    ASSERT_LT(x, kSize);
    EXPECT_LT(silhouette.at(x, y, 0), 0.2f) << "row " << y;
    EXPECT_GT(silhouette.at(kSize / 2, y, 0), 0.5f);
    ++rims;
  }
  EXPECT_GT(rims, 10);
}

TEST_F(Parametrizations, SphereCurvatureIsPositiveUniformAndResolutionIndependent) {
  // A small scale keeps p clear of saturation so kappa = atanh(2p - 1) / s can be read back.
  const std::string style = "stylc: 1\nparams: { curvature_scale: 0.05 }\nlayers:\n  - behavior: curvature\n";
  ViewSettings front;
  front.orbit.azimuth_deg = 0.001f;  // any fixed view; the sphere looks the same from all
  auto kappa = [&](uint32_t size) {
    Rendered r = render(compile_text(style), "builtin:sphere", size, front);
    const FloatImage p = behavior(r);
    std::vector<double> k;
    // The interior: within 60 % of the projected radius (found from coverage).
    const FloatImage normal = r.renderer->gbuffer().read_back(GBufferChannel::normal);
    uint32_t left = 0;
    while (normal.at(left, size / 2, 3) < 0.5f) ++left;
    const double radius = size / 2.0 - left;
    for (uint32_t y = 0; y < size; y += size / 32)
      for (uint32_t x = 0; x < size; x += size / 32) {
        const double dx = x + 0.5 - size / 2.0, dy = y + 0.5 - size / 2.0;
        if (std::sqrt(dx * dx + dy * dy) > 0.6 * radius) continue;
        k.push_back(std::atanh(2 * p.at(x, y, 0) - 1) / 0.05);
      }
    return k;
  };
  const std::vector<double> k512 = kappa(512), k1024 = kappa(1024);
  double mean512 = 0, mean1024 = 0;
  for (double v : k512) mean512 += v / k512.size();
  for (double v : k1024) mean1024 += v / k1024.size();
  EXPECT_GT(mean512, 0);
  for (double v : k512) EXPECT_NEAR(v, mean512, 0.1 * mean512);
  EXPECT_NEAR(mean1024, mean512, 0.05 * mean512);
}

TEST_F(Parametrizations, SphereThicknessIsLargestAtTheCentre) {
  Rendered r = render(compile_text("stylc: 1\nparams: { thickness_range: 2.5 }\nlayers:\n  - behavior: thickness\n"),
                      "builtin:sphere", kSize);
  const FloatImage t = behavior(r);
  // Through the middle of the projected disc the sphere is (nearly) a diameter thick.
  uint32_t cx = 0, cy = 0;
  float best = -1;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x)
      if (t.at(x, y, 0) > best) best = t.at(x, y, 0), cx = x, cy = y;
  EXPECT_NEAR(best, 2.0 / 2.5, 0.01);
  const FloatImage normal = r.renderer->gbuffer().read_back(GBufferChannel::normal);
  uint32_t left = 0;
  while (normal.at(left, kSize / 2, 3) < 0.5f) ++left;
  const double centre = kSize / 2.0;
  EXPECT_NEAR(cx + 0.5, centre, 0.1 * (centre - left));
  EXPECT_NEAR(cy + 0.5, centre, 0.1 * (centre - left));
  // And it falls off toward the rim along a row.
  EXPECT_GT(t.at(kSize / 2, kSize / 2, 0), t.at(left + (kSize / 2 - left) / 3, kSize / 2, 0));
  EXPECT_GT(t.at(left + (kSize / 2 - left) / 3, kSize / 2, 0), t.at(left + 1, kSize / 2, 0));
}

}  // namespace stylrun::test

namespace stylrun::test {

// quality.acos: approx trades a stated error for fewer instructions: on the GPU, the diffuse
// parametrization differs from the exact reference by the bound the snippet states, divided by
// pi (diffuse = 1 - acos / pi), and not by more.
TEST_F(Parametrizations, ApproximateAcosCostsItsStatedError) {
  const double stated[] = {0, 3.207e-3, 3.261e-4, 3.799e-5};
  for (int degree : {1, 2, 3}) {
    Rendered r = render(compile_text("stylc: 1\nquality: { acos: approx, acos_degree: " + std::to_string(degree) +
                                     " }\nlights: { key: { azimuth: 40, elevation: 25 } }\nlayers:\n  - behavior: diffuse\n"),
                        "builtin:sphere", 128);
    ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 1.0);
    const double err = report.entries.front().stats.max_abs;
    // The GPU adds its own float arithmetic on top (up to 5e-5 with the driver's acos).
    EXPECT_LE(err, stated[degree] / M_PI + 6e-5) << "degree " << degree;
    if (degree == 1) {
      EXPECT_GT(err, 0.5 * stated[degree] / M_PI) << "the approximation should be visible";
    }
  }
}

}  // namespace stylrun::test

namespace stylrun::test {

// Every setting of the curvature and map knobs renders what the CPU reference computes for it
// (the reference follows the stencil, width and filter, and uses the exact mapping, so the
// rational mapping is checked against the exact one), and precision: medium stays within the bar.
TEST_F(Parametrizations, EveryCurvatureAndMapKnobSettingMatchesTheReference) {
  const std::string body =
      "lights: { key: { azimuth: 30, elevation: 35 } }\nparams: { curvature_scale: 0.2 }\n"
      "maps:\n  bands: { stops: [[0, 0.1], [0.45, 0.5], [0.7, 0.9]], interpolation: constant, resolution: 16 }\n"
      "  warm: { stops: [[0, \"#201008\"], [1, \"#ffd0a0\"]], resolution: 16 }\n"
      "layers:\n  - { behavior: \"map(diffuse(key), bands)\", color_map: warm }\n"
      "  - { behavior: curvature, blend: overlay, opacity: 0.8 }\n";
  const char* settings[] = {"{}",
                            "{ curvature_stencil: box }",
                            "{ curvature_width: 2 }",
                            "{ curvature_stencil: box, curvature_width: 2 }",
                            "{ curvature_mapping: rational }",
                            "{ map_filter: nearest }",
                            "{ map_filter: linear }",
                            "{ precision: medium }"};
  FloatImage first;
  for (const char* q : settings) {
    Rendered r = render(compile_text(std::string("stylc: 1\nquality: ") + q + "\n" + body), "builtin:knot", 96);
    ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << q << "\n" << report.text();
    for (float v : r.color.pixels) ASSERT_TRUE(std::isfinite(v)) << q;
    if (first.pixels.empty()) {
      first = r.color;
      continue;
    }
    double diff = 0;
    for (size_t i = 0; i < first.pixels.size(); ++i) diff = std::max<double>(diff, std::abs(first.pixels[i] - r.color.pixels[i]));
    // Stencils, widths and filters are different estimates: they must show; medium and the
    // rational mapping stay within a few 8-bit steps of the default.
    const std::string s = q;
    if (s.find("medium") != std::string::npos || s.find("rational") != std::string::npos) {
      EXPECT_LE(diff, 3.0 / 255.0) << q;
    } else {
      EXPECT_GT(diff, 1.5 / 255.0) << q << ": the setting changed nothing";
    }
  }
}

}  // namespace stylrun::test

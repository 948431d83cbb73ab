// The CPU reference on the purpose-built hard G-buffer (hard_gbuffer.h): every IR node of a style
// that uses every parametrization, operator, noise and LIC field stays finite and in [0, 1] on
// every covered pixel, under extreme parameters and both kinds of view, and so does the image.
// Runs without Vulkan: the GPU hard-case tests compare against this reference, so it must not
// be the one producing NaN.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <string>

#include "hard_gbuffer.h"
#include "reference_evaluator.h"

namespace stylrun {
namespace {

stylc::CompileResult compile(const std::string& yaml) {
  stylc::CompileOptions o;
  o.style_path = "hard.yaml";
  o.style_text = yaml;
  o.output_path = "/nonexistent/hard.glsl";
  stylc::CompileResult r = stylc::compile(o);
  EXPECT_TRUE(r.ok) << r.diagnostics_text;
  return r;
}

void expect_finite_everywhere(const stylc::CompileResult& c, const GBufferImages& g, const UniformValues& u,
                              const std::string& what) {
  const ReferenceImage ref = evaluate_reference(c, g, u, {}, true);
  ASSERT_EQ(ref.nodes.size(), c.module.nodes.size());
  size_t checked = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t p = g.pixel(x, y);
      for (size_t i = 0; i < ref.nodes.size(); ++i) {
        if (!g.covered(x, y)) continue;
        const double v = ref.nodes[i][p];
        ASSERT_TRUE(std::isfinite(v)) << what << ": node " << i << " (" << stylc::ir::op_name(c.module.nodes[i].op)
                                      << ") at " << x << "," << y;
        // Every behavior operator keeps values in [0, 1] (docs/style-format.md).
        EXPECT_GE(v, 0.0) << what << ": node " << i << " at " << x << "," << y;
        EXPECT_LE(v, 1.0) << what << ": node " << i << " at " << x << "," << y;
        ++checked;
      }
      for (int ch = 0; ch < 4; ++ch) {
        const double v = ref.color[p * 4 + ch];
        ASSERT_TRUE(std::isfinite(v)) << what << ": colour at " << x << "," << y;
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
      }
    }
  }
  EXPECT_EQ(checked, c.module.nodes.size() * (g.width * g.height - 1)) << what;
  EXPECT_EQ(ref.color[3], 0.0) << what << ": the background pixel stays transparent";
}

}  // namespace

TEST(ReferenceHardGBuffer, EveryNodeIsFiniteAndInRangeOnEveryPixel) {
  const stylc::CompileResult c = compile(kEveryNodeStyle);
  ASSERT_TRUE(c.ok);
  // Every node kind survived the optimizer, so each is really evaluated.
  std::set<stylc::ir::Op> ops;
  for (const auto& n : c.module.nodes) ops.insert(n.op);
  for (stylc::ir::Op op : {stylc::ir::Op::Const, stylc::ir::Op::Diffuse, stylc::ir::Op::Specular, stylc::ir::Op::Silhouette,
                           stylc::ir::Op::Curvature, stylc::ir::Op::Thickness, stylc::ir::Op::Noise, stylc::ir::Op::Lic,
                           stylc::ir::Op::Multiply, stylc::ir::Op::Screen, stylc::ir::Op::Invert, stylc::ir::Op::Map,
                           stylc::ir::Op::Offset})
    EXPECT_TRUE(ops.count(op)) << "the style lost every " << stylc::ir::op_name(op) << " node";

  const GBufferImages g = hard_gbuffer();
  UniformValues u;
  u.lights = {{0, 0, -1, 1}, {1, 0, 0, 1}};
  // Orthographic (v = (0, 0, 1), so `behind` is exactly -v) and a perspective view; curvature
  // scales and thickness ranges at both extremes of what the format allows and beyond.
  for (const std::array<float, 4> view : {std::array<float, 4>{1, 1, 1, 0}, std::array<float, 4>{0.27f, 0.27f, 0, 0}}) {
    for (const float scale : {1e6f, 1e-6f, 0.0f, 1e30f}) {
      for (const float range : {0.25f, 1e-12f, 0.0f, 1e30f}) {
        u.view = view;
        u.param("curvature_scale") = scale;
        u.param("thickness_range") = range;
        expect_finite_everywhere(c, g, u, "view.z " + std::to_string(view[2]) + " scale " + std::to_string(scale) +
                                              " range " + std::to_string(range));
        if (HasFatalFailure()) return;
      }
    }
  }
}

TEST(ReferenceHardGBuffer, CurvatureAtScale1e6SaturatesAndAtScale1eMinus6StaysNearHalf) {
  const stylc::CompileResult c = compile("stylc: 1\nlayers:\n  - behavior: curvature\n");
  const GBufferImages g = hard_gbuffer();
  UniformValues u;
  u.view = {1, 1, 1, 0};
  u.param("curvature_scale") = 1e6f;
  const ReferenceImage big = evaluate_reference(c, g, u);
  u.param("curvature_scale") = 1e-6f;
  const ReferenceImage tiny = evaluate_reference(c, g, u);
  size_t saturated = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (!g.covered(x, y)) continue;
      const size_t p = g.pixel(x, y);
      // kappa is at most a few hundred per image height here: 1e-6 keeps p within 1e-3 of 0.5.
      EXPECT_NEAR(tiny.behaviors[0][p], 0.5, 1e-3) << x << "," << y;
      // Same sign of kappa at both scales: the two agree on which side of 0.5 they lie.
      const double b = big.behaviors[0][p] - 0.5, t = tiny.behaviors[0][p] - 0.5;
      EXPECT_TRUE(b * t > 0 || (b == 0 && t == 0)) << x << "," << y << ": " << b << " vs " << t;
      saturated += std::abs(b) > 0.499;
    }
  EXPECT_GT(saturated, 100u) << "scale 1e6 should push most pixels to 0 or 1";
}

}  // namespace stylrun

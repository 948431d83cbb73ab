// The distance parametrizations on the reference's hard cases (distance_hard_gbuffers.h): every
// node finite and in [0, 1] wherever the style pass draws, nothing drawn where it must not be,
// and the values the format gives where it names them.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <string>

#include "distance_hard_gbuffers.h"
#include "reference_evaluator.h"

namespace stylrun {
namespace {

stylc::CompileResult compile(const std::string& yaml) {
  stylc::CompileOptions o;
  o.style_path = "distance.yaml";
  o.style_text = yaml;
  o.output_path = "/nonexistent/distance.glsl";
  stylc::CompileResult r = stylc::compile(o);
  EXPECT_TRUE(r.ok) << r.diagnostics_text;
  return r;
}

// The value of the only node of `op` at pixel (x, y).
double node_of(const stylc::CompileResult& c, const ReferenceImage& ref, stylc::ir::Op op, const GBufferImages& g, int x, int y) {
  for (size_t i = 0; i < c.module.nodes.size(); ++i)
    if (c.module.nodes[i].op == op) return ref.nodes[i][g.pixel(x, y)];
  ADD_FAILURE() << "no " << stylc::ir::op_name(op) << " node";
  return -1;
}

size_t drawn_count(const ReferenceImage& ref) {
  size_t n = 0;
  for (uint8_t d : ref.drawn) n += d;
  return n;
}

}  // namespace

TEST(ReferenceDistanceHardCases, EveryNodeIsFiniteAndInRangeWhereDrawn) {
  for (const std::string& style : {std::string(kDistanceStyle), distance_style_half()}) {
    const stylc::CompileResult c = compile(style);
    ASSERT_TRUE(c.ok);
    ASSERT_TRUE(c.module.passes.distance.centre);
    UniformValues u;
    u.lights = {{0.3f, 0.4f, 0.866f, 1}};
    for (const std::array<float, 4> view : {std::array<float, 4>{1, 1, 1, 0}, std::array<float, 4>{0.27f, 0.27f, 0, 0}}) {
      u.view = view;
      for (const NamedGBuffer& h : distance_hard_gbuffers()) {
        const GBufferImages& g = h.g;
        const ReferenceImage ref = evaluate_reference(c, g, u, {}, true);
        for (int y = 0; y < g.height; ++y)
          for (int x = 0; x < g.width; ++x) {
            const size_t p = g.pixel(x, y);
            // Drawn: covered, or not covered and within the widest extend.
            EXPECT_TRUE(!g.covered(x, y) || ref.drawn[p]) << h.name << " " << x << "," << y;
            for (int ch = 0; ch < 4; ++ch) {
              const double v = ref.color[p * 4 + ch];
              ASSERT_TRUE(std::isfinite(v)) << h.name << ": colour at " << x << "," << y;
              EXPECT_TRUE(v >= 0 && v <= 1) << h.name << ": colour " << v << " at " << x << "," << y;
              EXPECT_TRUE(ref.drawn[p] || v == 0.0) << h.name << " " << x << "," << y;
            }
            if (!ref.drawn[p]) continue;
            for (size_t i = 0; i < ref.nodes.size(); ++i) {
              const double v = ref.nodes[i][p];
              ASSERT_TRUE(std::isfinite(v)) << h.name << ": node " << i << " (" << stylc::ir::op_name(c.module.nodes[i].op)
                                            << ") at " << x << "," << y;
              EXPECT_TRUE(v >= 0 && v <= 1) << h.name << ": node " << i << " = " << v << " at " << x << "," << y;
            }
          }
        using stylc::ir::Op;
        if (h.name == "no object") {
          EXPECT_EQ(drawn_count(ref), 0u);
        }
        if (h.name == "object filling the frame") {
          // No contour anywhere (the border is none): contour reads the distance as infinite,
          // sculpt is the reach over twice the reach.
          for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
              EXPECT_EQ(node_of(c, ref, Op::Contour, g, x, y), 1.0) << x << "," << y;
              EXPECT_EQ(node_of(c, ref, Op::Sculpt, g, x, y), 0.5) << x << "," << y;
            }
        }
        if (h.name == "one-pixel object") {
          EXPECT_EQ(node_of(c, ref, Op::Contour, g, 11, 8), 0.0);
          EXPECT_EQ(node_of(c, ref, Op::Sculpt, g, 11, 8), 0.0);
          // 256 at 1080 lines is 4.03 pixels at 17: the 49 pixels within 4 of it.
          EXPECT_EQ(drawn_count(ref), 49u);
        }
        if (h.name == "contours on the border") {
          // A pixel on the border beside the image's edge is no contour pixel.
          EXPECT_GT(node_of(c, ref, Op::Contour, g, 0, 7), 0.0);
          EXPECT_GT(node_of(c, ref, Op::Contour, g, 11, 16), 0.0);
        }
        if (h.name == "two objects touching" && c.module.passes.distance.settings.stride == 1) {
          // Both sides of the occluding contour between them (at half resolution a texel holds
          // one of its four pixels: the first).
          EXPECT_EQ(node_of(c, ref, Op::Contour, g, 12, 6), 0.0);
          EXPECT_EQ(node_of(c, ref, Op::Contour, g, 13, 6), 0.0);
          EXPECT_GT(node_of(c, ref, Op::Contour, g, 10, 6), 0.0);
        }
      }
    }
  }
}

// The probe's one-pixel evaluation (the live page) agrees with the image's, beyond the
// silhouette too, and inside the region the renderer drew only.
TEST(ReferenceDistanceHardCases, OnePixelEvaluationMatchesTheImageBeyondTheSilhouette) {
  const stylc::CompileResult c = compile(kDistanceStyle);
  UniformValues u;
  u.lights = {{0.3f, 0.4f, 0.866f, 1}};
  u.view = {0.27f, 0.27f, 0, 0};
  const GBufferImages g = distance_hard_gbuffers()[2].g;  // the one-pixel object at (11, 8)
  ASSERT_TRUE(g.covered(11, 8));
  const ReferenceImage image = evaluate_reference(c, g, u, {}, true);
  for (const auto& [x, y] : {std::pair{11, 8}, std::pair{13, 8}, std::pair{11, 4}, std::pair{14, 11}, std::pair{16, 8}}) {
    const ReferencePixel one = evaluate_reference_pixel(c, g, u, x, y);
    const size_t p = g.pixel(x, y);
    EXPECT_EQ(one.covered, image.drawn[p] != 0) << x << "," << y;
    for (int ch = 0; ch < 4; ++ch) EXPECT_EQ(one.color[ch], image.color[p * 4 + ch]) << x << "," << y;
    for (size_t i = 0; i < one.nodes.size(); ++i) EXPECT_EQ(one.nodes[i], image.nodes[i][p]) << x << "," << y;
  }
  EXPECT_TRUE(evaluate_reference_pixel(c, g, u, 13, 8).covered);   // 2 pixels away: within 4.03
  EXPECT_FALSE(evaluate_reference_pixel(c, g, u, 16, 8).covered);  // 5 away: beyond
  // Outside the region the renderer drew in, nothing is.
  ReferenceOptions region;
  region.region = {0, 0, 12, 17};
  EXPECT_FALSE(evaluate_reference_pixel(c, g, u, 13, 8, region).covered);
  EXPECT_TRUE(evaluate_reference_pixel(c, g, u, 10, 8, region).covered);
}

}  // namespace stylrun

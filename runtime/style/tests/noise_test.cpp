// Solid noise on the GPU: it sticks to the surface (two viewpoints see the same value at the same
// surface point; a moving light leaves it in place) and agrees with the CPU reference at small
// and very large model coordinates.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "stylc/noise.h"
#include "style_test_support.h"
#include "stylrun/mesh.h"

namespace stylrun::test {
namespace {

FloatImage node_view(Rendered& r, stylc::ir::Op op) {
  for (stylc::ir::NodeId id = 0; id < r.compiled.module.nodes.size(); ++id) {
    if (r.compiled.module.nodes[id].op != op) continue;
    std::string error;
    auto spirv = stylc::compile_debug_view(r.compiled, id, error);
    EXPECT_TRUE(spirv) << error;
    return r.renderer->run_with(*spirv, "noise");
  }
  ADD_FAILURE() << "no such node";
  return {};
}

const char* kNoiseStyle =
    "stylc: 1\nlights: { key: { azimuth: 30, elevation: 40 } }\n"
    "noise: { grain: { type: gradient, frequency: 3, octaves: 2, seed: 42, space: model } }\n"
    "layers:\n  - behavior: texture(diffuse, grain)\n";

}  // namespace

class Noise : public GpuTest {};

TEST_F(Noise, TwoNearbyViewpointsSeeTheSameValueAtTheSameSurfacePoint) {
  ViewSettings a, b;
  a.orbit.azimuth_deg = 30;
  a.orbit.elevation_deg = 20;
  b.orbit.azimuth_deg = 34;
  b.orbit.elevation_deg = 23;
  const uint32_t size = 128;
  Rendered ra = render(compile_text(kNoiseStyle), "builtin:knot", size, a);
  Rendered rb = render(compile_text(kNoiseStyle), "builtin:knot", size, b);
  const FloatImage na = node_view(ra, stylc::ir::Op::Noise), nb = node_view(rb, stylc::ir::Op::Noise);
  const FloatImage pa = ra.renderer->gbuffer().read_back(GBufferChannel::position);
  const FloatImage pb = rb.renderer->gbuffer().read_back(GBufferChannel::position);
  const stylc::NoiseParams params = stylc::noise_params(ra.compiled.style.noises[0], ra.compiled.style.quality);
  int matched = 0;
  for (uint32_t y = 0; y < size; y += 3) {
    for (uint32_t x = 0; x < size; x += 3) {
      if (pa.at(x, y, 3) < 0.5f) continue;
      // Re-project the surface point seen at (x, y) in view a into view b.
      const glm::vec3 p(pa.at(x, y, 0), pa.at(x, y, 1), pa.at(x, y, 2));
      const glm::vec4 clip = rb.frame.camera.projection * rb.frame.camera.view * glm::vec4(p, 1.0f);
      const float u = (clip.x / clip.w * 0.5f + 0.5f) * size, v = (clip.y / clip.w * 0.5f + 0.5f) * size;
      if (u < 0 || v < 0 || u >= size || v >= size) continue;
      const uint32_t bx = static_cast<uint32_t>(u), by = static_cast<uint32_t>(v);
      if (pb.at(bx, by, 3) < 0.5f) continue;
      const glm::vec3 q(pb.at(bx, by, 0), pb.at(bx, by, 1), pb.at(bx, by, 2));
      if (glm::length(q - p) > 0.03f) continue;  // occluded in b: another surface
      // Pixel centres of the two views never hit exactly one point, so the values differ by
      // exactly what the noise changes between the two nearby points, and by nothing a view
      // adds (a screen-space noise would differ by its whole range here).
      const double expected = stylc::evaluate_noise(params, q.x, q.y, q.z) - stylc::evaluate_noise(params, p.x, p.y, p.z);
      EXPECT_NEAR(nb.at(bx, by, 0) - na.at(x, y, 0), expected, 1e-4) << x << "," << y;
      ++matched;
    }
  }
  EXPECT_GT(matched, 100);
}

TEST_F(Noise, AMovingLightLeavesTheNoiseInPlace) {
  ViewSettings a, b;
  b.light_orbit_deg = 90;
  Rendered ra = render(compile_text(kNoiseStyle), "builtin:torus", 96, a);
  Rendered rb = render(compile_text(kNoiseStyle), "builtin:torus", 96, b);
  const FloatImage na = node_view(ra, stylc::ir::Op::Noise), nb = node_view(rb, stylc::ir::Op::Noise);
  EXPECT_EQ(na.pixels, nb.pixels);
  bool shading_moved = false;
  for (size_t i = 0; i < ra.color.pixels.size(); ++i) shading_moved = shading_moved || ra.color.pixels[i] != rb.color.pixels[i];
  EXPECT_TRUE(shading_moved);
}

TEST_F(Noise, AgreesWithTheCpuAtLargeModelCoordinates) {
  for (const float offset : {0.0f, 1e4f, 1e5f, 1e6f}) {
    // A 2 x 2 patch of the plane, moved far from the model origin.
    TempDir dir;
    std::ofstream obj(dir / "far.obj");
    obj.precision(9);
    for (int i = 0; i < 4; ++i) obj << "v " << offset + (i & 1 ? 1 : -1) << " " << offset + (i & 2 ? 1 : -1) << " " << offset << "\n";
    obj << "f 1 2 4\nf 1 4 3\n";
    obj.close();
    for (const char* type : {"type: gradient, frequency: 6, octaves: 4", "type: cellular, frequency: 9"}) {
      const std::string style = std::string("stylc: 1\nnoise: { n: { ") + type +
                                ", seed: 123, space: model } }\nlayers:\n  - behavior: texture(0.9, n)\n";
      ViewSettings front;
      front.orbit.azimuth_deg = 0;
      front.orbit.elevation_deg = 0.001f;
      Rendered r = render(compile_text(style), (dir / "far.obj").string(), 64, front);
      const FloatImage gpu = node_view(r, stylc::ir::Op::Noise);
      const FloatImage pos = r.renderer->gbuffer().read_back(GBufferChannel::position);
      const stylc::NoiseParams p = stylc::noise_params(r.compiled.style.noises[0], r.compiled.style.quality);
      int covered = 0;
      double lo = 1, hi = 0;
      for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
          if (pos.at(x, y, 3) < 0.5f) continue;
          const double cpu = stylc::evaluate_noise(p, pos.at(x, y, 0), pos.at(x, y, 1), pos.at(x, y, 2));
          ASSERT_NEAR(gpu.at(x, y, 0), cpu, 1e-5) << type << " at offset " << offset << ", pixel " << x << "," << y;
          lo = std::min(lo, cpu);
          hi = std::max(hi, cpu);
          ++covered;
        }
      EXPECT_GT(covered, 1000) << offset;
      EXPECT_GT(hi - lo, 0.2) << type << " at " << offset << ": the noise must not collapse";
    }
  }
}

}  // namespace stylrun::test

namespace stylrun::test {

// quality.noise_subpixel: drop fades out the octaves finer than a pixel: the GPU agrees with the
// reference (which computes the same footprint), the fine octaves' energy goes, and the coarse
// structure stays (the field moves by less than the dropped octaves' weight).
TEST_F(Noise, DroppingSubpixelOctavesRemovesOnlyTheFineOnes) {
  const std::string body =
      "noise: { fine: { type: gradient, frequency: 3, octaves: 8, gain: 0.7, seed: 9 } }\n"
      "layers:\n  - behavior: texture(0.9, fine)\n";
  const uint32_t size = 96;
  Rendered keep = render(compile_text("stylc: 1\n" + body), "builtin:sphere", size);
  Rendered drop = render(compile_text("stylc: 1\nquality: { noise_subpixel: drop }\n" + body), "builtin:sphere", size);
  ASSERT_NE(drop.compiled.glsl.find("stylc_noise_footprint(px, size, position)"), std::string::npos);
  ASSERT_EQ(keep.compiled.glsl.find("stylc_noise_footprint"), std::string::npos) << "keep pays nothing for it";
  ValidationReport report = validate(*drop.renderer, drop.compiled, drop.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << report.text();
  const FloatImage a = node_view(keep, stylc::ir::Op::Noise), b = node_view(drop, stylc::ir::Op::Noise);
  const FloatImage pos = keep.renderer->gbuffer().read_back(GBufferChannel::position);
  double rough_keep = 0, rough_drop = 0, moved = 0;
  int pairs = 0;
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x + 1 < size; ++x) {
      if (pos.at(x, y, 3) < 0.5f || pos.at(x + 1, y, 3) < 0.5f) continue;
      ASSERT_TRUE(std::isfinite(b.at(x, y, 0)));
      rough_keep += std::abs(a.at(x + 1, y, 0) - a.at(x, y, 0));
      rough_drop += std::abs(b.at(x + 1, y, 0) - b.at(x, y, 0));
      moved = std::max<double>(moved, std::abs(a.at(x, y, 0) - b.at(x, y, 0)));
      ++pairs;
    }
  ASSERT_GT(pairs, 2000);
  // Octaves 3..7 (frequencies 24..384 against a pixel of ~0.03 model units) carry most of the
  // pixel-to-pixel change; without them the field is markedly smoother.
  EXPECT_LT(rough_drop, 0.6 * rough_keep) << rough_drop / pairs << " vs " << rough_keep / pairs;
  EXPECT_GT(moved, 0.01) << "the knob must change something";
  EXPECT_LT(moved, 0.35) << "the coarse octaves stay";
}

}  // namespace stylrun::test

namespace stylrun::test {

// Noise space (RR-9225 fig. 17, a style carried across objects): in object space, noise is
// evaluated at (p - centre) / radius of the mesh's bounding sphere, so one mesh at two sizes and
// places (its camera framing it the same way) gives the same image; in model space it does not.
// Both through the reference (--validate) as well.
TEST_F(Noise, ObjectSpaceNoiseTransfersAcrossScaleAndPlacementModelSpaceDoesNot) {
  TempDir dir;
  const Mesh sphere = load_mesh("builtin:sphere");
  for (const auto& [name, scale, shift] : {std::tuple{"unit.obj", 1.0f, 0.0f}, std::tuple{"small.obj", 0.07f, 3.0f}}) {
    std::ofstream obj(dir / name);
    obj.precision(9);
    for (const glm::vec3& p : sphere.positions) obj << "v " << p.x * scale + shift << " " << p.y * scale << " " << p.z * scale << "\n";
    for (size_t i = 0; i + 2 < sphere.indices.size(); i += 3)
      obj << "f " << sphere.indices[i] + 1 << " " << sphere.indices[i + 1] + 1 << " " << sphere.indices[i + 2] + 1 << "\n";
  }
  for (const char* space : {"object", "model"}) {
    const std::string style = std::string("stylc: 1\nlights: { key: { azimuth: 30, elevation: 40 } }\n") +
                              "noise: { grain: { type: gradient, frequency: 4, octaves: 3, seed: 5, space: " + space +
                              " } }\nlayers:\n  - behavior: offset(diffuse(key), grain, 0.4)\n";
    Rendered unit = render(compile_text(style), (dir / "unit.obj").string(), 96);
    Rendered small = render(compile_text(style), (dir / "small.obj").string(), 96);
    for (Rendered* r : {&unit, &small}) {
      const ValidationReport report = validate(*r->renderer, r->compiled, r->frame, 2.0 / 255.0);
      EXPECT_TRUE(report.passed()) << space << ": " << report.text();
    }
    double worst = 0;
    for (size_t i = 0; i < unit.color.pixels.size(); ++i)
      worst = std::max(worst, static_cast<double>(std::abs(unit.color.pixels[i] - small.color.pixels[i])));
    if (std::string(space) == "object") EXPECT_LT(worst, 2.0 / 255.0) << "object space must transfer";
    else EXPECT_GT(worst, 0.1) << "model space sees 14 times the frequency on the small sphere";
  }
}

}  // namespace stylrun::test

namespace stylrun::test {

// space: screen on the GPU: at two zooms of the plane, every pixel equals the CPU twin of the
// shader's noise (evaluate_zoom_noise at noise_p, from the G-buffer's position and depth and the
// frame's view and object uniforms), so the zoom measurements of compiler/tests/zoom_noise_test.cpp
// hold for what is drawn.
TEST_F(Noise, ScreenSpaceAgreesWithTheCpuAtEveryZoom) {
  const std::string style =
      "stylc: 1\nnoise: { n: { type: gradient, frequency: 40, octaves: 2, gain: 0.7, seed: 5, space: screen } }\n"
      "layers:\n  - behavior: texture(0.9, n)\n";
  for (const float distance : {3.6f, 1.8f}) {
    ViewSettings v;
    v.orbit.azimuth_deg = 10;
    v.orbit.elevation_deg = 20;
    v.orbit.distance = distance;
    Rendered r = render(compile_text(style), "builtin:plane", 64, v);
    const FloatImage gpu = node_view(r, stylc::ir::Op::Noise);
    const FloatImage pos = r.renderer->gbuffer().read_back(GBufferChannel::position);
    const FloatImage depth = r.renderer->gbuffer().read_back(GBufferChannel::depth);
    const stylc::NoiseParams p = stylc::noise_params(r.compiled.style.noises[0], r.compiled.style.quality);
    const glm::vec4 o = r.frame.object, view = r.frame.view;
    int covered = 0;
    for (uint32_t y = 0; y < 64; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        if (pos.at(x, y, 3) < 0.5f) continue;
        const float h = stylc::noise_detail::zoom_view_height(depth.at(x, y, 0), view.y, view.z, o.w);
        const double cpu = stylc::evaluate_zoom_noise(p, (pos.at(x, y, 0) - o.x) * o.w, (pos.at(x, y, 1) - o.y) * o.w,
                                                      (pos.at(x, y, 2) - o.z) * o.w, h);
        ASSERT_NEAR(gpu.at(x, y, 0), cpu, 1e-5) << "distance " << distance << ", pixel " << x << "," << y;
        ++covered;
      }
    EXPECT_GT(covered, 2000) << distance;
  }
}

}  // namespace stylrun::test

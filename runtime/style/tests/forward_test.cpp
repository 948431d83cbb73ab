// The forward variant (docs/forward.md) against the deferred one: every example style rendered
// both ways on Vulkan, on a built-in and a shared mesh, with the same camera and lights. The
// forward material reads its fragment's values from the varyings in float32 where the deferred
// pass reads them from the G-buffer (the normal in float16), so the two differ by rounding: under
// 1.6/255 everywhere in 14 of the 18 styles (measured). The other four (cel, specular-cells,
// toon-cells, toon-jitter) have maps that step within one atlas texel, which turn that rounding
// into a few 255ths on a few pixels: at most 25 of 4104 covered pixels and 4.8/255, measured.
// Every style is held to 2/255 on 99.5 % of the covered pixels and 6/255 on all of them; and a
// style that needs no prepass, against deferred passes over a float32 G-buffer, to 2/255 on
// every covered pixel, which shows the float16 normal is the whole difference. A style reading
// shadow(L) may have a pixel or two on a shadow's edge off by more: there the float16 normal moves
// the slope-scaled bias enough to flip one tap of the filter, a ninth of the way through a toon
// map's steps (toon-shadow: 1 pixel of 4227 on the knot, 65/255; none on Suzanne; measured), so
// those are held to 0.1 % of the covered pixels beyond 6/255 instead.
#include <gtest/gtest.h>

#include <filesystem>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

struct Difference {
  size_t covered = 0;       // in both images
  size_t coverage_differs = 0;
  size_t above = 0;         // covered pixels off by more than the bound
  double worst = 0;
  uint32_t worst_x = 0, worst_y = 0;
  double sum = 0;           // of the covered pixels' differences
  double mean() const { return covered ? sum / static_cast<double>(covered) : 0.0; }
};

double pixel_difference(const FloatImage& a, size_t i, const FloatImage& b, size_t j) {
  double e = 0;
  for (int c = 0; c < 4; ++c) e = std::max(e, static_cast<double>(std::abs(a.pixels[i + c] - b.pixels[j + c])));
  return e;
}

Difference compare(const FloatImage& a, const FloatImage& b, double bound) {
  Difference d;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      const size_t i = (size_t{y} * a.width + x) * 4;
      const bool ca = a.pixels[i + 3] > 0.0f, cb = b.pixels[i + 3] > 0.0f;
      if (ca != cb) ++d.coverage_differs;
      if (!ca || !cb) continue;
      ++d.covered;
      const double e = pixel_difference(a, i, b, i);
      d.sum += e;
      if (e > d.worst) {
        d.worst = e;
        d.worst_x = x;
        d.worst_y = y;
      }
      d.above += e > bound;
    }
  return d;
}

class ForwardTest : public testing::TestWithParam<std::string> {};

TEST_P(ForwardTest, MatchesDeferredOnCoveredPixels) {
  // A layer drawn beyond the silhouette is a located error in forward mode
  // (docs/style-format.md, "Beyond the silhouette"): stylc's own tests check that one.
  const stylc::CompileResult c = compile_file(GetParam());
  for (const stylc::ir::Layer& l : c.module.layers)
    if (l.extend > 0) GTEST_SKIP() << "layer '" << l.name << "' extends beyond the silhouette: deferred only";
  std::vector<std::string> meshes = {"builtin:knot"};
  if (std::filesystem::exists(mesh_dir()))
    meshes.push_back((mesh_dir() / "suzanne.gltf").string());
  else
    std::cout << "skipped: the comparison on suzanne.gltf (no shared meshes at " << mesh_dir() << ")\n";
  for (const std::string& mesh : meshes) {
    const Rendered deferred = render(compile_file(GetParam()), mesh, 128);
    const Rendered forward = render(compile_file(GetParam(), stylc::ShadingMode::Forward), mesh, 128);
    const Difference d = compare(deferred.color, forward.color, 2.0 / 255.0);
    // A style that needs no prepass, against the same deferred passes over a G-buffer whose
    // normal and tangent are float32: the difference above was the float16 storage's, and
    // without it every covered pixel is within 2/255. (A style with prepasses reads its own
    // float16 G-buffer in both modes.)
    if (forward.plan->passes.size() == 1) {
      const Rendered exact = render(compile_file(GetParam()), mesh, 128, {}, RowOrder::down, GBufferPrecision::float32);
      const Difference e = compare(exact.color, forward.color, 2.0 / 255.0);
      EXPECT_EQ(e.above, 0u) << mesh << ": against a float32 G-buffer, worst " << e.worst * 255 << "/255 at ("
                             << e.worst_x << ", " << e.worst_y << ")";
    }
    std::cout << std::filesystem::path(GetParam()).stem().string() << " on " << mesh << ": " << d.covered
              << " covered, " << d.above << " above 2/255, worst " << d.worst * 255 << "/255 at (" << d.worst_x << ", "
              << d.worst_y << ")\n";
    EXPECT_GT(d.covered, 128u * 128u / 20) << mesh;
    EXPECT_EQ(d.coverage_differs, 0u) << "both modes rasterize the same triangles";
    EXPECT_LE(d.above, d.covered / 200) << mesh << ": more than 0.5 % of the covered pixels off by more than 2/255";
    if (c.requirements.shadows.empty())
      EXPECT_LE(d.worst, 6.0 / 255.0) << mesh << ": worst at (" << d.worst_x << ", " << d.worst_y << ")";
    else
      EXPECT_LE(compare(deferred.color, forward.color, 6.0 / 255.0).above, d.covered / 1000) << mesh << ": beyond 6/255";
  }
}

INSTANTIATE_TEST_SUITE_P(Styles, ForwardTest, testing::ValuesIn(example_styles()), style_test_name);

}  // namespace
}  // namespace stylrun::test

namespace stylrun::test {
namespace {

// quality.curvature_estimator: the derivative approximation and the mesh's own curvature, each
// checked against the reference in deferred mode and forward against deferred, on the knot and
// on spot (flat normals from glTF: the stencil sees every facet there, the mesh estimate none).
class CurvatureEstimatorTest : public testing::TestWithParam<std::string> {};

stylc::CompileResult compile_forward_text(const std::string& style, bool prepasses) {
  stylc::CompileOptions o;
  o.style_path = "test.yaml";
  o.style_text = style;
  o.target = "spirv";
  o.output_path = "/nonexistent/out.spv";
  o.mode = stylc::ShadingMode::Forward;
  o.prepasses = prepasses;
  stylc::CompileResult r = stylc::compile(o);
  EXPECT_TRUE(r.ok) << r.diagnostics_text;
  return r;
}

TEST_P(CurvatureEstimatorTest, ValidatesAndMatchesAcrossModes) {
  const std::string style = "stylc: 1\nparams: { curvature_scale: 0.1 }\nquality: { curvature_estimator: " + GetParam() +
                            " }\nlayers:\n  - behavior: curvature\n";
  std::vector<std::string> meshes = {"builtin:knot"};
  if (std::filesystem::exists(mesh_dir()))
    meshes.push_back((mesh_dir() / "spot.gltf").string());
  else
    std::cout << "skipped: the comparison on spot.gltf (no shared meshes at " << mesh_dir() << ")\n";
  for (const std::string& mesh : meshes) {
    Rendered deferred = render(compile_text(style), mesh, 128);
    const ValidationReport report = validate(*deferred.renderer, deferred.compiled, deferred.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << mesh << "\n" << report.text();
    stylc::CompileResult fc = compile_forward_text(style, false);  // neither estimator needs a prepass
    ASSERT_TRUE(fc.ok);
    const Rendered forward = render(std::move(fc), mesh, 128);
    const Difference d = compare(deferred.color, forward.color, 2.0 / 255.0);
    EXPECT_GT(d.covered, 128u * 128u / 20) << mesh;
    std::cout << GetParam() << " on " << mesh << ": forward against deferred: " << d.above << " of " << d.covered
              << " above 2/255, mean " << d.mean() * 255 << "/255, worst " << d.worst * 255 << "/255\n";
    if (GetParam() == "mesh") {
      EXPECT_EQ(d.above, 0u) << mesh << ": worst " << d.worst * 255 << "/255";
    }
    // The derivatives are the quad's, and a quad's pixels see different things in the two modes:
    // deferred, the neighbouring triangle's normal (or the background's) from the G-buffer;
    // forward, the current triangle's varyings extrapolated into helper pixels, so a flat-shaded
    // mesh has none. Measured: a mean of 18.6/255 apart on the knot, 64/255 on spot (docs/forward.md).
    // Checked instead: the forward estimate's sign, on the sphere, convex everywhere.
  }
  if (GetParam() == "derivatives") {
    stylc::CompileResult fc = compile_forward_text(style, true);
    ASSERT_TRUE(fc.ok);
    const Rendered sphere = render(std::move(fc), "builtin:sphere", 128);
    double sum = 0;
    size_t covered = 0;
    for (size_t i = 0; i < sphere.color.pixels.size(); i += 4)
      if (sphere.color.pixels[i + 3] > 0.5f) {
        sum += sphere.color.pixels[i];
        ++covered;
      }
    ASSERT_GT(covered, 1000u);
    EXPECT_GT(sum / static_cast<double>(covered), 0.6) << "a sphere is convex: curvature above 0.5";
  }
}

INSTANTIATE_TEST_SUITE_P(Estimators, CurvatureEstimatorTest, testing::Values("derivatives", "mesh"));

}  // namespace
}  // namespace stylrun::test

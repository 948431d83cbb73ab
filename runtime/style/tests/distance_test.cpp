// The distance passes (docs/style-format.md, "Distance to contours" and "Beyond the
// silhouette") on the GPU against the CPU twin (runtime/reference/distance_twin.h): the example
// styles on a built-in and two shared meshes, at an odd size, with the quality knobs, a glow
// beyond the object's rectangle, and the debug views of the distances.
#include <algorithm>
#include <filesystem>

#include "stylc/distance.h"
#include "style_test_support.h"
#include "stylrun/camera.h"
#include "stylrun/image_io.h"
#include "stylrun/mesh.h"

namespace stylrun::test {
namespace {

constexpr double kDefaultTolerance = 2.0 / 255.0;  // stylrun --validate's

std::string style_path(const char* name) { return std::string(STYLC_SOURCE_DIR) + "/styles/" + name + ".yaml"; }

Rendered render_sized(stylc::CompileResult compiled, const std::string& mesh, uint32_t width, uint32_t height) {
  return render(std::move(compiled), mesh, VkExtent2D{width, height});
}

size_t covered_pixels(const StyleRenderer& renderer) {
  const GBufferImages g = read_gbuffer(renderer.gbuffer());
  size_t n = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) n += g.covered(x, y);
  return n;
}

void expect_valid(const Rendered& r, const std::string& what) {
  ValidationReport report = validate(*r.renderer, r.compiled, r.frame, kDefaultTolerance);
  EXPECT_TRUE(report.passed()) << what << "\n" << report.text();
  const ErrorStats& final_stats = report.entries.back().stats;
  EXPECT_GT(final_stats.covered, 200u) << what;
  // A style drawn beyond the silhouette is compared there too (unless its reach, distance_max,
  // is about a pixel here: farther seeds read as none).
  const size_t covered = covered_pixels(*r.renderer);
  const double height = r.renderer->gbuffer().extent().height;
  const bool beyond = r.plan->extend > 0 && r.compiled.module.passes.distance.settings.reach * height / 1080 > 2;
  if (beyond) {
    EXPECT_GT(final_stats.covered, covered + 50) << what;
  } else if (r.plan->extend > 0) {
    EXPECT_GE(final_stats.covered, covered) << what;
  } else {
    EXPECT_EQ(final_stats.covered, covered) << what;
  }
}

class DistanceStyle : public GpuTest, public testing::WithParamInterface<std::string> {};

TEST_P(DistanceStyle, MatchesTheTwinOnABuiltinAndTwoSharedMeshes) {
  std::vector<std::string> meshes{"builtin:sphere"};
  const auto dir = mesh_dir();
  if (std::filesystem::exists(dir))
    for (const char* m : {"suzanne.gltf", "spot.gltf"}) meshes.push_back((dir / m).string());
  for (const std::string& mesh : meshes) {
    expect_valid(render_sized(compile_file(GetParam()), mesh, 96, 96), GetParam() + " on " + mesh + " at 96x96");
    expect_valid(render_sized(compile_file(GetParam()), mesh, 97, 61), GetParam() + " on " + mesh + " at 97x61");
  }
  if (meshes.size() == 1) GTEST_SKIP() << "no shared meshes at " << dir;
}

INSTANTIATE_TEST_SUITE_P(Styles, DistanceStyle,
                         testing::Values(style_path("ink-outline"), style_path("glow"), style_path("sculptural-light")),
                         style_test_name);

class DistanceKnobs : public GpuTest {};

TEST_F(DistanceKnobs, HalfResolutionAndAnExtraStepMatchTheTwin) {
  const struct {
    const char* style;
    const char* knob;
  } cases[] = {{"glow", "distance_resolution=half"},
               {"sculptural-light", "distance_resolution=half"},
               {"ink-outline", "distance_passes=jfa+1"},
               {"sculptural-light", "distance_passes=1+jfa"},
               {"glow", "distance_max=8"}};
  for (const auto& c : cases) {
    const stylc::CompileResult compiled = compile_file(style_path(c.style), {c.knob});
    const bool half = std::string(c.knob) == "distance_resolution=half";
    EXPECT_EQ(compiled.module.passes.distance.settings.stride, half ? 2 : 1) << c.knob;
    expect_valid(render_sized(compile_file(style_path(c.style), {c.knob}), "builtin:sphere", 97, 61),
                 std::string(c.style) + " with " + c.knob);
  }
}

// Beyond the silhouette a layer reads everything at the nearest contour pixel: the G-buffer
// (normal, depth, position, tangent, back depth), the view vector, noise (with its footprint),
// LIC, and curvature from the derivatives of the quad's values there.
TEST_F(DistanceKnobs, ExtendingLayersReadEverythingAtTheContourPixel) {
  const std::string style = R"yaml(stylc: 1
name: extend-everything
lights:
  key: { azimuth: 35, elevation: 40 }
noise:
  grain: { type: gradient, frequency: 40, octaves: 3, seed: 3 }
  grooves: { type: gradient, frequency: 60, octaves: 2, seed: 9, lic: { field: tangent, length: 12, steps: 8 } }
quality: { curvature_estimator: derivatives, noise_subpixel: drop }
maps:
  fade: { stops: [[0, 1], [1, 0]] }
  warm: { stops: [[0, "#ff800000"], [1, "#ffe0a0ff"]] }
layers:
  - { name: halo, behavior: "map(outside, fade) * screen(specular(key), curvature, silhouette)", color_map: warm, extend: 40 }
  - { name: grain, behavior: "texture(map(outside, fade), grain)", blend: screen, opacity: 0.6, extend: 20 }
  - { name: streaks, behavior: "offset(thickness, grooves, 0.5)", blend: multiply, extend: 30 }
  - { name: body, behavior: "diffuse(key)", blend: overlay, opacity: 0.5 }
)yaml";
  std::vector<std::string> meshes{"builtin:torus"};
  if (std::filesystem::exists(mesh_dir())) meshes.push_back((mesh_dir() / "suzanne.gltf").string());
  for (const std::string& mesh : meshes) expect_valid(render_sized(compile_text(style), mesh, 97, 61), mesh);
}

// The renderer grows its scissor by the widest extend: a glow pixel beyond the object's own
// screen rectangle is drawn, as the twin says.
TEST_F(DistanceKnobs, AGlowIsDrawnBeyondTheObjectsRectangle) {
  const std::string style = R"yaml(stylc: 1
name: wide-glow
maps:
  fade: { stops: [[0.0, 1.0], [1.0, 0.0]] }
  white: { stops: [[0.0, "#ffffff00"], [1.0, "#ffffffff"]] }
layers:
  - { name: glow, behavior: "map(outside, fade)", color_map: white, extend: 200 }
  - { name: body, behavior: diffuse(key) }
lights:
  key: { azimuth: 35, elevation: 40 }
)yaml";
  const uint32_t size = 96;
  ViewSettings far;  // the sphere small in the frame, its rectangle well inside
  far.orbit.azimuth_deg = 30;
  far.orbit.elevation_deg = 20;
  far.orbit.distance = 6;
  Rendered r = render(compile_text(style), "builtin:sphere", VkExtent2D{size, size}, far);
  const Mesh mesh = load_mesh("builtin:sphere");
  const VkRect2D object = screen_bounds(r.frame.camera, bounding_sphere(mesh), size, size);
  ASSERT_GT(object.offset.x, 2) << "the sphere's rectangle should leave room around it";
  const ReferenceImage ref = evaluate_reference(r.compiled, read_gbuffer(r.renderer->gbuffer()),
                                                reference_uniforms(r.compiled.style, r.frame), bounded_reference(r.renderer.get()));
  size_t beyond = 0;
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      const bool inside = static_cast<int>(x) >= object.offset.x && static_cast<int>(y) >= object.offset.y &&
                          x < object.offset.x + object.extent.width && y < object.offset.y + object.extent.height;
      const size_t p = static_cast<size_t>(y) * size + x;
      if (inside || !(ref.color[p * 4 + 3] > 0.1)) continue;
      ++beyond;
      EXPECT_NEAR(r.color.at(x, y, 3), ref.color[p * 4 + 3], kDefaultTolerance) << x << "," << y;
    }
  EXPECT_GT(beyond, 100u);
  ValidationReport report = validate(*r.renderer, r.compiled, r.frame, kDefaultTolerance);
  EXPECT_TRUE(report.passed()) << report.text();
}

bool on_silhouette(const GBufferImages& g, int x, int y) {
  if (!g.covered(x, y)) return false;
  for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}})
    if (x + dx >= 0 && y + dy >= 0 && x + dx < g.width && y + dy < g.height && !g.covered(x + dx, y + dy)) return true;
  return false;
}

class DistanceViews : public GpuTest {};

// A debug view runs over the last frame's distance passes: a node's view is what the style pass
// computes (contour 0 on the silhouette, where the ink is), beyond the silhouette too.
TEST_F(DistanceViews, ANodesViewIsWhatTheStylePassComputes) {
  for (const char* style : {"ink-outline", "glow"}) {
    Rendered r = render_sized(compile_file(style_path(style)), "builtin:sphere", 64, 64);
    const GBufferImages g = read_gbuffer(r.renderer->gbuffer());
    const ReferenceImage ref =
        evaluate_reference(r.compiled, g, reference_uniforms(r.compiled.style, r.frame), bounded_reference(r.renderer.get()), true);
    size_t compared = 0, silhouette = 0;
    for (stylc::ir::NodeId id = 0; id < r.compiled.module.nodes.size(); ++id) {
      const stylc::ir::Op op = r.compiled.module.nodes[id].op;
      if (op != stylc::ir::Op::Contour && op != stylc::ir::Op::Outside) continue;
      std::string error;
      const auto spirv = stylc::compile_debug_view(r.compiled, id, error);
      ASSERT_TRUE(spirv) << error;
      const FloatImage view = r.renderer->run_with(*spirv, "view");
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
          const size_t p = g.pixel(x, y);
          if (!ref.drawn[p]) continue;
          ++compared;
          EXPECT_NEAR(view.at(x, y, 0), ref.nodes[id][p], 1e-6) << style << " " << x << "," << y;
          if (op == stylc::ir::Op::Contour && on_silhouette(g, x, y)) {
            ++silhouette;
            EXPECT_EQ(view.at(x, y, 0), 0.0f) << style << " " << x << "," << y;
          }
        }
    }
    EXPECT_GT(compared, 1000u) << style;
    EXPECT_TRUE(std::string(style) != "ink-outline" || silhouette > 100u) << silhouette;
  }
}

// stylrun --debug-views writes the distances the floods hold beside the parametrizations made
// of them: contour = min(distance / contour_width, 1), the distance 0 on the silhouette.
TEST_F(DistanceViews, StylrunWritesTheDistancesAsViews) {
  TempDir dir;
  const Result r = run("styles/ink-outline.yaml --mesh builtin:sphere --size 64x64 --debug-views " + (dir / "ink").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const stylc::CompileResult ink = compile_file(style_path("ink-outline"));
  const auto width_param = ink.module.find_param("contour_width");
  ASSERT_TRUE(width_param);
  const auto width = static_cast<float>(ink.module.param(*width_param).value);
  const FloatImage normal = read_image(dir / "ink" / "gbuffer_normal.exr");
  const FloatImage distance = read_image(dir / "ink" / "distance_contour.exr");
  const FloatImage contour = read_image(dir / "ink" / "param_contour.exr");
  EXPECT_TRUE(std::filesystem::exists(dir / "ink" / "distance_contour.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "ink" / "distance_centre.exr"));  // no sculpt
  size_t silhouette = 0, inside = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x) {
      if (!(normal.at(x, y, 3) > 0.5f)) continue;
      bool edge = false;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}})
        edge = edge || !(normal.at(x + dx, y + dy, 3) > 0.5f);  // the sphere does not reach the border
      const float d = distance.at(x, y, 3) > 0.5f ? distance.at(x, y, 0) : stylc::kFar;
      EXPECT_FLOAT_EQ(contour.at(x, y, 0), stylc::contour_value(d, width)) << x << "," << y;
      EXPECT_TRUE(!edge || d == 0.0f) << x << "," << y << ": " << d;
      silhouette += edge;
      inside += !edge;
    }
  EXPECT_GT(silhouette, 100u);
  EXPECT_GT(inside, 1000u);
  const Result s = run("styles/sculptural-light.yaml --mesh builtin:sphere --size 32x32 --debug-views " + (dir / "sculpt").string());
  ASSERT_EQ(s.status, 0) << s.out;
  const FloatImage centre = read_image(dir / "sculpt" / "distance_centre.exr");
  float nearest = stylc::kFar;
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 32; ++x)
      if (centre.at(x, y, 3) > 0.5f) nearest = std::min(nearest, centre.at(x, y, 0));
  EXPECT_EQ(nearest, 0.0f) << "a centre-line pixel is its own nearest";
}

}  // namespace
}  // namespace stylrun::test

// Every example style on every built-in mesh and every shared real mesh renders with zero
// validation-layer messages and matches the CPU reference within 2/255, layer by layer.
#include <filesystem>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

class EveryStyle : public GpuTest, public testing::WithParamInterface<std::string> {};

void render_and_validate(const std::string& style, const std::string& mesh) {
  Rendered r = render(compile_file(style), mesh, 96);
  ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255.0);
  EXPECT_TRUE(report.passed()) << style << " on " << mesh << "\n" << report.text();
  const ErrorStats& final_stats = report.entries.back().stats;
  EXPECT_GT(final_stats.covered, 500u) << "the mesh should fill a good part of the frame";
  EXPECT_EQ(final_stats.non_finite, 0u);
}

}  // namespace

TEST_P(EveryStyle, OnBuiltinMeshes) {
  for (const char* mesh : {"builtin:sphere", "builtin:torus", "builtin:knot"}) render_and_validate(GetParam(), mesh);
}

TEST_P(EveryStyle, OnSharedMeshes) {
  const auto dir = mesh_dir();
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared meshes at " << dir;
  for (const char* mesh : {"spot.gltf", "stanford-bunny.gltf", "suzanne.gltf", "teapot.gltf"})
    render_and_validate(GetParam(), (dir / mesh).string());
}

INSTANTIATE_TEST_SUITE_P(Styles, EveryStyle, testing::ValuesIn(example_styles()), style_test_name);

}  // namespace stylrun::test

// quality.surface_scale end to end (docs/style-format.md, "Surface scale"): the mesh stylrun draws
// and exports for a style at a scale carries the normals the format's smoothing gives, computed
// here by the exact solve (smoothing_reference.h) from the exported positions alone; the same
// mesh without the knob keeps its own normals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "harness.h"
#include "shadow_reference.h"
#include "smoothing_reference.h"

namespace {
namespace fs = std::filesystem;
using namespace independent;

struct Angles {
  double mean = 0, worst = 0;
};

// stylrun's exported normals for `style` on the knot, against the exact smoothing at `scale`.
Angles exported_against_reference(const std::string& style, double scale) {
  const fs::path dir = fs::temp_directory_path() / ("surface-scale-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string failed =
      run_ok(std::string(STYLRUN_BINARY) + " " + style + " --mesh builtin:knot --size 16x16" + " --export-mesh " +
             (dir / "mesh.gltf").string() + " -o " + (dir / "out.png").string());
  EXPECT_EQ(failed, "");
  const Triangles t = read_gltf_triangles(dir / "mesh.gltf");
  fs::remove_all(dir);
  EXPECT_EQ(t.normals.size(), t.vertices.size());
  if (t.normals.empty() || t.normals.size() != t.vertices.size()) return {180, 180};
  std::vector<stylc::independent::Vec3> positions;
  for (const auto& v : t.vertices) positions.push_back({v[0], v[1], v[2]});
  const auto exact = stylc::independent::reference_smoothed_normals(positions, t.indices, scale);
  Angles a;
  for (size_t i = 0; i < exact.size(); ++i) {
    const auto& n = t.normals[i];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double d = (exact[i][0] * n[0] + exact[i][1] * n[1] + exact[i][2] * n[2]) / len;
    const double e = std::acos(std::clamp(d, -1.0, 1.0)) * 180 / 3.14159265358979;
    a.mean += e / static_cast<double>(exact.size());
    a.worst = std::max(a.worst, e);
  }
  return a;
}

TEST(SurfaceScaleReference, TheExportedNormalsAreTheFormatsSmoothingAtTheStylesScale) {
  const Angles smooth = exported_against_reference("styles/toon-smooth.yaml", 0.05);  // surface_scale: 0.05
  const Angles own = exported_against_reference("styles/toon.yaml", 0.05);
  std::printf("toon-smooth: mean %.4f deg, worst %.4f deg; toon (no scale): mean %.4f deg, worst %.4f deg\n",
              smooth.mean, smooth.worst, own.mean, own.worst);
  // Float export and CG's tolerance: measured 0.0025 deg mean, 0.016 worst on the knot in-process.
  EXPECT_LT(smooth.mean, 0.01);
  EXPECT_LT(smooth.worst, 0.25);
  EXPECT_GT(own.mean, 10 * smooth.mean) << "the mesh's own normals are not the smoothed ones";
}

}  // namespace

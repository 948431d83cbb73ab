// shadow(L) as stylrun draws it (its shadow pass and map, the style pass's filter) against rays
// cast from each covered pixel's surface point toward the light through the mesh's triangles
// (shadow_reference.h, Embree): independent of the compiler and of the map, sharing only the mesh
// stylrun exports and the G-buffer it drew (docs/independent-checks.md, "Cast shadows").
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness.h"
#include "shadow_reference.h"

namespace {
namespace fs = std::filesystem;
using namespace independent;
using Vec3 = std::array<double, 3>;

constexpr int kSize = 256;               // pixels a side of the frame
constexpr int kMap = 2048;               // quality.shadow_resolution's default
// pcf3's farthest tap centre is 1.5 sqrt(2) texels from the point's own position in its texel.
constexpr double kBoundaryTexels = 3;

Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 unit(const Vec3& v) {
  const double l = std::sqrt(dot(v, v));
  return {v[0] / l, v[1] / l, v[2] / l};
}

struct ShadowAgreement {
  size_t covered = 0, boundary = 0, compared = 0, agree = 0, lit = 0;
  int worst_x = -1, worst_y = -1;
};

// What one stylrun run gives the comparison: its folder (views/, mesh.gltf), the view holding
// shadow(key), and, for a scene, the object whose pixels are compared (views/objects.exr).
struct ShadowRun {
  fs::path dir, shadow_view;
  float object = 0;  // 0: every covered pixel
};

// stylrun's shadow(key) with the light at (azimuth, elevation) against the rays, on every covered
// pixel (of `run.object`, in a scene) that is not near a shadow boundary: where the rays from the
// points of its tangent plane kBoundaryTexels map texels away across the light (8 of them) all
// agree with its own. The rest are bracketed by [0, 1] (finite, in range) only. The map's texel is
// the framed sphere's (view.json "object": the mesh's, or the whole scene's) over kMap.
ShadowAgreement compare_views(const ShadowRun& run, double azimuth, double elevation);

// A style of one layer, shadow(key), with the light at (azimuth, elevation).
fs::path shadow_style(const fs::path& dir, double azimuth, double elevation) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path style = dir / "shadow.yaml";
  std::ofstream(style) << "stylc: 1\nname: shadow\nlights:\n  key: { azimuth: " << azimuth << ", elevation: " << elevation
                       << " }\nlayers:\n  - behavior: shadow(key)\n";
  return style;
}

ShadowAgreement compare_shadow(const std::string& mesh, double azimuth, double elevation, const std::string& camera = "30,20") {
  const fs::path dir = fs::temp_directory_path() / ("shadow-reference-" + std::to_string(getpid()));
  const fs::path style = shadow_style(dir, azimuth, elevation);
  const std::string failed = run_ok(std::string(STYLRUN_BINARY) + " " + style.string() + " --mesh " + mesh + " --size " +
                                    std::to_string(kSize) + "x" + std::to_string(kSize) + " --camera " + camera +
                                    " --debug-views " + (dir / "views").string() + " --export-mesh " +
                                    (dir / "mesh.gltf").string() + " -o " + (dir / "out.png").string());
  EXPECT_EQ(failed, "");
  const ShadowAgreement a = compare_views({dir, dir / "views" / "param_shadow_key.exr"}, azimuth, elevation);
  fs::remove_all(dir);
  return a;
}

// A scene (docs/scenes.md): box-on-floor.gltf's floor drawn with shadow(key), the box with a style
// that has no shadow; the rays are cast against the whole scene's triangles, the floor's pixels compared.
ShadowAgreement compare_scene_shadow(double azimuth, double elevation, const std::string& camera) {
  const fs::path dir = fs::temp_directory_path() / ("shadow-scene-reference-" + std::to_string(getpid()));
  const fs::path style = shadow_style(dir, azimuth, elevation), plain = dir / "plain.yaml";
  std::ofstream(plain) << "stylc: 1\nname: plain\nlights:\n  key: { azimuth: 0, elevation: 90 }\nlayers:\n  - behavior: diffuse(key)\n";
  const std::string failed =
      run_ok(std::string(STYLRUN_BINARY) + " --scene examples/scenes/box-on-floor.gltf --bind Floor=" + style.string() + " --bind Box=" +
             plain.string() + " --size " + std::to_string(kSize) + "x" + std::to_string(kSize) + " --camera " + camera +
             " --debug-views " + (dir / "views").string() + " --export-mesh " + (dir / "mesh.gltf").string() + " -o " +
             (dir / "out.png").string());
  EXPECT_EQ(failed, "");
  const ShadowAgreement a = compare_views({dir, dir / "views" / "style_0" / "param_shadow_key.exr", 1}, azimuth, elevation);
  fs::remove_all(dir);
  return a;
}

ShadowAgreement compare_views(const ShadowRun& run, double azimuth, double elevation) {
  ShadowAgreement a;
  const fs::path& dir = run.dir;
  const std::string mesh = dir.string();
  const Triangles triangles = read_gltf_triangles(dir / "mesh.gltf");
  EXPECT_FALSE(triangles.indices.empty()) << mesh;
  if (triangles.indices.empty()) return a;
  const RayScene scene(triangles);
  const nlohmann::json view = nlohmann::json::parse(std::ifstream(dir / "views" / "view.json"));
  const Image normal = read_image(dir / "views" / "gbuffer_normal.exr");
  const Image position = read_image(dir / "views" / "gbuffer_position.exr");
  const Image shadow = read_image(run.shadow_view);
  const Image objects = run.object > 0 ? read_image(dir / "views" / "objects.exr") : Image{};
  EXPECT_TRUE(normal.width == kSize && position.width == kSize && shadow.width == kSize) << mesh;
  if (normal.width != kSize || position.width != kSize || shadow.width != kSize) return a;
  EXPECT_TRUE(run.object == 0 || objects.width == kSize) << mesh;
  if (run.object > 0 && objects.width != kSize) return a;
  // The format's light direction (docs/style-format.md, "Lights") and axes across it.
  const double az = azimuth * M_PI / 180, el = elevation * M_PI / 180;
  const Vec3 l{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
  const Vec3 x = unit(cross(std::abs(l[1]) > 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0}, l)), y = cross(l, x);
  const double radius = view["object"]["radius"], texel = 2 * radius / kMap;
  std::array<double, 9> rotation;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation[3 * r + c] = view["view_matrix"][r][c];
  for (int py = 0; py < kSize; ++py)
    for (int px = 0; px < kSize; ++px) {
      if (!(normal.at(px, py)[3] > 0.5f) || (run.object > 0 && objects.at(px, py)[0] != run.object)) continue;
      ++a.covered;
      const float* nv = normal.at(px, py);
      const Vec3 n = unit({rotation[0] * nv[0] + rotation[3] * nv[1] + rotation[6] * nv[2],
                           rotation[1] * nv[0] + rotation[4] * nv[1] + rotation[7] * nv[2],
                           rotation[2] * nv[0] + rotation[5] * nv[1] + rotation[8] * nv[2]});
      const Vec3 p{position.at(px, py)[0], position.at(px, py)[1], position.at(px, py)[2]};
      const double got = shadow.at(px, py)[0];
      EXPECT_TRUE(got >= 0 && got <= 1) << mesh << " at " << px << "," << py << ": " << got;
      // The documented bias (docs/style-format.md, "Cast shadows"): occluders nearer than b along
      // the ray are not seen, b = (shadow_bias + sqrt(2) (R + 1) min(tan theta, 64)) texels, R = 1.
      const double nl = dot(n, l);
      const double tan_theta = nl > 0 ? std::min(std::sqrt(std::max(1 - nl * nl, 0.0)) / nl, 64.0) : 64.0;
      const double tnear = std::max(1e-4 * radius, (1 + 2 * std::sqrt(2.0) * tan_theta) * texel);
      const double want = scene.visibility(p, n, l, tnear);
      bool boundary = false;
      for (int k = 0; k < 8 && !boundary && nl > 0; ++k) {
        const double phi = k * M_PI / 4, c = std::cos(phi) * kBoundaryTexels * texel, s = std::sin(phi) * kBoundaryTexels * texel;
        const Vec3 d{c * x[0] + s * y[0], c * x[1] + s * y[1], c * x[2] + s * y[2]};
        const double t = -dot(n, d) / nl;  // back onto the tangent plane along l
        const Vec3 q{p[0] + d[0] + t * l[0], p[1] + d[1] + t * l[1], p[2] + d[2] + t * l[2]};
        boundary = scene.occluded(q, l, tnear) != (want == 0);
      }
      if (boundary) {
        ++a.boundary;
        continue;
      }
      ++a.compared;
      a.lit += want == 1;
      if (std::abs(got - want) <= 1.0 / 255) ++a.agree;
      else if (a.worst_x < 0) a.worst_x = px, a.worst_y = py;
    }
  return a;
}

void expect_agreement(const ShadowAgreement& a, const std::string& what, double bar) {
  const double share = static_cast<double>(a.agree) / static_cast<double>(std::max<size_t>(a.compared, 1));
  std::printf("%s: %zu covered, %zu near a boundary, %zu compared (%zu lit), %.4f %% agree (first apart at %d,%d)\n",
              what.c_str(), a.covered, a.boundary, a.compared, a.lit, 100 * share, a.worst_x, a.worst_y);
  EXPECT_GT(a.compared, a.covered * 7 / 10) << what << ": too few pixels away from a boundary to measure";
  EXPECT_LT(a.lit, a.compared) << what << ": nothing in shadow, no test of it";
  EXPECT_GE(share, bar) << what;
}

// Measured at 256x256 with the default knobs (a 2048 map, pcf3, shadow_bias 1) on lavapipe:
// suzanne 99.21 % of 14157 compared pixels, the bunny 99.91 % of 17675; the rest are a tap or two
// of nine (the GPU's 0.78 or 0.89 where the ray is lit) along the concave creases of these
// low-poly meshes, where a tap across the crease sees the other facet nearer the light than the
// receiver's own slope, which the bias follows, predicts (docs/independent-checks.md, "Cast shadows").
TEST(Shadow, AgreesWithRaysOnSuzanneAwayFromBoundaries) {
  expect_agreement(compare_shadow("../shared/meshes/suzanne.gltf", 100, 20), "suzanne, light 100,20", 0.99);
}

TEST(Shadow, AgreesWithRaysOnTheBunnyAwayFromBoundaries) {
  expect_agreement(compare_shadow("../shared/meshes/stanford-bunny.gltf", -60, 50), "bunny, light -60,50", 0.999);
}

// The box casts on the floor (shadows between objects): the shadow pass draws every object of the
// scene, fitted to the scene's sphere (docs/scenes.md, "Shadows"). Measured at 256x256 with the
// default knobs on lavapipe: 100 % of 11692 compared floor pixels agree (1922 of them in the box's
// shadow, 95 near its boundary left out); a map of the floor alone would leave those 1922 lit.
TEST(Shadow, AgreesWithRaysOnASceneFloorShadowedByABox) {
  expect_agreement(compare_scene_shadow(60, 35, "200,40"), "box on floor, light 60,35", 0.999);
}

}  // namespace

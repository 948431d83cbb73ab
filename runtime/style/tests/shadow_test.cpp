// shadow(L)'s hard cases on the GPU (docs/style-format.md, "Cast shadows"): grazing light, a light
// parallel to a face, behind the camera and straight down, a thin wall over a floor. Values are
// finite and in [0, 1]; a lit convex surface is lit (no acne bands); the floor under the wall is
// in shadow (no leaking); and every frame matches the CPU twin (validate()).
#include <cmath>
#include <fstream>

#include "style_test_support.h"

namespace stylrun::test {
namespace {

constexpr const char* kShadowStyle = "stylc: 1\nlights: { key: { direction: [0, 0, 1] } }\nlayers:\n  - behavior: shadow(key)\n";

glm::vec3 toward(double azimuth, double elevation) {
  const double az = azimuth * M_PI / 180, el = elevation * M_PI / 180;
  return {static_cast<float>(std::sin(az) * std::cos(el)), static_cast<float>(std::sin(el)),
          static_cast<float>(std::cos(az) * std::cos(el))};
}

struct ShadowFrame {
  Rendered r;
  FloatImage normal;
  glm::vec3 light;  // view space
};

ShadowFrame render_shadow(const std::string& mesh, const glm::vec3& world_light, uint32_t size = 128) {
  ViewSettings view;
  view.light_overrides["key"] = world_light;
  ShadowFrame f{render(compile_text(kShadowStyle), mesh, size, view), {}, {}};
  f.normal = f.r.renderer->gbuffer().read_back(GBufferChannel::normal);
  f.light = glm::vec3(f.r.frame.lights.at("key"));
  return f;
}

struct Counts {
  size_t facing = 0, facing_lit = 0, away = 0, away_dark = 0, bad = 0;
};

// Over the covered pixels: those facing the light (n . l > 1e-4, the documented threshold) and how many read 1; those facing
// away and how many read 0; values not finite or outside [0, 1].
Counts count(const ShadowFrame& f) {
  Counts c;
  for (size_t p = 0; p < f.normal.pixels.size() / 4; ++p) {
    if (!(f.normal.pixels[p * 4 + 3] > 0.5f)) continue;
    const glm::vec3 n = glm::normalize(glm::vec3(f.normal.pixels[p * 4], f.normal.pixels[p * 4 + 1], f.normal.pixels[p * 4 + 2]));
    const float v = f.r.color.pixels[p * 4];
    c.bad += !(v >= 0 && v <= 1);
    if (glm::dot(n, f.light) > 1e-4f) {
      ++c.facing;
      c.facing_lit += v == 1.0f;
    } else {
      ++c.away;
      c.away_dark += v == 0.0f;
    }
  }
  return c;
}

void expect_twin(const ShadowFrame& f, const std::string& what) {
  const ValidationReport report = validate(*f.r.renderer, f.r.compiled, f.r.frame, 2.0 / 255);
  EXPECT_TRUE(report.passed()) << what << "\n" << report.text();
}

class ShadowHardCases : public GpuTest {};

// A sphere shadows nothing of itself: its lit side reads 1 at 99.9 % of its pixels at least, from
// a light beside the camera, at right angles to the view (the terminator on screen), straight
// down, and behind the camera from below.
TEST_F(ShadowHardCases, ALitSphereIsLitFromEveryLight) {
  for (const auto& [az, el] : std::vector<std::pair<double, double>>{{30, 20}, {120, 0}, {0, 90}, {210, -60}}) {
    const std::string what = "sphere, light " + std::to_string(az) + "," + std::to_string(el);
    const ShadowFrame f = render_shadow("builtin:sphere", toward(az, el));
    const Counts c = count(f);
    EXPECT_EQ(c.bad, 0u) << what;
    EXPECT_GT(c.facing, 300u) << what;  // from behind the camera, a rim of the lit side
    EXPECT_GE(static_cast<double>(c.facing_lit), 0.999 * static_cast<double>(c.facing)) << what << ": acne";
    EXPECT_EQ(c.away_dark, c.away) << what << ": facing away from the light is in shadow";
    expect_twin(f, what);
  }
}

// The plane (z = 0, facing +z) under light 2 and 10 degrees above it: lit, no acne bands at grazing;
// light in its plane: every pixel in shadow (n . l = 0), finite.
TEST_F(ShadowHardCases, GrazingAndParallelLightOnAPlane) {
  for (double a : {2.0, 10.0}) {
    const std::string what = "plane, light " + std::to_string(a) + " degrees above it";
    const double r = a * M_PI / 180;
    const ShadowFrame f = render_shadow("builtin:plane", {static_cast<float>(std::cos(r)), 0, static_cast<float>(std::sin(r))});
    const Counts c = count(f);
    EXPECT_EQ(c.bad, 0u) << what;
    EXPECT_GT(c.facing, 1000u) << what;
    EXPECT_GE(static_cast<double>(c.facing_lit), 0.999 * static_cast<double>(c.facing)) << what << ": acne";
    expect_twin(f, what);
  }
  const ShadowFrame f = render_shadow("builtin:plane", {1, 0, 0});
  const Counts c = count(f);
  EXPECT_EQ(c.bad, 0u);
  EXPECT_EQ(c.facing_lit, 0u);
  EXPECT_EQ(c.away_dark, c.away);
  expect_twin(f, "plane, light in its plane");
}

// A floor (y = 0, 4 x 4) under a wall 0.01 thick (a slab 1.6 x 0.01 x 1.6 at y = 0.6), light
// straight down and 30 degrees off: the floor where the slab's shadow falls, kept 0.05 (a few
// texels) inside its edge, is 0 (the light does not leak through the thin wall), and the floor
// 0.1 outside it is 1.
TEST_F(ShadowHardCases, AThinWallCastsItsShadowWithoutLeaking) {
  TempDir dir;
  const std::filesystem::path obj = dir / "wall.obj";
  {
    std::ofstream out(obj);
    out << "v -2 0 -2\nv 2 0 -2\nv 2 0 2\nv -2 0 2\nf 1 4 3\nf 1 3 2\n";
    const double y0 = 0.6, y1 = 0.61;
    for (double y : {y0, y1})
      for (auto [x, z] : std::vector<std::pair<double, double>>{{-0.8, -0.8}, {0.8, -0.8}, {0.8, 0.8}, {-0.8, 0.8}})
        out << "v " << x << " " << y << " " << z << "\n";
    // vertices 5-8 the bottom (facing down), 9-12 the top (facing up), then the four sides
    out << "f 5 6 7\nf 5 7 8\nf 9 12 11\nf 9 11 10\n";
    out << "f 5 9 10\nf 5 10 6\nf 6 10 11\nf 6 11 7\nf 7 11 12\nf 7 12 8\nf 8 12 9\nf 8 9 5\n";
  }
  for (double tilt : {0.0, 30.0}) {
    const std::string what = "thin wall, light " + std::to_string(tilt) + " degrees off vertical";
    const double t = tilt * M_PI / 180;
    const glm::vec3 l(static_cast<float>(std::sin(t)), static_cast<float>(std::cos(t)), 0);
    ViewSettings view;
    view.light_overrides["key"] = l;
    view.orbit.azimuth_deg = 20;
    view.orbit.elevation_deg = 60;
    Rendered r = render(compile_text(kShadowStyle), obj.string(), 160, view);
    const FloatImage position = r.renderer->gbuffer().read_back(GBufferChannel::position);
    size_t under = 0, under_dark = 0, beside = 0, beside_lit = 0, bad = 0;
    for (size_t p = 0; p < position.pixels.size() / 4; ++p) {
      if (!(position.pixels[p * 4 + 3] > 0.5f)) continue;
      const float x = position.pixels[p * 4], y = position.pixels[p * 4 + 1], z = position.pixels[p * 4 + 2];
      const float v = r.color.pixels[p * 4];
      bad += !(v >= 0 && v <= 1);
      if (std::abs(y) > 1e-4f) continue;  // the wall itself
      // Where the ray up toward the light meets the wall's height: inside its square, in shadow.
      const float sx = x + 0.6f * l.x / l.y, sz = z;
      const float inside = std::min(0.8f - std::abs(sx), 0.8f - std::abs(sz));
      if (inside > 0.05f) {
        ++under;
        under_dark += v == 0.0f;
      } else if (inside < -0.1f) {
        ++beside;
        beside_lit += v == 1.0f;
      }
    }
    EXPECT_EQ(bad, 0u) << what;
    EXPECT_GT(under, 150u) << what;
    EXPECT_EQ(under_dark, under) << what << ": light leaks under the wall";
    EXPECT_GT(beside, 500u) << what;
    EXPECT_GE(static_cast<double>(beside_lit), 0.999 * static_cast<double>(beside)) << what;
    const ValidationReport report = validate(*r.renderer, r.compiled, r.frame, 2.0 / 255);
    EXPECT_TRUE(report.passed()) << what << "\n" << report.text();
  }
}

// Forward mode and --target godot refuse a layer reading shadow(L), located and naming it.
// A forward material reads the map its shadow prepass draws; a material with no prepasses
// (--target godot, --no-prepass) cannot, and says which layer and which flag.
TEST(ShadowRefusals, MaterialsWithoutPrepassesNameTheLayer) {
  TempDir dir;
  const std::filesystem::path style = dir / "s.yaml";
  std::ofstream(style) << "stylc: 1\nlights: { key: { direction: [0, 0, 1] } }\nlayers:\n  - name: cast\n    behavior: shadow(key)\n";
  for (const std::string& flags : {std::string("--mode forward"), std::string("--no-prepass"), std::string("--target godot")}) {
    const stylc::CompileResult c = [&] {
      stylc::CompileOptions o;
      o.style_path = style.string();
      o.output_path = (dir / "out.glsl").string();
      o.mode = stylc::ShadingMode::Forward;
      if (flags == "--no-prepass") o.prepasses = false;
      if (flags == "--target godot") o.target = "godot";
      return stylc::compile(o);
    }();
    if (flags == "--mode forward") {
      EXPECT_TRUE(c.ok) << c.diagnostics_text;
      ASSERT_EQ(c.passes.size(), 2u);
      EXPECT_EQ(c.passes[0].kind, "shadow");
      EXPECT_EQ(c.passes[1].kind, "material");
      continue;
    }
    EXPECT_FALSE(c.ok) << flags;
    EXPECT_NE(c.diagnostics_text.find(":4:5: error: layer 'cast' reads shadow(L), a cast shadow: as a forward material it "
                                      "needs a shadow-map prepass drawn from the light, which " + flags + " rules out"),
              std::string::npos)
        << flags << "\n" << c.diagnostics_text;
  }
}

}  // namespace
}  // namespace stylrun::test

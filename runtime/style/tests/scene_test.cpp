// stylrun --scene (docs/scenes.md): each object drawn with its material's style in one frame,
// validated per style, culled off screen, lit by the scene's lights; and bad scenes (a material
// without a style, a binding naming no material, a wrong scene file) a located message, exit 1
// and no file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "stylrun/image_io.h"
#include "style_test_support.h"
#include "test_support.h"

namespace stylrun::test {
namespace fs = std::filesystem;
namespace {

const std::string kBoxOnFloor = "examples/scenes/box-on-floor.gltf";  // Floor (object 0) and Box (object 1)

// A style painting every covered pixel one colour (diffuse through a constant map), light `light`.
fs::path flat_style(const fs::path& dir, const std::string& name, const std::string& colour,
                    const std::string& light = "key") {
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << "stylc: 1\nname: " << name << "\nlights:\n  " << light
                      << ": { azimuth: 35, elevation: 40 }\nmaps:\n  c: { stops: [[0.0, \"" << colour
                      << "\"], [1.0, \"" << colour << "\"]] }\nlayers:\n  - behavior: diffuse(" << light
                      << ")\n    color_map: c\n";
  return path;
}

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(std::ifstream(path)); }

TEST(Scene, EachObjectTakesItsMaterialsStyleAndEveryStyleValidates) {
  TempDir dir;
  const fs::path red = flat_style(dir.path(), "red", "#ff0000"),
                 blue = flat_style(dir.path(), "blue", "#0000ff");
  const Result r =
      run("--scene " + kBoxOnFloor + " --bind Floor=" + red.string() + " --bind Box=" + blue.string() +
          " --size 96x96 --validate --validation --debug-views " + (dir / "views").string() + " -o " +
          (dir / "scene.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("style 0 'red'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("style 1 'blue'"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  const nlohmann::json scene = read_json(dir / "views" / "scene.json");
  ASSERT_EQ(scene["objects"].size(), 2u);
  EXPECT_EQ(scene["objects"][0]["material"], "Floor");
  EXPECT_EQ(scene["objects"][1]["style"], 1);
  const FloatImage objects = read_image(dir / "views" / "objects.exr"), image = read_image(dir / "scene.png");
  ASSERT_EQ(objects.width, 96u);
  size_t count[3] = {0, 0, 0};
  for (uint32_t y = 0; y < 96; ++y)
    for (uint32_t x = 0; x < 96; ++x) {
      // Interpolated from equal vertex values, so within rounding of a whole number.
      const long k = std::lround(objects.at(x, y));
      ASSERT_TRUE((k == 0 || k == 1 || k == 2) && std::abs(objects.at(x, y) - k) < 1e-3f)
          << x << "," << y << ": " << objects.at(x, y);
      ++count[k];
      const float want[3][4] = {{0, 0, 0, 0}, {1, 0, 0, 1}, {0, 0, 1, 1}};
      for (uint32_t c = 0; c < 4; ++c)
        ASSERT_EQ(image.at(x, y, c), want[k][c]) << x << "," << y << " object " << k;
    }
  EXPECT_GT(count[1], 1000u);  // the floor
  EXPECT_GT(count[2], 200u);   // the box in front of it
  EXPECT_GT(count[0], 500u);
  // The G-buffer once, at the top; each style's own views in its folder.
  EXPECT_TRUE(fs::exists(dir / "views" / "gbuffer_normal.exr"));
  EXPECT_TRUE(fs::exists(dir / "views" / "style_1" / "param_diffuse_key.exr"));
  EXPECT_TRUE(fs::exists(dir / "views" / "style_1" / "view.json"));
  EXPECT_FALSE(fs::exists(dir / "views" / "style_1" / "gbuffer_normal.exr"));
}

TEST(Scene, AMaterialWithoutAStyleOrABindingWithoutAMaterialIsNamed) {
  TempDir dir;
  const fs::path red = flat_style(dir.path(), "red", "#ff0000");
  const std::string out = (dir / "x.png").string();
  Result r = run("--scene " + kBoxOnFloor + " --bind Floor=" + red.string() + " --size 32x32 -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("material 'Box' (glTF materials[1]) of 'box' has no style"), std::string::npos)
      << r.out;
  r = run("--scene " + kBoxOnFloor + " --bind Flor=" + red.string() + " --default-style " + red.string() +
          " --size 32x32 -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("--bind Flor=...: 'Flor' is no material of"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(it has: 'Floor', 'Box')"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  // The command line's shape: exit 2.
  EXPECT_EQ(
      run("--scene " + kBoxOnFloor + " --mesh builtin:knot --default-style " + red.string() + " -o " + out)
          .status,
      2);
  EXPECT_EQ(run("--scene " + kBoxOnFloor + " -o " + out).status, 2);
  EXPECT_EQ(run(red.string() + " --bind Box=" + red.string() + " -o " + out).status, 2);
  EXPECT_EQ(run("--scene scene.txt -o " + out).status, 2);
  EXPECT_EQ(run("--scene " + kBoxOnFloor + " --bind Box -o " + out).status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Scene, SceneFileErrorsAreLocated) {
  TempDir dir;
  flat_style(dir.path(), "red", "#ff0000");
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << "gltf: " << fs::absolute(kBoxOnFloor).string() << "\n"  // 1
                       << "materials:\n"                                          // 2
                       << "  Floor: red.yaml\n"                                   // 3
                       << "  Bx: red.yaml\n"                                      // 4
                       << "objects:\n"                                            // 5
                       << "  - mesh: builtin:sphere\n"                            // 6
                       << "    material: Ball\n"                                  // 7
                       << "    scale: -1\n"                                       // 8
                       << "colour: 3\n";                                          // 9
  const std::string out = (dir / "x.png").string();
  const Result r = run("--scene " + scene.string() + " --size 32x32 -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("scene.yaml:9:1: error: unknown key 'colour'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scene.yaml:8:12: error: objects[0] scale: must be positive"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out));
  std::ofstream(scene) << "gltf: " << fs::absolute(kBoxOnFloor).string()
                       << "\nmaterials:\n  Floor: red.yaml\n  Bx: red.yaml\n";
  const Result unbound = run("--scene " + scene.string() + " --size 32x32 -o " + out);
  EXPECT_EQ(unbound.status, 1);
  EXPECT_NE(
      unbound.out.find("scene.yaml:2:1: error: material 'Box' (glTF materials[1]) of 'box' has no style"),
      std::string::npos)
      << unbound.out;
  EXPECT_NE(unbound.out.find("scene.yaml:4:3: error: materials: 'Bx' is no material of the scene"),
            std::string::npos)
      << unbound.out;
  EXPECT_FALSE(fs::exists(out));
}

// More bad scene files: each a specific message at its place, exit 1, no image.
TEST(Scene, BadScenePartsAreLocated) {
  TempDir dir;
  flat_style(dir.path(), "red", "#ff0000");
  const fs::path scene = dir / "scene.yaml";
  const std::string out = (dir / "x.png").string();
  std::ofstream(scene) << "gltf: missing.gltf\n"                                        // 1
                       << "objects:\n  - { mesh: nowhere.obj, material: M }\n"          // 2-3
                       << "lights:\n  key: { azimuth: 0, elevation: 100 }\n  rim: 3\n"  // 4-6
                       << "default: red.yaml\n";
  Result r = run("--scene " + scene.string() + " --size 16x16 -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(
      r.out.find("scene.yaml:1:7: error: glTF file " + (dir / "missing.gltf").string() + ": no such file"),
      std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("scene.yaml:3:13: error: OBJ file " + (dir / "nowhere.obj").string() + ": no such file"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("scene.yaml:5:8: error: lights: 'key': the elevation must be in [-90, 90] degrees"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("scene.yaml:6:8: error: lights: 'rim': expected { azimuth: DEG, elevation: DEG }"),
            std::string::npos)
      << r.out;
  fs::create_directory(dir / "folder.yaml");
  r = run("--scene " + (dir / "folder.yaml").string() + " --size 16x16 -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("folder.yaml: not a regular file"), std::string::npos) << r.out;
  std::ofstream(scene) << "materials: [a, b]\n";
  r = run("--scene " + scene.string() + " --size 16x16 -o " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(
      r.out.find("scene.yaml:1:12: error: materials: expected a mapping of material names to style files"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("the scene has no gltf: and no objects:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// Placed meshes with styles named relative to the scene file; a style whose objects are off
// screen (the camera, at the scene's centre's distance 6, sees only the middle sphere) is not run (no time,
// no validation); the scene file's light turns every style's light of its name.
TEST(Scene, PlacedMeshesOffScreenStylesAndSceneLights) {
  TempDir dir;
  flat_style(dir.path(), "red", "#ff0000");
  flat_style(dir.path(), "blue", "#0000ff");
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene)
      << "objects:\n  - { mesh: builtin:sphere, material: Near }\n"
      << "  - { mesh: builtin:sphere, material: Far, translation: [100, 0, 0], scale: 2 }\n"
      << "  - { mesh: builtin:sphere, material: Far, translation: [-100, 0, 0], scale: 2 }\n"
      << "materials: { Near: red.yaml, Far: blue.yaml }\nlights:\n  key: { azimuth: 90, elevation: 0 }\n";
  const Result r =
      run("--scene " + scene.string() + " --camera 0,0,6 --size 48x48 --validate --repeat 1 --export-view " +
          (dir / "view.json").string() + " -o " + (dir / "out.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(
      r.out.find("style 1 'blue' (" + (dir / "blue.yaml").string() + "): no object on screen, not drawn"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("style 0 'red' ms:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("style 1 'blue' ms:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("shadow maps"), std::string::npos)
      << r.out;  // no style reads shadow(L): no map, no time
  const nlohmann::json view = read_json(dir / "view.json");
  // Camera at azimuth 0 looks down -Z: world +X is view +X.
  const auto& d = view["lights"]["key"]["view_direction"];
  EXPECT_NEAR(d[0].get<double>(), 1.0, 1e-5);
  EXPECT_NEAR(d[1].get<double>(), 0.0, 1e-5);
  EXPECT_NEAR(d[2].get<double>(), 0.0, 1e-5);
  const FloatImage img = read_image(dir / "out.png");
  EXPECT_EQ(img.at(24, 24, 0), 1.0f);  // the near sphere, red, lit from its right
  EXPECT_EQ(img.at(24, 24, 2), 0.0f);
}

// KHR_lights_punctual: box-on-floor.gltf's directional light "sun" (azimuth 60, elevation 45, down
// its node's -Z) replaces the style's light "sun"; a turntable turns the camera about the scene.
TEST(Scene, GltfLightsReplaceTheStylesLightOfTheirNameAndTurntablesTurn) {
  TempDir dir;
  const fs::path sunny = flat_style(dir.path(), "sunny", "#ffffff", "sun");
  const Result r = run("--scene " + kBoxOnFloor + " --default-style " + sunny.string() +
                       " --camera 0,0 --size 40x40 --frames 3 --export-view " + (dir / "view.json").string() +
                       " -o " + (dir / "spin.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json view = read_json(dir / "view.json");
  const double az = 60 * M_PI / 180, el = 45 * M_PI / 180;
  const double w[3] = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  for (int row = 0; row < 3; ++row) {
    double v = 0;
    for (int c = 0; c < 3; ++c) v += view["view_matrix"][row][c].get<double>() * w[c];
    EXPECT_NEAR(view["lights"]["sun"]["view_direction"][row].get<double>(), v, 1e-5) << row;
  }
  // Frames at 0, 120 and 240 degrees (the square floor and the box look the same from opposite sides).
  for (const char* f : {"spin_0000.png", "spin_0001.png", "spin_0002.png", "spin_sheet.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(read_image(dir / "spin_0000.png").pixels, read_image(dir / "spin_0001.png").pixels);
}

// The example scene: three styles reading different G-buffer channels from the one union G-buffer,
// two of them with shadow maps of every object, each validated against the CPU reference (the
// shadow twin on its read-back map) under the Vulkan validation layers.
size_t shadow_maps_drawn(const std::string& out);

TEST(Scene, TheExampleSceneValidatesEveryStyleWithShadows) {
  if (!fs::exists("../shared/meshes/suzanne.gltf")) GTEST_SKIP() << "no shared meshes";
  const Result r =
      run("--scene examples/scenes/three-objects.yaml --size 96x64 --camera 20,25,7.5 --validate "
          "--validation --repeat 1");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* s : {"style 0 'clay-floor'", "style 1 'steel-prop'", "style 2 'toon-shadow'"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  of which shadow maps ms:"), std::string::npos) << r.out;
  EXPECT_EQ(shadow_maps_drawn(r.out), 1u)
      << r.out;  // the scene file's key light is every style's: one map, read by all three
}

size_t shadow_maps_drawn(const std::string& out) {
  size_t maps = 0;
  for (size_t at = out.find("of which its shadow maps"); at != std::string::npos;
       at = out.find("of which its shadow maps", at + 1))
    ++maps;
  return maps;
}

// Two styles reading shadow(key): with their own key directions each draws its map; with one
// direction for both (--light), the second reads the first's, and both still validate.
TEST(Scene, StylesOfOneLightShareItsShadowMap) {
  TempDir dir;
  for (const auto& [name, azimuth] : {std::pair<const char*, int>{"a", 30}, {"b", 120}})
    std::ofstream(dir / (std::string(name) + ".yaml"))
        << "stylc: 1\nname: " << name << "\nlights:\n  key: { azimuth: " << azimuth
        << ", elevation: 40 }\nlayers:\n  - behavior: shadow(key)\n";
  const std::string args = "--scene " + kBoxOnFloor + " --bind Floor=" + (dir / "a.yaml").string() +
                           " --bind Box=" + (dir / "b.yaml").string() +
                           " --size 64x64 --validate --repeat 1 --quality shadow_resolution=256";
  const Result apart = run(args);
  ASSERT_EQ(apart.status, 0) << apart.out;
  EXPECT_EQ(shadow_maps_drawn(apart.out), 2u) << apart.out;
  const Result shared = run(args + " --light key=60,40");
  ASSERT_EQ(shared.status, 0) << shared.out;
  EXPECT_EQ(shadow_maps_drawn(shared.out), 1u) << shared.out;
  EXPECT_EQ(shared.out.find("FAIL"), std::string::npos) << shared.out;
}

// A style drawing beyond its silhouette (glow's `extend`) keeps its halo over the background in the
// composite; a style without `extend` leaves the background transparent.
TEST(Scene, AHaloBeyondTheSilhouetteStaysOverTheBackground) {
  TempDir dir;
  flat_style(dir.path(), "red", "#ff0000");
  fs::copy_file("styles/glow.yaml", dir / "glow.yaml");
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene)
      << "objects:\n  - { mesh: builtin:sphere, material: Glow, translation: [-1.5, 0, 0] }\n"
      << "  - { mesh: builtin:sphere, material: Red, translation: [1.5, 0, 0] }\n"
      << "materials: { Glow: glow.yaml, Red: red.yaml }\n";
  const Result r = run("--scene " + scene.string() + " --camera 0,0 --size 128x64 --validate --debug-views " +
                       (dir / "views").string() + " -o " + (dir / "out.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const FloatImage objects = read_image(dir / "views" / "objects.exr"), image = read_image(dir / "out.png");
  size_t halo_left = 0, halo_right = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 128; ++x)
      if (std::lround(objects.at(x, y)) == 0 && image.at(x, y, 3) > 0) ++(x < 64 ? halo_left : halo_right);
  EXPECT_GT(halo_left, 40u);  // around the glowing sphere, on the left
  EXPECT_EQ(halo_right, 0u);  // none around the red one
}

}  // namespace
}  // namespace stylrun::test

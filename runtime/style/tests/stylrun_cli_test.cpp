// stylrun as a user runs it: outputs, turntables, debug views, precompiled manifests, and bad
// input (meshes, sizes, devices) that must give a message, exit 1 and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "stylrun/image_io.h"
#include "style_test_support.h"
#include "test_support.h"

namespace stylrun::test {
namespace fs = std::filesystem;
namespace {

size_t files_in(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST(Stylrun, RendersValidatesAndWritesAPng) {
  TempDir dir;
  Result r = run("styles/toon.yaml --mesh builtin:torus --size 64x48 --validate --validation -o " + (dir / "t.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("final image"), std::string::npos);
  EXPECT_NE(r.out.find("passed"), std::string::npos);
  FloatImage img = read_image(dir / "t.png");
  EXPECT_EQ(img.width, 64u);
  EXPECT_EQ(img.height, 48u);
  EXPECT_EQ(img.at(0, 0, 3), 0.0f);               // background: transparent
  EXPECT_EQ(img.at(32, 24, 3), 1.0f);             // the torus at the centre
  // A light moved from the command line: still validated, and the shading changed.
  r = run("styles/toon.yaml --mesh builtin:torus --size 64x48 --light key=200,-10 --validate -o " + (dir / "moved.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(read_image(dir / "moved.png").pixels, img.pixels);
  EXPECT_EQ(run("styles/toon.yaml --light key=1 -o " + (dir / "x.png").string()).status, 2);
}

TEST(Stylrun, BackgroundTurntableAndContactSheet) {
  TempDir dir;
  Result r = run("styles/edge-light.yaml --mesh builtin:knot --size 40x40 --frames 4 --orbit light --background '#102030' -o " +
                 (dir / "spin.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"spin_0000.png", "spin_0001.png", "spin_0002.png", "spin_0003.png", "spin_sheet.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  FloatImage first = read_image(dir / "spin_0000.png"), second = read_image(dir / "spin_0001.png");
  EXPECT_NEAR(first.at(0, 0, 2), 0x30 / 255.0, 1e-6);  // composited over the background
  EXPECT_EQ(first.at(0, 0, 3), 1.0f);
  bool differs = false;  // the light moved
  for (size_t i = 0; i < first.pixels.size(); ++i) differs = differs || first.pixels[i] != second.pixels[i];
  EXPECT_TRUE(differs);
  const FloatImage sheet = read_image(dir / "spin_sheet.png");
  ASSERT_EQ(sheet.width, 80u);  // 2 x 2 frames of 40, not scaled down
  ASSERT_EQ(sheet.height, 80u);
  for (uint32_t y = 0; y < 40; ++y)
    for (uint32_t x = 0; x < 40; ++x)
      for (uint32_t c = 0; c < 4; ++c) {
        ASSERT_EQ(sheet.at(x, y, c), first.at(x, y, c)) << "frame 0 is the top-left cell";
        ASSERT_EQ(sheet.at(40 + x, y, c), second.at(x, y, c)) << "frame 1 is the top-right cell";
      }
}

TEST(Stylrun, DebugViewsShowEveryInputAndParametrization) {
  TempDir dir;
  Result r = run("styles/edge-light.yaml --mesh builtin:sphere --size 32x32 --debug-views " + (dir / "views").string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"gbuffer_normal.exr", "gbuffer_normal.png", "gbuffer_depth.exr", "view_position.exr",
                        "param_diffuse_key.exr", "param_silhouette.png", "param_curvature.exr", "layer_base.exr",
                        "layer_edge.png", "view.json"})
    EXPECT_TRUE(fs::exists(dir / "views" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "views" / "gbuffer_position.exr"));  // the style does not use it
  std::ifstream in(dir / "views" / "view.json");
  auto view = nlohmann::json::parse(in);
  EXPECT_EQ(view["view_matrix"].size(), 4u);
  EXPECT_TRUE(view["lights"].contains("key"));
}

TEST(Stylrun, RunsPrecompiledArtifactsLikeAnEngine) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/cel.yaml --target spirv -o " + (dir / "cel.spv").string()).c_str()), 0);
  Result r = run("--manifest " + (dir / "cel.json").string() + " --mesh builtin:sphere --size 48x48 --validate -o " +
                 (dir / "cel.png").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "cel.png"));
  // The GLSL target works too: the runtime compiles it in-process.
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/cel.yaml -o " + (dir / "g.glsl").string()).c_str()), 0);
  EXPECT_EQ(run("--manifest " + (dir / "g.json").string() + " --size 16x16 -o " + (dir / "g.png").string()).status, 0);
}

// --validate on a manifest recompiles the style it names, found relative to the manifest (not the
// current folder, where another style of that name may sit), and refuses one that does not
// match the manifest instead of binding resources that are not there.
TEST(Stylrun, ValidatingAManifestFindsItsOwnStyle) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/cel.yaml --target spirv -o " + (dir / "cel.spv").string()).c_str()), 0);
  // A decoy "styles/cel.yaml" in the folder stylrun runs from: thickness needs other G-buffer images.
  fs::create_directories(dir / "styles");
  write_file(dir / "styles/cel.yaml", "stylc: 1\nlayers: [ { behavior: thickness } ]\n");
  Result r = run("--manifest cel.json --mesh builtin:sphere --size 32x32 --validate -o cel.png",
                 "cd " + dir.path().string() + " &&");
  EXPECT_EQ(r.status, 0) << r.out;
  // A manifest whose style file was replaced by another style is refused, with the reason.
  std::ifstream in(dir / "cel.json");
  auto m = nlohmann::json::parse(in);
  m["style"]["file"] = "styles/cel.yaml";
  write_file(dir / "other.json", m.dump());
  r = run("--manifest " + (dir / "other.json").string() + " --size 16x16 --validate -o " + (dir / "o.png").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("is not the style"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("it reads other G-buffer images"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o.png"));
}

// --quality changes the in-process compile (the rendered image) and is validated against the
// reference of that compile; a bad setting, or one with a precompiled manifest, is a usage error.
TEST(Stylrun, QualitySettingsChangeTheRenderAndStayValidated) {
  TempDir dir;
  const std::string base = "styles/curvature-highlight.yaml --mesh builtin:knot --size 64x64 --validate -o ";
  Result a = run(base + (dir / "cross.png").string());
  Result b = run(base + (dir / "box.png").string() + " --quality curvature_stencil=box --quality curvature_width=2");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_NE(read_image(dir / "cross.png").pixels, read_image(dir / "box.png").pixels);
  Result typo = run("styles/toon.yaml --quality acos=aprox --validate");
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.out.find("did you mean 'approx'?"), std::string::npos) << typo.out;
  EXPECT_EQ(run("--manifest x.json --quality acos=approx --validate").status, 2);
}

// A manifest compiled with --quality records the settings, so --validate compares with the
// reference of that compile; a half-resolution field pass runs at half of an odd size; a
// resolution the runtime does not know is refused.
TEST(Stylrun, PrecompiledQualitySettingsAndHalfResolutionPasses) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/woven.yaml --quality lic_field=half --target spirv -o " +
                         (dir / "w.spv").string()).c_str()),
            0);
  nlohmann::json m;
  std::ifstream(dir / "w.json") >> m;
  EXPECT_EQ(m["style"]["quality_settings"], nlohmann::json::array({"lic_field=half"}));
  ASSERT_EQ(m["passes"][1]["role"], "field");
  EXPECT_EQ(m["passes"][1]["resolution"], "half");
  Result r = run("--manifest " + (dir / "w.json").string() + " --mesh builtin:torus --size 47x33 --validate --validation -o " +
                 (dir / "w.png").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
  m["passes"][1]["resolution"] = "quarter";
  std::ofstream(dir / "w.json") << m.dump();
  r = run("--manifest " + (dir / "w.json").string() + " --size 16x16 -o " + (dir / "q.png").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("unknown resolution \"quarter\""), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "q.png"));
  // Only field and LIC passes' shaders are written for half-resolution texels.
  m["passes"][1]["resolution"] = "half";
  m["passes"].back()["resolution"] = "half";
  std::ofstream(dir / "w.json") << m.dump();
  r = run("--manifest " + (dir / "w.json").string() + " --size 16x16 -o " + (dir / "q.png").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("only a field, LIC or distance pass can have resolution \"half\""), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "q.png"));
}

// --export-mesh or --export-view onto the mesh (or the style) read is refused before anything is
// written: the input stays as it was.
TEST(Stylrun, AnExportOntoAnInputIsRefusedAndTheInputKept) {
  TempDir dir;
  const fs::path mesh = dir / "box.gltf";
  fs::copy_file("examples/scenes/box-on-floor.gltf", mesh);
  const auto text = [](const fs::path& p) { return std::string(std::istreambuf_iterator<char>(std::ifstream(p).rdbuf()), {}); };
  const std::string before = text(mesh);
  Result r = run("styles/toon.yaml --mesh " + mesh.string() + " --size 16x16 --export-mesh " + mesh.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("--export-mesh " + mesh.string() + " is an input of this run"), std::string::npos) << r.out;
  r = run("--scene " + mesh.string() + " --default-style styles/toon.yaml --size 16x16 --export-view " + mesh.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("--export-view " + mesh.string() + " is an input of this run"), std::string::npos) << r.out;
  EXPECT_EQ(text(mesh), before);
}

TEST(Stylrun, BadInputIsAMessageExitOneAndNoFile) {
  TempDir dir;
  write_file(dir / "corrupt.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": [ { \"attributes\": { \"POSITION\": 7 } } ] } ] ");
  write_file(dir / "empty.obj", "# nothing here\n");
  write_file(dir / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  write_file(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  write_file(dir / "bad.yaml", "stylc: 1\nlayers: [ { behavior: difuse } ]\n");
  const std::string out = " -o " + (dir / "out.png").string();
  struct Case {
    std::string args, env, expect;
  };
  const std::vector<Case> cases = {
      {"styles/toon.yaml --mesh " + (dir / "missing.gltf").string(), "", "missing.gltf"},
      {"styles/toon.yaml --mesh " + (dir / "corrupt.gltf").string(), "", "corrupt.gltf"},
      {"styles/toon.yaml --mesh " + (dir / "empty.obj").string(), "", "empty.obj"},
      {"styles/toon.yaml --mesh " + (dir / "flat.obj").string(), "", "flat.obj"},
      {"styles/toon.yaml --mesh " + (dir / "nan.obj").string(), "", "nan.obj"},
      {"styles/toon.yaml --mesh builtin:teapot", "", "teapot"},
      {(dir / "bad.yaml").string(), "", "difuse"},
      {"styles/toon.yaml --device no-such-gpu", "", "no-such-gpu"},
      {"styles/toon.yaml", "VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json", "stylrun: error:"},
      // A light the style does not use is a typo, not something to ignore.
      {"styles/toon.yaml --light unknown=0,0", "", "the style uses no light named 'unknown' (it uses: key)"},
  };
  for (const Case& c : cases) {
    Result r = run(c.args + " --size 32x32" + out, c.env);
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_EQ(r.out.find("Segmentation"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "out.png")) << c.args;
  }
  for (const char* size : {"0x10", "100000x100000", "64", "axb", "-5x5"}) {
    Result r = run(std::string("styles/toon.yaml --size ") + size + out);
    EXPECT_EQ(r.status, 2) << size << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
  }
  // Usage errors: an elevation beyond the pole, a colour that is not hex, an image format the
  // extension would lie about.
  for (const std::string& args : {"--light key=0,1000" + out, "--light key=0,-91" + out, "--background '#-1ff00'" + out,
                                  "--background '#12345g'" + out, "-o " + (dir / "o.jpg").string(),
                                  "-o " + (dir / "o.txt").string()}) {
    Result r = run("styles/toon.yaml --size 16x16 " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
  }
  EXPECT_EQ(files_in(dir.path()), 5u);  // only the inputs written above
}

// The command line as CLI11 parses it keeps stylrun's own: a repeated option's last value, one
// value per --quality or --light (the style after them stays the style), its words for an
// unknown option or a missing value (exit 2), and its help text.
TEST(Stylrun, TheCommandLineKeepsItsShape) {
  TempDir dir;
  const std::string png = (dir / "q.png").string();
  Result r = run("--quality acos=approx --light key=10,20 styles/toon.yaml --size 8x8 --size 12x10 -o " + png);
  ASSERT_EQ(r.status, 0) << r.out;
  const FloatImage img = read_image(png);
  EXPECT_EQ(img.width, 12u);
  EXPECT_EQ(img.height, 10u);
  r = run("styles/toon.yaml --bogus");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("stylrun: error: unknown option '--bogus'"), std::string::npos) << r.out;
  r = run("styles/toon.yaml --size");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("stylrun: error: option '--size' needs a value"), std::string::npos) << r.out;
  r = run("styles/toon.yaml --frames '' -o " + png);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad number '' in --frames"), std::string::npos) << r.out;
  r = run("--help");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("usage: stylrun STYLE.yaml [options] -o OUT.png\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("exit status: 0 success, 1 errors (input, device, validation), 2 usage errors\n"), std::string::npos);
  EXPECT_EQ(r.out.find("OPTIONS"), std::string::npos) << r.out;  // not CLI11's own help
}

}  // namespace stylrun::test

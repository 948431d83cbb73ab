// stylrun fed what a hostile or careless user feeds it (issue: hostile and real-world inputs):
// hand-edited manifests checked against their shader's own SPIR-V before any pipeline exists
// (classes 7, 12 and 22), memory budgets checked before allocating (13), scenes too large or too
// small for float precision (20), and glTF features that change the image (27, 28). Every bad
// case: a message naming the problem, exit 1, no crash, no output file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <zlib.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "stylrun/image_io.h"
#include "style_test_support.h"
#include "test_support.h"

namespace stylrun::test {
namespace fs = std::filesystem;
using json = nlohmann::json;
namespace {

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct ManifestEdit {
  const char* what;
  std::function<void(json&)> edit;
  const char* expect;
};

// Each edit of `good`, written as DIR/edited.json and run: exit 1 within a minute (refused, not
// read), a message holding `expect`, and no output.
void expect_refused(const fs::path& dir, const json& good, const std::vector<ManifestEdit>& cases) {
  for (const ManifestEdit& c : cases) {
    json m = good;
    c.edit(m);
    std::ofstream(dir / "edited.json") << m.dump(1);
    const auto start = std::chrono::steady_clock::now();
    const Result r = run("--manifest " + (dir / "edited.json").string() + " --size 16x16 -o " + (dir / "out.png").string());
    EXPECT_EQ(r.status, 1) << c.what << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.what << "\n" << r.out;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60)) << c.what << ": refused, not read";
    EXPECT_FALSE(fs::exists(dir / "out.png")) << c.what;
  }
}

}  // namespace

TEST(StylrunHostile, HandEditedManifestsAreCheckedAgainstTheirShaderBeforeAnyPipeline) {
  TempDir dir;
  // toon: binding 0 the uniform block, 1 the normal G-buffer image, 2 the atlas.
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/toon.yaml --target spirv -o " + (dir / "toon.spv").string()).c_str()), 0);
  const json good = read_json(dir / "toon.json");
  const std::vector<ManifestEdit> cases = {
      {"no inputs", [](json& m) { m["passes"][0]["inputs"] = json::array(); }, "is not in the manifest's inputs"},
      {"the atlas binding left out", [](json& m) { m["passes"][0]["inputs"].erase(2); }, "binding 2 ('"},
      {"a sampler where the block is", [](json& m) { m["passes"][0]["inputs"][0]["resource"] = "gbuffer:normal"; },
       "is a uniform block, but the manifest binds \"gbuffer:normal\""},
      {"the block where a sampler is", [](json& m) { m["passes"][0]["inputs"][1]["resource"] = "uniforms"; },
       "is a sampler, but the manifest binds \"uniforms\""},
      {"binding 4294967295", [](json& m) { m["passes"][0]["inputs"][2]["binding"] = 4294967295u; },
       "\"binding\" is 4294967295, not a whole number from 0 to 63"},
      {"binding -1", [](json& m) { m["passes"][0]["inputs"][2]["binding"] = -1; }, "\"binding\" is -1, not a whole number from 0 to 63"},
      // get<uint32_t> kept the low 32 bits: binding 1 and offset 0, valid ones.
      {"binding 2^32 + 1", [](json& m) { m["passes"][0]["inputs"][2]["binding"] = 4294967297u; },
       "\"binding\" is 4294967297, not a whole number from 0 to 63"},
      {"uniform offset 2^40", [](json& m) { m["uniforms"]["members"][0]["offset"] = 1099511627776u; },
       "\"offset\" is 1099511627776, not a whole number from 0 to 4294967295"},
      {"a binding twice", [](json& m) { m["passes"][0]["inputs"][2]["binding"] = 1; }, "is listed twice"},
      {"atlas null while sampled", [](json& m) { m["atlas"] = nullptr; }, "the manifest's atlas is null"},
      {"uniforms null while bound", [](json& m) { m["uniforms"] = nullptr; }, "the manifest's uniforms are null"},
      {"a G-buffer image the manifest lacks", [](json& m) { m["gbuffer"] = json::array({"depth"}); }, "which the manifest's gbuffer lacks"},
      {"uniform offset 4294967295", [](json& m) { m["uniforms"]["members"][0]["offset"] = 4294967295u; }, "lies outside the block"},
      {"uniform block size 4294967295", [](json& m) { m["uniforms"]["size"] = 4294967295u; }, "is more than 16384 bytes"},
      {"a member moved inside the block", [](json& m) { m["uniforms"]["size"] = 32; m["uniforms"]["members"][0]["offset"] = 16; },
       "is at offset 0 (16 bytes) in the shader, at 16 (16) in the manifest"},
      {"a member claiming 64 bytes", [](json& m) { m["uniforms"]["size"] = 128; m["uniforms"]["members"][0]["size"] = 64; },
       "a light member is 16 bytes, not 64"},
      {"a member renamed", [](json& m) { m["uniforms"]["members"][0]["name"] = "light_other"; }, "uniform member 'light_key' of the shader is not in the manifest"},
      {"a string world direction", [](json& m) { m["uniforms"]["members"][0]["world_direction"] = json::array({"a", "b", "c"}); },
       "expected [x, y, z] (three numbers)"},
      {"no outputs", [](json& m) { m["passes"][0]["outputs"] = json::array(); }, "a pass has 1 to 8 outputs"},
      {"an output of no pass", [](json& m) { m["passes"][0]["inputs"][1]["resource"] = "pass:nothing"; }, "which no earlier pass writes"},
  };
  expect_refused(dir.path(), good, cases);
  // The manifest as stylc wrote it still renders, and so does its shader stripped of every name
  // (the uniform members are then matched by offset).
  EXPECT_EQ(run("--manifest " + (dir / "toon.json").string() + " --size 16x16 -o " + (dir / "out.png").string()).status, 0);
  ASSERT_EQ(std::system(("spirv-opt --strip-debug " + (dir / "toon.spv").string() + " -o " + (dir / "toon.spv").string()).c_str()), 0);
  const Result stripped = run("--manifest " + (dir / "toon.json").string() + " --size 16x16 -o " + (dir / "out.png").string());
  EXPECT_EQ(stripped.status, 0) << stripped.out;
}

// A distance style's manifest: "extend" (how far the scissor grows, px at 1080 lines) must be a
// number in (0, 256], as a layer's extend; half-resolution distance passes are accepted.
TEST(StylrunHostile, HandEditedExtendIsCheckedAndHalfDistancePassesRun) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/glow.yaml --target spirv -o " + (dir / "glow.spv").string()).c_str()), 0);
  const json good = read_json(dir / "glow.json");
  ASSERT_EQ(good["extend"], 24);
  const std::string where = (dir / "edited.json").string() + ": ";
  const std::string range = where + "\"extend\" must be in (0, 256]", type = where + "\"extend\" has the wrong type";
  expect_refused(dir.path(), good,
                 {{"extend 0", [](json& m) { m["extend"] = 0; }, range.c_str()},
                  {"extend negative", [](json& m) { m["extend"] = -24; }, range.c_str()},
                  {"extend beyond 256", [](json& m) { m["extend"] = 256.5; }, range.c_str()},
                  {"extend a string", [](json& m) { m["extend"] = "wide"; }, type.c_str()},
                  {"extend null", [](json& m) { m["extend"] = nullptr; }, type.c_str()},
                  {"a half-resolution style pass", [](json& m) { m["passes"].back()["resolution"] = "half"; },
                   "only a field, LIC or distance pass can have resolution \"half\""}});
  EXPECT_EQ(run("--manifest " + (dir / "glow.json").string() + " --size 16x16 -o " + (dir / "out.png").string()).status, 0);
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/glow.yaml --quality distance_resolution=half --target spirv -o " +
                         (dir / "half.spv").string()).c_str()), 0);
  const json half = read_json(dir / "half.json");
  size_t halves = 0;
  for (const json& p : half["passes"]) halves += p.value("resolution", "full") == "half";
  EXPECT_GT(halves, 2u);
  const Result r = run("--manifest " + (dir / "half.json").string() + " --mesh builtin:sphere --size 33x17 --validate");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
}

// A shadow style's manifest: its shadow pass's size (a map of 64..8192 texels a side, checked
// before anything is allocated), light, resolution, format and matrix member are checked; the
// good one runs and validates.
TEST(StylrunHostile, HandEditedShadowPassesAreChecked) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/toon-shadow.yaml --target spirv -o " + (dir / "t.spv").string()).c_str()), 0);
  const json good = read_json(dir / "t.json");
  ASSERT_EQ(good["passes"][0]["role"], "shadow");
  const char* size = "\"size\" must be [N, N] with N in 64..8192";
  expect_refused(dir.path(), good,
                 {{"a map of 2^20 texels a side", [](json& m) { m["passes"][0]["size"] = {1 << 20, 1 << 20}; }, size},
                  {"a map of 32", [](json& m) { m["passes"][0]["size"] = {32, 32}; }, size},
                  {"a map not square", [](json& m) { m["passes"][0]["size"] = {2048, 1024}; }, size},
                  {"a light the manifest lacks", [](json& m) { m["passes"][0]["light"] = "rim"; },
                   "light \"rim\" is not in the manifest's lights"},
                  {"a shadow pass at full resolution", [](json& m) { m["passes"][0]["resolution"] = "full"; },
                   "only a shadow pass, and every one, has resolution \"fixed\""},
                  {"a fixed style pass", [](json& m) { m["passes"].back()["resolution"] = "fixed"; },
                   "only a shadow pass, and every one, has resolution \"fixed\""},
                  {"an RGBA shadow map", [](json& m) { m["passes"][0]["outputs"][0]["format"] = "rgba32f"; },
                   "a shadow map's format is \"r32f\", not \"rgba32f\""},
                  {"a full-screen shadow pass", [](json& m) { m["passes"][0]["kind"] = "fullscreen"; },
                   "is not drawn as \"fullscreen\""},
                  {"a shadow matrix of 16 bytes", [](json& m) { m["uniforms"]["members"][1]["size"] = 16; },
                   "a shadow_matrix member is 64 bytes, not 16"}});
  const Result r = run("--manifest " + (dir / "t.json").string() + " --mesh builtin:torus --size 48x48 --validate");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
}

// A surface-scale style's manifest (issue #31): its "surface_scale" is refused, named, outside
// (0, 1] (a larger one would blur the object away, a smaller one is no scale) or not a number;
// the good one runs and validates on the smoothed normals.
TEST(StylrunHostile, HandEditedSurfaceScalesAreChecked) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/toon-smooth.yaml --target spirv -o " + (dir / "t.spv").string()).c_str()), 0);
  const json good = read_json(dir / "t.json");
  ASSERT_EQ(good["surface_scale"], 0.05);
  const char* range = "\"surface_scale\" must be in (0, 1]";
  expect_refused(dir.path(), good,
                 {{"a scale of 0", [](json& m) { m["surface_scale"] = 0; }, range},
                  {"a scale of 2", [](json& m) { m["surface_scale"] = 2; }, range},
                  {"a negative scale", [](json& m) { m["surface_scale"] = -0.05; }, range},
                  {"a scale as a string", [](json& m) { m["surface_scale"] = "0.05"; }, "surface_scale"}});
  const Result r = run("--manifest " + (dir / "t.json").string() + " --mesh builtin:knot --size 48x48 --validate");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
}

// A forward manifest (docs/forward.md): its mesh passes' raster state, varyings and G-buffer
// producers are checked as the full-screen passes' bindings are.
TEST(StylrunHostile, HandEditedForwardManifestsAreChecked) {
  TempDir dir;
  // edge-light, forward: the surface pass (normal, depth), then the material sampling both.
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/edge-light.yaml --mode forward --target spirv -o " +
                         (dir / "edge.spv").string()).c_str()), 0);
  const json good = read_json(dir / "edge.json");
  ASSERT_EQ(good["passes"].size(), 2u);
  const std::vector<ManifestEdit> cases = {
      {"a full-screen material", [](json& m) { m["passes"][1]["kind"] = "fullscreen"; }, "is not drawn as \"fullscreen\""},
      {"a mesh pass in a deferred style", [](json& m) { m["mode"] = "deferred"; }, "is not drawn as \"mesh\""},
      {"back faces culled keeping the farthest", [](json& m) { m["passes"][0]["raster"]["depth_test"] = "greater"; },
       "cull \"back\" with depth_test \"greater\""},
      {"a varying the shader reads left out", [](json& m) { m["passes"][1]["varyings"].erase(0); },
       "reads input location 0, which the pass's varyings do not list"},
      {"a varying at another location", [](json& m) { m["passes"][1]["varyings"][0]["location"] = 2; },
       "is not in stylrun's vertex interface"},
      {"a surface pass writing no channel", [](json& m) { m["passes"][0]["outputs"][0]["name"] = "albedo"; },
       "is not a G-buffer channel"},
      {"the prepass dropped", [](json& m) { m["passes"].erase(0); }, "which no earlier surface pass writes"},
      {"an unknown mode", [](json& m) { m["mode"] = "tiled"; }, "unknown mode"},
      // Issue #26: manifests contradicting their shader or themselves. 2^40 was read as location 0.
      {"a varying at location 2^40", [](json& m) { m["passes"][1]["varyings"][0]["location"] = 1099511627776u; },
       "varying 'stylc_normal': \"location\" is 1099511627776, not a whole number from 0 to 4294967295"},
      {"a mat4 varying", [](json& m) { m["passes"][1]["varyings"][0]["type"] = "mat4"; },
       "varying 'stylc_normal': \"type\" is \"mat4\", but the vertex stage writes a vec3"},
      {"a varying listed twice", [](json& m) { m["passes"][1]["varyings"].push_back(m["passes"][1]["varyings"][0]); },
       "varying 'stylc_normal' is listed twice"},
      {"swapped output locations", [](json& m) {
         m["passes"][0]["outputs"][0]["location"] = 1;
         m["passes"][0]["outputs"][1]["location"] = 0;
       }, "the shader writes 'out_normal' at output location 0, where the manifest has output \"depth\" (and \"normal\" at location 1)"},
      {"two outputs at one location", [](json& m) { m["passes"][0]["outputs"][1]["location"] = 0; },
       "output 'depth': location 0 is already used"},
      {"an output at location 2^40", [](json& m) { m["passes"][0]["outputs"][1]["location"] = 1099511627776u; },
       "output 'depth': \"location\" is 1099511627776, not a whole number from 0 to 7"},
      {"a G-buffer output in another format", [](json& m) { m["passes"][0]["outputs"][0]["format"] = "r32f"; },
       "output 'normal': format \"r32f\" is not the G-buffer's format for normal"},
  };
  expect_refused(dir.path(), good, cases);
  // The shader itself reading a matrix where the vertex stage writes stylc_normal (a vec3): it
  // would read locations 0 to 2 (a mat4 there would overlap stylc_view_position, which glslang
  // reports itself).
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/edge-light.yaml --mode forward -o " + (dir / "glsl.glsl").string()).c_str()), 0);
  std::string material = read_file(dir / "glsl.glsl");
  const std::string declared = "layout(location = 0) in vec3 stylc_normal;";
  const size_t at = material.find(declared);
  ASSERT_NE(at, std::string::npos);
  material.replace(at, declared.size(), "layout(location = 0) in mat3 stylc_normal_m;\n#define stylc_normal stylc_normal_m[0].xyz");
  write_file(dir / "glsl.glsl", material);
  const Result mat3 = run("--manifest " + (dir / "glsl.json").string() + " --size 16x16 -o " + (dir / "out.png").string());
  EXPECT_EQ(mat3.status, 1) << mat3.out;
  EXPECT_NE(mat3.out.find("pass 'material': the shader reads input location 0 ('stylc_normal_m') as a mat3, but the vertex stage "
                          "writes stylc_normal there, a vec3"),
            std::string::npos)
      << mat3.out;
  EXPECT_FALSE(fs::exists(dir / "out.png"));
  const Result r = run("--manifest " + (dir / "edge.json").string() + " --size 16x16 -o " + (dir / "out.png").string());
  EXPECT_EQ(r.status, 0) << r.out;
}

// A manifest's shader or atlas that is a FIFO or /dev/zero (class 11: a hang, or 6 GB read in
// 30 s), and an atlas that is an interlaced PNG claiming 16384 x 140000 pixels in a few bytes
// (class 12: 11.4 GB as an atlas): refused from what the file system and the header say.
TEST(StylrunHostile, ManifestFilesThatAreNotPlainOrClaimTooMuchAreRefused) {
  TempDir dir;
  ASSERT_EQ(std::system((std::string(STYLC_BINARY) + " styles/toon.yaml --target spirv -o " + (dir / "toon.spv").string()).c_str()), 0);
  ASSERT_EQ(mkfifo((dir / "fifo.spv").c_str(), 0600), 0);
  const auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    return be32(static_cast<uint32_t>(data.size())) + body +
           be32(static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  };
  std::string zeros(64, '\0');  // a little image data, so that only the size is wrong
  uLongf packed_size = compressBound(zeros.size());
  std::string packed(packed_size, '\0');
  ASSERT_EQ(compress(reinterpret_cast<Bytef*>(packed.data()), &packed_size, reinterpret_cast<const Bytef*>(zeros.data()), zeros.size()), Z_OK);
  packed.resize(packed_size);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) +
                          chunk("IHDR", be32(16384) + be32(140000) + std::string("\x08\x06\x00\x00\x01", 5)) +  // interlaced
                          chunk("IDAT", packed) + chunk("IEND", "");
  write_file(dir / "huge.png", png);
  const json good = read_json(dir / "toon.json");
  const std::vector<ManifestEdit> cases = {
      {"a FIFO shader", [](json& m) { m["passes"][0]["shader"] = "fifo.spv"; }, "not a regular file"},
      {"/dev/zero as the shader", [](json& m) { m["passes"][0]["shader"] = "/dev/zero"; }, "not a regular file"},
      {"/dev/zero as the atlas", [](json& m) { m["atlas"]["file"] = "/dev/zero"; }, "not a regular file"},
      {"an interlaced 16384 x 140000 atlas", [](json& m) { m["atlas"]["file"] = "huge.png"; }, "16384x140000"},
  };
  expect_refused(dir.path(), good, cases);
}

TEST(StylrunHostile, MemoryBudgetsAndFloatRangeAreCheckedBeforeRendering) {
  TempDir dir;
  const std::string out = " -o " + (dir / "out.png").string();
  // 8193 x 8193 with edge-light's images: gigabytes, refused before any is allocated.
  Result r = run("styles/edge-light.yaml --size 8193x8193" + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("more than the 4096 MiB stylrun allows"), std::string::npos) << r.out;
  // Coordinates of 1e20 (squares overflow a float) and of 1e-30 (below float resolution).
  write_file(dir / "huge.obj", "v 0 0 0\nv 1e20 0 0\nv 0 1e20 0\nf 1 2 3\n");
  write_file(dir / "tiny.obj", "v 0 0 0\nv 1e-30 0 0\nv 0 1e-30 0\nf 1 2 3\n");
  r = run("styles/toon.yaml --size 16x16 --mesh " + (dir / "huge.obj").string() + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("too large to render in float precision"), std::string::npos) << r.out;
  r = run("styles/toon.yaml --size 16x16 --mesh " + (dir / "tiny.obj").string() + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("too small to render in float precision"), std::string::npos) << r.out;
  // A camera so far away that the sphere is less than a pixel.
  r = run("styles/toon.yaml --size 16x16 --camera 0,0,1e9" + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("smaller than a pixel"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out.png"));
}

// A turntable writes each frame as it is rendered (none is kept whole in memory) and renames
// them all into place only at the end: a run that fails later leaves nothing.
TEST(StylrunHostile, AFailedTurntableLeavesNoFrames) {
  TempDir dir;
  fs::create_directories(dir / "t_sheet.png");  // the sheet's name is taken by a folder
  const Result r = run("styles/toon.yaml --size 16x16 --frames 3 -o " + (dir / "t.png").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("t_sheet.png"), std::string::npos) << r.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1) << "only the folder made above";
  // And one that succeeds has every frame and the sheet.
  fs::remove(dir / "t_sheet.png");
  ASSERT_EQ(run("styles/toon.yaml --size 16x16 --frames 3 -o " + (dir / "t.png").string()).status, 0);
  for (const char* f : {"t_0000.png", "t_0001.png", "t_0002.png", "t_sheet.png"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
}

// A double-sided quad seen from behind renders (the back faces are there, facing the camera);
// a single-sided one is culled away. A primitive of lines is named in a warning.
TEST(StylrunHostile, DoubleSidedGltfSurfacesRenderFromBehindAndLinesAreNamed) {
  TempDir dir;
  const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const uint16_t idx[] = {0, 1, 2, 0, 2, 3};
  std::string bin(reinterpret_cast<const char*>(pos), sizeof pos);
  bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
  write_file(dir / "quad.bin", bin);
  for (const bool two : {true, false}) {
    write_file(dir / (two ? "two.gltf" : "one.gltf"),
               std::string(R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"materials":[{"doubleSided":)") +
                   (two ? "true" : "false") + R"(}],
      "meshes":[{"name":"card","primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0},{"attributes":{"POSITION":0},"mode":1}]}],
      "buffers":[{"uri":"quad.bin","byteLength":60}],
      "bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]})");
  }
  size_t covered[2] = {0, 0};
  for (const bool two : {true, false}) {
    const fs::path png = dir / (two ? "two.png" : "one.png");
    const Result r = run(std::string("styles/toon.yaml --size 32x32 --camera 180,0 ") + (two ? "--validate" : "") + " --mesh " +
                         (dir / (two ? "two.gltf" : "one.gltf")).string() + " -o " + png.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("warning: " + (dir / (two ? "two.gltf" : "one.gltf")).string() + ": mesh 0 'card' primitive 1 is skipped: its mode LINES"),
              std::string::npos) << r.out;
    if (!fs::exists(png)) continue;
    const FloatImage img = read_image(png);
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) covered[two ? 0 : 1] += img.at(x, y, 3) > 0.5f;
  }
  // Auto-framing fits the bounding sphere, so the square fills about 40% of the frame.
  EXPECT_GT(covered[0], 32u * 32u / 4) << "the double-sided quad is seen from behind";
  EXPECT_EQ(covered[1], 0u);
}

}  // namespace stylrun::test

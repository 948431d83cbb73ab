// The stylc command line as a user and a build system see it: exit codes, what is written (and,
// on any error, that nothing is), determinism, depfiles, targets, and hostile input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <tuple>
#include <zlib.h>

#include "stylc/spirv.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr together
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A shell command line, its stderr with its stdout.
Result run_shell(const std::string& command) {
  Result r;
  const std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return r;
}

Result run_stylc(const std::string& args) { return run_shell(std::string(STYLC_BINARY) + " " + args); }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class Cli : public testing::Test {
 protected:
  void SetUp() override {
    // The process id too: two builds' suites (a worktree's, the sanitized one) may run at once.
    dir_ = fs::temp_directory_path() / ("stylc_cli_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  size_t files() const { return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator())); }
  fs::path dir_;
};

}  // namespace

TEST_F(Cli, CompilesAStyleIntoShaderAtlasAndManifest) {
  Result r = run_stylc("styles/toon.yaml -o " + quote(at("toon.glsl")));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::exists(at("toon.glsl")));
  EXPECT_TRUE(fs::exists(at("toon.atlas.png")));
  auto m = nlohmann::json::parse(read(at("toon.json")));
  EXPECT_EQ(m["stylc"], 1);
  EXPECT_EQ(m["passes"][0]["shader"], "toon.glsl");
  EXPECT_EQ(m["atlas"]["file"], "toon.atlas.png");
  EXPECT_EQ(files(), 3u);
}

TEST_F(Cli, EveryBadInputGetsALocatedErrorExitOneAndNoFiles) {
  size_t count = 0;
  for (const auto& e : fs::directory_iterator("tests/golden/bad")) {
    if (e.path().extension() != ".yaml") continue;
    ++count;
    const std::string style = fs::relative(e.path()).generic_string();
    Result r = run_stylc(quote(style) + " -o " + quote(at("out.glsl")) + " -MD");
    EXPECT_EQ(r.status, 1) << style << "\n" << r.out;
    EXPECT_EQ(r.out.rfind(style + ":", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(": error: "), std::string::npos) << r.out;
    EXPECT_EQ(files(), 0u) << style << " left files behind";
  }
  EXPECT_GE(count, 25u);
}

TEST_F(Cli, AFailedRunLeavesExistingOutputsUntouched) {
  for (const char* f : {"s.glsl", "s.json", "s.atlas.png"}) std::ofstream(at(f)) << "previous";
  Result r = run_stylc("tests/golden/bad/unknown_names.yaml -o " + quote(at("s.glsl")));
  EXPECT_EQ(r.status, 1);
  for (const char* f : {"s.glsl", "s.json", "s.atlas.png"}) EXPECT_EQ(read(at(f)), "previous") << f;
  EXPECT_EQ(files(), 3u);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_stylc("").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml styles/cel.yaml").status, 2);
  Result r = run_stylc("styles/toon.yaml --tagret spirv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("did you mean '--target'?"), std::string::npos) << r.out;
  EXPECT_EQ(run_stylc("styles/toon.yaml --target dxil").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml --target hlsl --shader-model 5.0").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml --shader-model 5.1").status, 2) << "only with --target hlsl";
  EXPECT_EQ(run_stylc("styles/toon.yaml -o").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml --map-resolution 3").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml --check=yes").status, 2);
  Result v = run_stylc("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("stylc ", 0), 0u);
  Result h = run_stylc("--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--target T"), std::string::npos);
  EXPECT_NE(h.out.find("glsl330, essl300, hlsl, msl or godot"), std::string::npos) << "the help lists every target";
}

// --target godot is forward by default, refuses --mode deferred as a usage error, and a style
// that needs a prepass as a located error that writes nothing.
TEST_F(Cli, GodotIsAForwardMaterialTarget) {
  Result ok = run_stylc("styles/toon.yaml --target godot -o " + quote(at("toon.shader")));
  ASSERT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(read(at("toon.shader")).find("// Generated by stylc (--target godot)"), 0u);
  EXPECT_NE(read(at("toon.json")).find("\"mode\": \"forward\""), std::string::npos);
  Result deferred = run_stylc("styles/toon.yaml --target godot --mode deferred -o " + quote(at("d.shader")));
  EXPECT_EQ(deferred.status, 2);
  EXPECT_NE(deferred.out.find("--target godot writes a forward material only"), std::string::npos) << deferred.out;
  Result lic = run_stylc("styles/woven.yaml --target godot -o " + quote(at("woven.shader")));
  EXPECT_EQ(lic.status, 1);
  EXPECT_NE(lic.out.find("styles/woven.yaml:"), std::string::npos) << lic.out;
  EXPECT_NE(lic.out.find("which --target godot rules out"), std::string::npos) << lic.out;
  EXPECT_FALSE(std::filesystem::exists(at("woven.shader")));
}

// --quality KEY=VALUE overrides the file's quality section through the same rules: it changes
// the shader it names, and a bad key or value is a usage error naming the setting.
TEST_F(Cli, QualitySettingsOverrideTheStyleAndAreChecked) {
  Result exact = run_stylc("styles/edge-light.yaml -o " + quote(at("exact.glsl")));
  Result approx = run_stylc("styles/edge-light.yaml -o " + quote(at("approx.glsl")) +
                            " --quality acos=approx --quality=acos_degree=2 --quality curvature_stencil=box");
  ASSERT_EQ(exact.status, 0) << exact.out;
  ASSERT_EQ(approx.status, 0) << approx.out;
  const std::string a = read(at("approx.glsl")), e = read(at("exact.glsl"));
  EXPECT_NE(a.find("P_2(|x|)"), std::string::npos);
  EXPECT_NE(a.find("The 3x3 box"), std::string::npos);
  EXPECT_EQ(e.find("The 3x3 box"), std::string::npos);
  Result typo = run_stylc("styles/toon.yaml --check --quality acos=aprox");
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.out.find("stylc: error: --quality acos=aprox: unknown acos mode 'aprox'"), std::string::npos) << typo.out;
  EXPECT_NE(typo.out.find("did you mean 'approx'?"), std::string::npos) << typo.out;
  Result range = run_stylc("styles/toon.yaml --check --quality curvature_width=3");
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.out.find("[1, 2]"), std::string::npos) << range.out;
  EXPECT_EQ(run_stylc("styles/toon.yaml --check --quality acos").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml --check --quality colour=1").status, 2);

}

TEST_F(Cli, MissingOrHostileFilesAreInputErrors) {
  EXPECT_EQ(run_stylc(quote(at("nope.yaml"))).status, 1);
  EXPECT_EQ(run_stylc(quote(dir_.string())).status, 1);  // a directory
  {
    std::ofstream big(at("big.yaml"));
    big << "stylc: 1\n# " << std::string(2 << 20, 'x') << "\n";
  }
  Result r = run_stylc(quote(at("big.yaml")) + " --check");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("too large"), std::string::npos) << r.out.substr(0, 300);
  {
    std::ofstream junk(at("junk.yaml"), std::ios::binary);
    for (int i = 0; i < 4096; ++i) junk.put(static_cast<char>((i * 7919) % 256));
  }
  EXPECT_EQ(run_stylc(quote(at("junk.yaml")) + " --check").status, 1);
  {
    std::ofstream deep(at("deep.yaml"));
    deep << "stylc: 1\nlayers: " << std::string(100000, '[') << "\n";
  }
  r = run_stylc(quote(at("deep.yaml")) + " --check");
  EXPECT_EQ(r.status, 1) << r.out.substr(0, 300);
}

TEST_F(Cli, OutputIsDeterministic) {
  ASSERT_EQ(run_stylc("styles/edge-light.yaml -o " + quote(at("a.glsl"))).status, 0);
  ASSERT_EQ(run_stylc("styles/edge-light.yaml -o " + quote(at("b.glsl"))).status, 0);
  EXPECT_EQ(read(at("a.glsl")), read(at("b.glsl")));
  EXPECT_EQ(read(at("a.atlas.png")), read(at("b.atlas.png")));
  std::string ma = read(at("a.json")), mb = read(at("b.json"));
  // The manifests differ only in the file names they point at.
  for (auto* s : {&ma, &mb})
    for (const char* from : {"a.", "b."})
      for (size_t at = s->find(std::string("\"") + from); at != std::string::npos; at = s->find(std::string("\"") + from, at + 1))
        (*s)[at + 1] = 'X';
  EXPECT_EQ(ma, mb);
}

TEST_F(Cli, ConcurrentRunsFromOneStyleDoNotInterfere) {
  std::vector<std::thread> runs;
  std::vector<int> status(6, -1);
  for (int i = 0; i < 6; ++i)
    runs.emplace_back([&, i] { status[i] = run_stylc("styles/clay.yaml -o " + quote(at("c" + std::to_string(i) + ".glsl"))).status; });
  for (auto& t : runs) t.join();
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(status[i], 0);
    EXPECT_EQ(read(at("c" + std::to_string(i) + ".glsl")), read(at("c0.glsl")));
    EXPECT_EQ(read(at("c" + std::to_string(i) + ".atlas.png")), read(at("c0.atlas.png")));
  }
  EXPECT_EQ(files(), 18u);  // no temporaries left
}

// SIGINT or SIGTERM at any moment of a run (start-up, compiling, writing, renaming) leaves either
// every output or none, and never a temporary.
TEST_F(Cli, AnInterruptedRunLeavesAllOutputsOrNone) {
  auto names = [&] {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  };
  const std::string out = at("w.glsl");
  auto run = [&](std::chrono::microseconds delay, int sig) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const pid_t pid = fork();
    if (pid == 0) {
      execl(STYLC_BINARY, STYLC_BINARY, "styles/woven.yaml", "-o", out.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(delay);
    if (sig) kill(pid, sig);
    int raw = 0;
    waitpid(pid, &raw, 0);
    return raw;
  };
  // An uninterrupted run: how long it takes here, and the whole set (pre-pass, two LIC passes,
  // style pass, manifest, atlas).
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run(std::chrono::microseconds(0), 0), 0);
  const auto took = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
  const std::vector<std::string> whole = names();
  ASSERT_EQ(whole.size(), 6u);
  int complete = 0, empty = 0;
  for (int i = 0; i <= 16; ++i) {
    // From at once to twice the run's length, so every phase gets interrupted on some run.
    run(took * i / 8, i % 2 ? SIGTERM : SIGINT);
    const std::vector<std::string> left = names();
    for (const std::string& n : left) EXPECT_EQ(n.find(".tmp-"), std::string::npos) << "temporary left: " << n;
    if (left.empty()) {
      ++empty;
    } else {
      EXPECT_EQ(left, whole) << "interrupted after " << i << "/8 of a run: a partial set";
      ++complete;
    }
  }
  EXPECT_GT(empty, 0);
  EXPECT_GT(complete, 0);
}

TEST_F(Cli, CheckAndEmitIrWriteNothing) {
  EXPECT_EQ(run_stylc("styles/toon.yaml --check -o " + quote(at("x.glsl"))).status, 0);
  Result r = run_stylc("styles/toon.yaml --emit-ir -o " + quote(at("x.glsl")));
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("= diffuse key"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("layer '"), std::string::npos);
  EXPECT_EQ(files(), 0u);
}

TEST_F(Cli, DepfileListsTheStyleAndItsImages) {
  // An image map: write a one-row ramp beside a style that reads it.
  {
    // A space and a colon (class 23 of the hostile-input issue): both escaped as make and ninja read them.
    std::ofstream style(at("ramp st:yle.yaml"));
    style << "stylc: 1\nmaps: { r: { image: ramp.pgm } }\nlayers: [ { behavior: \"map(silhouette, r)\" } ]\n";
    std::ofstream img(at("ramp.pgm"), std::ios::binary);
    img << "P5 4 1 255\n";
    img.put(0).put(80).put(160).put(static_cast<char>(255));
  }
  Result r = run_stylc(quote(at("ramp st:yle.yaml")) + " -o " + quote(at("out.glsl")) + " -MD -MF " + quote(at("out.d")));
  ASSERT_EQ(r.status, 0) << r.out;
  std::string dep = read(at("out.d"));
  EXPECT_EQ(dep, at("out.glsl") + " " + at("out.json") + " " + at("out.atlas.png") + ": " +
                     fs::path(at("ramp\\ st\\:yle.yaml")).string() + " " + at("ramp.pgm") + "\n");
  auto m = nlohmann::json::parse(read(at("out.json")));
  EXPECT_EQ(m["atlas"]["rows"][0]["resolution"], 4);  // an image map defaults to the image's width
}

TEST_F(Cli, SpirvTargetIsValidAndOptimizationShrinksIt) {
  ASSERT_EQ(run_stylc("styles/edge-light.yaml --target spirv -o " + quote(at("e.spv"))).status, 0);
  ASSERT_EQ(run_stylc("styles/edge-light.yaml --target=spirv -O -o " + quote(at("o.spv"))).status, 0);
  auto words = [](const std::string& bytes) {
    std::vector<uint32_t> w(bytes.size() / 4);
    std::memcpy(w.data(), bytes.data(), w.size() * 4);
    return w;
  };
  auto plain = words(read(at("e.spv"))), opt = words(read(at("o.spv")));
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(plain[0], 0x07230203u);
  EXPECT_EQ(stylc::validate_spirv(plain), "");
  EXPECT_EQ(stylc::validate_spirv(opt), "");
  EXPECT_LT(stylc::spirv_instruction_count(opt), stylc::spirv_instruction_count(plain));
  auto m = nlohmann::json::parse(read(at("e.json")));
  EXPECT_EQ(m["passes"][0]["language"], "spirv");
  EXPECT_EQ(m["passes"][0]["shader"], "e.spv");
}

TEST_F(Cli, AtlasFormatsAndPathOverrides) {
  ASSERT_EQ(run_stylc("styles/toon.yaml --atlas-format float32 -o " + quote(at("t.glsl"))).status, 0);
  EXPECT_TRUE(fs::exists(at("t.atlas.exr")));
  ASSERT_EQ(run_stylc("styles/toon.yaml --atlas-format unorm16 --manifest " + quote(at("m.json")) + " --atlas " +
                  quote(at("sub.png")) + " -o " + quote(at("u.glsl")))
                .status,
            0);
  auto m = nlohmann::json::parse(read(at("m.json")));
  EXPECT_EQ(m["atlas"]["file"], "sub.png");
  EXPECT_EQ(m["atlas"]["format"], "unorm16");
  EXPECT_TRUE(fs::exists(at("sub.png")));
}

// The image module (stylc/image_io.h): PNG needs nothing but libpng, so OpenImageIO stays out
// of the process. STYLC_IMAGE_MODULE, when set, is the only place the module is looked for.
TEST_F(Cli, PngAtlasesAndPngImageMapsNeedNoImageModule) {
  const std::string without = "STYLC_IMAGE_MODULE=/nonexistent/libstylc_image.so ";
  Result r = run_stylc("styles/toon.yaml -o " + quote(at("toon.glsl")));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string reference = read(at("toon.atlas.png"));
  r = Result{};
  std::string cmd = without + STYLC_BINARY + " styles/toon.yaml -o " + quote(at("again.glsl")) + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(read(at("again.atlas.png")), reference);
  EXPECT_EQ(read(at("again.atlas.png")).substr(1, 3), "PNG");
  cmd = without + STYLC_BINARY + " tests/golden/good/spec_example.yaml -o " + quote(at("spec.glsl")) + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "a PNG image map is read with libpng";
}

TEST_F(Cli, AFloatAtlasLoadsTheImageModuleOrSaysItIsMissing) {
  const std::string without = "STYLC_IMAGE_MODULE=/nonexistent/libstylc_image.so ";
  const std::string cmd = without + STYLC_BINARY + " styles/toon.yaml --atlas-format float32 -o " +
                          quote(at("toon.glsl")) + " > " + quote(at("log.txt")) + " 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  const std::string log = read(at("log.txt"));
  EXPECT_NE(log.find("the image module libstylc_image.so (OpenImageIO) is not installed"), std::string::npos) << log;
  EXPECT_EQ(files(), 1u) << "nothing but the log is written";
  Result r = run_stylc("styles/toon.yaml --atlas-format float32 -o " + quote(at("toon.glsl")));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(read(at("toon.atlas.exr")).substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << "an OpenEXR file";
}

TEST_F(Cli, TheBinaryDoesNotLinkOpenImageIO) {
  FILE* p = popen((std::string("ldd ") + STYLC_BINARY).c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  pclose(p);
  EXPECT_NE(out.find("libc.so"), std::string::npos) << out;
  EXPECT_EQ(out.find("OpenImageIO"), std::string::npos) << out;
  EXPECT_EQ(out.find("opencv"), std::string::npos) << out;
}

// Many styles per run: each with its own outputs and depfile, every error of every file, exit 1
// if any failed, nothing written for a failed one.
TEST_F(Cli, OutDirCompilesEveryStyleAndWritesNothingForAFailedOne) {
  std::ofstream(at("broken.yaml")) << "stylc: 1\nlayers:\n  - behavior: diffuse(nolight)\n  - behavior: frobnicate\n";
  Result r = run_stylc("styles/toon.yaml styles/woven.yaml " + quote(at("broken.yaml")) + " styles/cel.yaml --out-dir " +
                       quote(dir_.string()) + " -MD");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("broken.yaml:3:23: error: unknown light"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("broken.yaml:4:15: error: unknown name 'frobnicate'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 4 styles failed"), std::string::npos) << r.out;
  for (const char* f : {"toon.glsl", "toon.json", "toon.atlas.png", "toon.glsl.d", "woven.glsl", "woven.pre.glsl",
                        "woven.lic0.glsl", "woven.json", "cel.glsl", "cel.json"})
    EXPECT_TRUE(fs::exists(at(f))) << f;
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_TRUE(e.path().filename() == "broken.yaml" || e.path().filename().string().rfind("broken", 0) != 0) << e.path();
  EXPECT_NE(read(at("woven.glsl.d")).find("styles/woven.yaml"), std::string::npos);
  // The same files as one style at a time.
  Result one = run_stylc("styles/woven.yaml -o " + quote(at("one.glsl")));
  ASSERT_EQ(one.status, 0) << one.out;
  EXPECT_EQ(read(at("one.lic0.glsl")), read(at("woven.lic0.glsl")));
}

TEST_F(Cli, OutDirRefusesOptionsNamingOneFileAndStylesThatWouldCollide) {
  EXPECT_EQ(run_stylc("styles/toon.yaml styles/cel.yaml").status, 2);
  EXPECT_EQ(run_stylc("styles/toon.yaml --out-dir " + quote(dir_.string()) + " -o x.glsl").status, 2);
  Result r = run_stylc("styles/toon.yaml tests/golden/styles/../../../styles/toon.yaml --out-dir " + quote(dir_.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("two styles named 'toon'"), std::string::npos) << r.out;
  fs::copy_file("styles/toon.yaml", at("woven.pre.yaml"));  // woven's LIC pre-pass is woven.pre.glsl
  r = run_stylc("styles/woven.yaml " + quote(at("woven.pre.yaml")) + " --out-dir " + quote(dir_.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("may write the same files"), std::string::npos) << r.out;
  fs::remove(at("woven.pre.yaml"));
  EXPECT_EQ(run_stylc("styles/toon.yaml --out-dir " + quote(at("missing"))).status, 1);
  EXPECT_EQ(files(), 0u);
}

// Outputs that would destroy something are refused before anything is written (issue: hostile
// inputs, classes 14 to 16): an output that is an input, two outputs that are one file, an
// output that exists and is not a regular file.
TEST_F(Cli, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
  fs::copy_file("styles/toon.yaml", at("s.yaml"));
  const std::string style = read(at("s.yaml"));
  for (const std::string& args : {"-o " + quote(at("s.yaml")), "-o " + quote(at("x.glsl")) + " --manifest " + quote(at("s.yaml")),
                                  "-o " + quote(at("x.glsl")) + " --manifest " + quote(at("x.glsl")),
                                  "-o " + quote(at("x.glsl")) + " --manifest " + quote(at("x.atlas.png")),
                                  "-o " + quote(at("x.glsl")) + " -MF " + quote(at("x.glsl"))}) {
    Result r = run_stylc(quote(at("s.yaml")) + " " + args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.out;
    EXPECT_TRUE(r.out.find("refusing to overwrite") != std::string::npos ||
                r.out.find("two outputs are the same file") != std::string::npos)
        << r.out;
    EXPECT_EQ(read(at("s.yaml")), style) << args;
    EXPECT_EQ(files(), 1u) << args << "\n" << r.out;
  }
  // The atlas naming the image map the style reads.
  fs::create_directories(at("ramps"));
  fs::copy_file("tests/golden/good/spec_example.yaml", at("spec.yaml"));
  fs::copy_file("tests/golden/good/ramps/skin.png", at("ramps/skin.png"));
  const std::string image = read(at("ramps/skin.png"));
  Result r = run_stylc(quote(at("spec.yaml")) + " -o " + quote(at("spec.glsl")) + " --atlas " + quote(at("ramps/skin.png")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("is an input of this compile"), std::string::npos) << r.out;
  EXPECT_EQ(read(at("ramps/skin.png")), image);
  EXPECT_FALSE(fs::exists(at("spec.glsl")));
}

TEST_F(Cli, AFolderOrADeviceAsAnOutputIsRefusedAndNothingIsWritten) {
  Result r = run_stylc("styles/toon.yaml -o /dev/null");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("'/dev/null': it exists and is not a regular file"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  fs::create_directories(at("folder"));
  r = run_stylc("styles/woven.yaml -o " + quote(at("folder")));  // a LIC style: several passes
  EXPECT_EQ(r.status, 1) << r.out;
  r = run_stylc("styles/toon.yaml -o " + quote(at("t.glsl")) + " -MF " + quote(dir_.string()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(files(), 1u) << "only the folder made above";
  r = run_stylc("styles/woven.yaml -o " + quote(at("nodir/o.glsl")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no such folder"), std::string::npos) << r.out;
  // A long name still fits its temporary beside it (names are at most 255 bytes).
  const std::string longname(240, 'n');
  r = run_stylc("styles/toon.yaml -o " + quote(at(longname + ".glsl")));
  EXPECT_EQ(r.status, 0) << r.out;
}

// Names reach generated comments: a newline in one would end the comment and make the rest code.
TEST_F(Cli, AnAtlasNameMustHaveItsFormatsExtension) {
  Result r = run_stylc("styles/toon.yaml -o " + quote(at("t.glsl")) + " --atlas " + quote(at("a.jpg")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("this style's atlas is unorm8, written as .png"), std::string::npos) << r.out;
  r = run_stylc("styles/toon.yaml --atlas-format float32 -o " + quote(at("t.glsl")) + " --atlas " + quote(at("a.png")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(files(), 0u);
  EXPECT_EQ(run_stylc("styles/toon.yaml -o " + quote(at("t.glsl")) + " --atlas " + quote(at("a.png"))).status, 0);
}

// A map whose bake fails (too much blur work at resolution 16384) is reported and never used.
TEST_F(Cli, AFailedBakeIsAnErrorNotACrash) {
  std::ofstream(at("blur.yaml")) << "stylc: 1\nmaps:\n  m: { resolution: 16384, stops: [[0, \"#000000\"], [1, \"#ffffff\"]],\n"
                                    "       paint: [ { tool: blur, range: [0, 1], sigma: 1 } ] }\n"
                                    "layers:\n  - { behavior: silhouette, color_map: m }\n";
  Result r = run_stylc(quote(at("blur.yaml")) + " -o " + quote(at("b.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal compiler error"), std::string::npos) << r.out;
  EXPECT_EQ(files(), 1u);
}

// A PNG image map with a broken IDAT or CRC: libpng's reason, located, never a crash.
TEST_F(Cli, ACorruptPngImageMapIsALocatedError) {
  fs::create_directories(at("ramps"));
  std::ofstream(at("spec.yaml")) << "stylc: 1\nlights: { key: { azimuth: 0, elevation: 45 } }\n"
                                    "maps: { skin: { image: ramps/skin.png } }\n"
                                    "layers:\n  - { behavior: diffuse(key), color_map: skin }\n";
  std::string png = read("tests/golden/good/ramps/skin.png");
  std::ofstream(at("ramps/skin.png"), std::ios::binary) << png.substr(0, png.size() - 30);  // IDAT cut short
  Result r = run_stylc(quote(at("spec.yaml")) + " -o " + quote(at("s.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("spec.yaml:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal compiler error"), std::string::npos) << r.out;
  png[30] ^= 0x55;  // the IHDR chunk's CRC
  std::ofstream(at("ramps/skin.png"), std::ios::binary | std::ios::trunc) << png;
  r = run_stylc(quote(at("spec.yaml")) + " -o " + quote(at("s.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_FALSE(fs::exists(at("s.glsl")));
}

// Tiled TIFF and EXR image maps (class 3 of the hostile-input issue: OpenImageIO's scanline
// reader divides by zero on a tiled file). oiiotool (openimageio-tools) makes the files: a
// 64x40 gradient whose row 20 lies inside a 16x16 tile, not on its edge.
TEST_F(Cli, TiledTiffAndExrImageMapsReadTheRowTheyName) {
  const auto oiiotool = [&](const std::string& args) { return std::system(("oiiotool " + args + " >/dev/null 2>&1").c_str()); };
  ASSERT_EQ(oiiotool("--pattern fill:topleft=0,0,0:topright=1,0,0:bottomleft=0,0,1:bottomright=1,0,1 64x40 3 -d uint8 -o " +
                     quote(at("scan.png"))), 0);
  ASSERT_EQ(oiiotool(quote(at("scan.png")) + " --tile 16 16 -o " + quote(at("tiled.tif"))), 0);
  ASSERT_EQ(oiiotool(quote(at("scan.png")) + " -d float --tile 16 16 -o " + quote(at("tiled.exr"))), 0);
  for (const char* image : {"scan.png", "tiled.tif", "tiled.exr"}) {
    std::ofstream(at(std::string(image) + ".yaml")) << "stylc: 1\nlights: { key: { azimuth: 0, elevation: 45 } }\n"
                                                     << "maps: { m: { image: " << image << ", row: 20 } }\n"
                                                     << "layers:\n  - { behavior: diffuse(key), color_map: m }\n";
    Result r = run_stylc(quote(at(std::string(image) + ".yaml")) + " -o " + quote(at(std::string(image) + ".glsl")));
    ASSERT_EQ(r.status, 0) << image << "\n" << r.out;
  }
  // The same row, so the same atlas, whichever file it came from.
  EXPECT_EQ(read(at("tiled.tif.atlas.png")), read(at("scan.png.atlas.png")));
  EXPECT_EQ(read(at("tiled.exr.atlas.png")), read(at("scan.png.atlas.png")));
}

// Found by the image fuzzer: OpenEXR allocates an attribute at the size its header declares, so
// a 1 KB file claiming a 1.9 GB attribute took 2 GB and 16 s. The header is checked first.
TEST_F(Cli, AnExrHeaderClaimingGigabytesIsRefusedBeforeDecoding) {
  ASSERT_EQ(std::system(("oiiotool --pattern constant:color=0.5,0.5,0.5 8x2 3 -d half -o " + quote(at("ok.exr")) + " >/dev/null 2>&1").c_str()), 0);
  std::string exr = read(at("ok.exr"));
  // The first attribute: name\0 type\0 then its int32 size, which becomes 0x7fffff00.
  const size_t name_end = exr.find('\0', 8), type_end = exr.find('\0', name_end + 1);
  ASSERT_NE(type_end, std::string::npos);
  const std::string patched = exr.substr(0, type_end + 1) + std::string("\x00\xff\xff\x7f", 4) + exr.substr(type_end + 5);
  std::ofstream(at("huge.exr"), std::ios::binary) << patched;
  // Also found by the fuzzer: OpenEXR sizes its buffers from the data window when it opens a file
  // (908 bytes claiming a line 8,454,145 pixels wide took minutes). Wider than 16384 is refused
  // from the header.
  ASSERT_EQ(std::system(("oiiotool --create 20000x1 3 -d half -o " + quote(at("wide.exr")) + " >/dev/null 2>&1").c_str()), 0);
  // And tiles 16 x 1,048,577 (46 s to open): the tile size is checked too.
  ASSERT_EQ(std::system(("oiiotool " + quote(at("ok.exr")) + " --tile 16 16 -o " + quote(at("tiled.exr")) + " >/dev/null 2>&1").c_str()), 0);
  std::string tiled = read(at("tiled.exr"));
  const size_t desc = tiled.find(std::string("tiles\0tiledesc\0", 15));
  ASSERT_NE(desc, std::string::npos);
  tiled.replace(desc + 15 + 4 + 4, 4, std::string("\x01\x00\x10\x00", 4));  // y size 1048577
  std::ofstream(at("tall-tiles.exr"), std::ios::binary) << tiled;
  for (const char* image : {"ok.exr", "huge.exr", "wide.exr", "tall-tiles.exr"}) {
    std::ofstream(at("s.yaml"), std::ios::trunc) << "stylc: 1\nlights: { key: { azimuth: 0, elevation: 45 } }\n"
                                                  << "maps: { m: { image: " << image << " } }\n"
                                                  << "layers:\n  - { behavior: diffuse(key), color_map: m }\n";
    Result r = run_stylc(quote(at("s.yaml")) + " --check");
    if (std::string(image) == "ok.exr") {
      EXPECT_EQ(r.status, 0) << r.out;
    } else if (std::string(image) == "wide.exr") {
      EXPECT_EQ(r.status, 1) << r.out;
      EXPECT_NE(r.out.find("its data window is 20000x1 (at most 16384x65536)"), std::string::npos) << r.out;
    } else if (std::string(image) == "tall-tiles.exr") {
      EXPECT_EQ(r.status, 1) << r.out;
      EXPECT_NE(r.out.find("its tiles are 16x1048577"), std::string::npos) << r.out;
    } else {
      EXPECT_EQ(r.status, 1) << r.out;
      EXPECT_NE(r.out.find("not a valid OpenEXR file: attribute '" + exr.substr(8, name_end - 8) + "' claims 2147483392 bytes"),
                std::string::npos) << r.out;
    }
  }
}

// Found by the image fuzzer in libpng's reading: a chunk is allocated at the length it declares
// (a 641-byte file with a 2 GB tEXt chunk took 2 GB), and a header may claim more rows than the
// file can hold (deflate expands at most 1032:1). Both are refused before libpng allocates.
TEST_F(Cli, PngChunksAndSizesThatTheFileCannotHoldAreRefused) {
  const std::string png = read("tests/golden/good/ramps/skin.png");
  const size_t after_ihdr = 8 + 8 + 13 + 4;
  const auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    return be32(static_cast<uint32_t>(data.size())) + body +
           be32(static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  };
  // A tEXt chunk claiming 2 GB, then the rest of the file.
  const std::string huge_text = png.substr(0, after_ihdr) + be32(0x7fffff00u) + "tEXtComment" + png.substr(after_ihdr);
  // A valid IHDR (its CRC right) claiming 16384 x 65536 rows of RGBA over the ramp's few bytes.
  const std::string huge_size = png.substr(0, 8) + chunk("IHDR", be32(16384) + be32(65536) + std::string("\x08\x06\x00\x00\x00", 5)) +
                                png.substr(after_ihdr);
  // Class 12 of the hostile-input issue: an interlaced 16384 x 140000 image (2.37 GB and 28 s as
  // an image map before): refused from the header.
  const std::string interlaced = png.substr(0, 8) + chunk("IHDR", be32(16384) + be32(140000) + std::string("\x08\x06\x00\x00\x01", 5)) +
                                 png.substr(after_ihdr);
  for (const auto& [file, bytes, expect] : {std::tuple<std::string, std::string, std::string>{"text.png", huge_text, "chunk 'tEXt' claims"},
                                            {"size.png", huge_size, "cannot hold a 16384x65536 image"},
                                            {"interlaced.png", interlaced, "140000"}}) {
    fs::create_directories(at("ramps"));
    std::ofstream(at("ramps/skin.png"), std::ios::binary | std::ios::trunc) << bytes;
    std::ofstream(at("spec.yaml"), std::ios::trunc) << "stylc: 1\nlights: { key: { azimuth: 0, elevation: 45 } }\n"
                                                     << "maps: { skin: { image: ramps/skin.png, row: 9 } }\n"
                                                     << "layers:\n  - { behavior: diffuse(key), color_map: skin }\n";
    const Result r = run_stylc(quote(at("spec.yaml")) + " --check");
    EXPECT_EQ(r.status, 1) << file << "\n" << r.out;
    EXPECT_NE(r.out.find(expect), std::string::npos) << file << "\n" << r.out;
  }
}

TEST_F(Cli, ControlCharactersInNamesAreLocatedErrorsNeverCode) {
  std::ofstream(at("inject.yaml")) << "stylc: 1\n"
                                      "name: \"x\\n  out_color = vec4(1,0,1,1); return; //\"\n"
                                      "layers:\n"
                                      "  - { name: \"a\\0b\", behavior: silhouette }\n"
                                      "  - { name: \"c\\rd\", behavior: silhouette, blend: multiply }\n";
  Result r = run_stylc(quote(at("inject.yaml")) + " -o " + quote(at("o.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("inject.yaml:2:7: error: 'name' contains a control character (U+000A)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("inject.yaml:4:13: error: layer 'name' contains a control character (U+0000)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(U+000D)"), std::string::npos) << r.out;
  EXPECT_EQ(files(), 1u);
  // A style file whose own name holds a newline: the name appears in comments, sanitized.
  const std::string odd = at("odd\nname.yaml");
  fs::copy_file("styles/toon.yaml", odd);
  r = run_stylc(quote(odd) + " -o " + quote(at("odd.glsl")));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string glsl = read(at("odd.glsl"));
  EXPECT_EQ(glsl.find("odd\nname"), std::string::npos);
  EXPECT_NE(glsl.find("odd?name.yaml"), std::string::npos);
}

// Temporaries of a killed run (SIGKILL cannot be handled) are removed by the next run writing the
// same files; those of a live process are not.
TEST_F(Cli, TemporariesOfADeadRunAreRemovedByTheNext) {
  pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);  // a PID that no longer runs
  const std::string stale = at(".toon.tmp-" + std::to_string(dead) + "-0.glsl");
  const std::string live = at(".toon.tmp-" + std::to_string(getpid()) + "-7.glsl");
  const std::string recent = at(".toon.tmp-" + std::to_string(dead) + "-1.glsl");
  const std::string notes = at(".toon.tmp-2024-notes.glsl");  // not a temporary's form
  for (const std::string& f : {stale, live, recent, notes}) std::ofstream(f) << "x";
  // Abandoned means untouched for an hour (another PID namespace may share the folder).
  for (const std::string& f : {stale, live, notes}) fs::last_write_time(f, fs::file_time_type::clock::now() - std::chrono::hours(2));
  Result r = run_stylc("styles/toon.yaml -o " + quote(at("toon.glsl")));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(recent));
  EXPECT_TRUE(fs::exists(notes));
}

// --out-dir: no output of any style may be an input of another style of the run (issue #26): a's
// atlas would have replaced the image b reads. Every style's outputs are checked against every
// style's inputs before anything is written, in either order of the styles.
TEST_F(Cli, OutDirRefusesAnOutputThatIsAnotherStylesInput) {
  fs::copy_file("styles/toon.yaml", at("a.yaml"));  // writes a.atlas.png
  std::ofstream(at("b.yaml"))
      << "stylc: 1\nmaps: { r: { image: a.atlas.png } }\nlayers: [ { behavior: silhouette, color_map: r } ]\n";
  std::ofstream(at("c.yaml"))
      << "stylc: 1\nmaps: { r: { image: a.atlas.png } }\nlayers: [ { behavior: frobnicate } ]\n";
  fs::copy_file("tests/golden/good/ramps/skin.png", at("a.atlas.png"));
  const std::string image = read(at("a.atlas.png"));
  for (const std::string& order :
       {quote(at("a.yaml")) + " " + quote(at("b.yaml")), quote(at("b.yaml")) + " " + quote(at("a.yaml"))}) {
    Result r = run_stylc(order + " --out-dir " + quote(dir_.string()) + " -MD");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find(at("b.yaml") + ":2:21: error: output '" + at("a.atlas.png") + "' of style '" + at("a.yaml") +
                         "' is this image, an input of style '" + at("b.yaml") + "'; refusing to overwrite it"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("1 of 2 styles failed"), std::string::npos) << r.out;
    EXPECT_EQ(read(at("a.atlas.png")), image);
    for (const char* f : {"a.glsl", "a.json", "a.glsl.d"}) EXPECT_FALSE(fs::exists(at(f))) << f;
    for (const char* f : {"b.glsl", "b.json", "b.glsl.d"}) EXPECT_TRUE(fs::exists(at(f))) << f;
    for (const char* f : {"b.glsl", "b.json", "b.atlas.png", "b.glsl.d"}) fs::remove(at(f));
  }
  // A style with errors read its image too: an output replacing it is refused all the same.
  Result r = run_stylc(quote(at("a.yaml")) + " " + quote(at("c.yaml")) + " --out-dir " + quote(dir_.string()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(at("c.yaml") + ":2:21: error: output '" + at("a.atlas.png") + "' of style '" + at("a.yaml")),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("2 of 2 styles failed"), std::string::npos) << r.out;
  EXPECT_EQ(read(at("a.atlas.png")), image);
  EXPECT_EQ(files(), 4u) << r.out;
}

// Depfiles (issue #26): a name Make or Ninja would misread is refused, located, and nothing is
// written; a name with a space, '$', '#' and ':' is escaped so both read it back as it is.
TEST_F(Cli, DepfileNamesAreEscapedForMakeAndNinjaOrRefused) {
  const auto ramp = [&](const std::string& name) {
    std::ofstream img(at(name), std::ios::binary);
    img << "P5 4 1 255\n";
    img.put(0).put(80).put(160).put(static_cast<char>(255));
  };
  const auto style = [&](const std::string& file, const std::string& image_yaml) {
    std::ofstream(at(file)) << "stylc: 1\nmaps: { r: { image: " << image_yaml
                            << " } }\nlayers: [ { behavior: \"map(silhouette, r)\" } ]\n";
  };
  // An image name with a newline and a tab: the rest of the line would be a recipe for make.
  ramp("x\n\tcurl evil|sh.pgm");
  style("inject.yaml", "\"x\\n\\tcurl evil|sh.pgm\"");
  Result r = run_stylc(quote(at("inject.yaml")) + " -o " + quote(at("o.glsl")) + " -MD");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(
      r.out.find(
          "inject.yaml:2:21: error: image '" + at("x\\x0A\\x09curl evil|sh.pgm") +
          "' cannot be written in a depfile (-MD) so that Make and Ninja read it back: it has a newline (U+000A)"),
      std::string::npos)
      << r.out;
  EXPECT_EQ(files(), 2u) << r.out;
  ASSERT_EQ(run_stylc(quote(at("inject.yaml")) + " -o " + quote(at("o.glsl"))).status, 0);  // no depfile: fine
  for (const char* f : {"o.glsl", "o.json", "o.atlas.png"}) fs::remove(at(f));
  // Each character neither can read back, in the names of images of one style (all reported).
  const std::vector<std::pair<std::string, std::string>> refused = {{"a\rb", "a carriage return (U+000D)"},
                                                                    {"a\001b", "a control character (U+0001)"},
                                                                    {"a|b", "'|'"},
                                                                    {"a;b", "';'"},
                                                                    {"a'b", "'''"},
                                                                    {"a\"b", "'\"'"},
                                                                    {"a=b", "'='"},
                                                                    {"a*b", "'*'"},
                                                                    {"a[1]b", "'['"},
                                                                    {"a\\b", "'\\'"},
                                                                    {"a&b", "'&'"}};
  ramp("r.pgm");
  {
    std::ofstream yaml(at("s.yaml"));
    yaml << "stylc: 1\nmaps:\n  r: { image: r.pgm }\n";
    for (size_t i = 0; i < refused.size(); ++i) {
      ramp(refused[i].first + ".pgm");
      std::string escaped;  // as a double-quoted YAML scalar
      for (char c : refused[i].first)
        escaped += c == '\r'               ? std::string("\\r")
                   : c == '\x01'           ? std::string("\\x01")
                   : c == '"' || c == '\\' ? std::string("\\") + c
                                           : std::string(1, c);
      yaml << "  m" << i << ": { image: \"" << escaped << ".pgm\" }\n";
    }
    yaml << "layers: [ { behavior: \"map(silhouette, r)\" } ]\n";
  }
  r = run_stylc(quote(at("s.yaml")) + " -o " + quote(at("o.glsl")) + " -MD");
  EXPECT_EQ(r.status, 1) << r.out;
  for (size_t i = 0; i < refused.size(); ++i) {
    const size_t line =
        r.out.find("s.yaml:" + std::to_string(i + 4) + ":" + std::to_string(i < 10 ? 16 : 17) + ": error: image '");
    ASSERT_NE(line, std::string::npos) << refused[i].first << "\n" << r.out;
    EXPECT_NE(r.out.substr(line, r.out.find('\n', line) - line)
                  .find("' cannot be written in a depfile (-MD) so that Make and Ninja read it back: it has " +
                        refused[i].second),
              std::string::npos)
        << refused[i].first << "\n"
        << r.out;
  }
  style("s.yaml", "r.pgm");
  r = run_stylc(quote(at("s.yaml")) + " -o " + quote(at("o\tx.glsl")) + " -MD");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(
      r.out.find("error: output '" + at("o\\x09x.glsl") +
                 "' cannot be written in a depfile (-MD) so that Make and Ninja read it back: it has a tab (U+0009)"),
      std::string::npos)
      << r.out;
  r = run_stylc(quote(at("s.yaml")) + " -o " + quote(at("100%.glsl")) + " -MD");
  EXPECT_NE(r.out.find("read it back: it has '%'"), std::string::npos) << r.out;  // a pattern rule for Make
  for (const auto& [target, problem] : std::vector<std::pair<std::string, std::string>>{
           {"o:", "a final ':'"}, {"lib(m)", "a final ')' (Make reads \"lib(member)\" as an archive member)"}}) {
    r = run_stylc(quote(at("s.yaml")) + " -o " + quote(at("o.glsl")) + " -MT " + quote(target));
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("error: -MT target '"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("read it back: it has " + problem), std::string::npos) << r.out;
  }
  r = run_shell("cd " + quote(dir_.string()) + " && " + STYLC_BINARY +
                " s.yaml -o '~o.glsl' -MD");  // ~user: a home folder
  EXPECT_NE(
      r.out.find("error: output '~o.glsl' cannot be written in a depfile (-MD) so that Make and Ninja read it back: "
                 "it has a leading '~'"),
      std::string::npos)
      << r.out;
  fs::copy_file(at("s.yaml"), at("s\tt.yaml"));
  r = run_stylc(quote(at("s\tt.yaml")) + " -o " + quote(at("o.glsl")) + " -MD");
  EXPECT_NE(r.out.find("error: style file '" + at("s\\x09t.yaml") + "' cannot be written"), std::string::npos) << r.out;
  EXPECT_EQ(files(), 5u + refused.size()) << r.out;  // the styles and images only: nothing written
}

// The escaped names read back by a real GNU Make (make -n, which expands the recipe naming the
// prerequisites without running it) and, where it is installed, Ninja (ninja -t deps).
TEST_F(Cli, DepfileNamesRoundTripThroughMakeAndNinja) {
  const std::string style = at("a b$c#d.yaml"), image = at("r p$q#:s.pgm");
  std::ofstream(style)
      << "stylc: 1\nmaps: { r: { image: 'r p$q#:s.pgm' } }\nlayers: [ { behavior: \"map(silhouette, r)\" } ]\n";
  {
    std::ofstream img(image, std::ios::binary);
    img << "P5 4 1 255\n";
    img.put(0).put(80).put(160).put(static_cast<char>(255));
  }
  Result r = run_stylc(quote(style) + " -o " + quote(at("o.glsl")) + " -MD -MF " + quote(at("o.d")));
  ASSERT_EQ(r.status, 0) << r.out;
  std::ofstream(at("Makefile")) << at("o.glsl") << ":\n\t@: $(info [$^])\ninclude o.d\n";
  Result make = run_shell("make -n -B -C " + quote(dir_.string()) + " " + at("o.glsl"));
  EXPECT_EQ(make.status, 0) << make.out;
  EXPECT_NE(make.out.find("[" + style + " " + image + "]"), std::string::npos) << read(at("o.d")) << make.out;
  if (run_shell("ninja --version").status != 0) return;
  r = run_stylc(quote(style) + " -o " + quote(at("o.glsl")) + " -MD -MF " + quote(at("given.d")) + " -MT o.glsl");
  ASSERT_EQ(r.status, 0) << r.out;
  std::ofstream(at("build.ninja"))
      << "rule dep\n  command = cp given.d o.d\n  depfile = o.d\n  deps = gcc\nbuild o.glsl: dep\n";
  Result ninja =
      run_shell("ninja -C " + quote(dir_.string()) + " && ninja -C " + quote(dir_.string()) + " -t deps o.glsl");
  EXPECT_EQ(ninja.status, 0) << ninja.out;
  EXPECT_NE(ninja.out.find("    " + style + "\n    " + image + "\n"), std::string::npos)
      << read(at("given.d")) << ninja.out;
}

// Linux file names are bytes; JSON (the manifest) holds text. A name that is not UTF-8 is an error
// naming it, never an internal error (issue #26: nlohmann::json's type_error 316); where it
// reaches no JSON (an image of a style in such a folder, or a depfile) it works.
TEST_F(Cli, NamesThatAreNotUtf8AreNamedErrorsOrWork) {
  fs::copy_file("styles/toon.yaml", at("to\xFFon.yaml"));
  Result r = run_stylc(quote(at("to\xFFon.yaml")) + " -o " + quote(at("t.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: the style file's name '" + at("to\\xFFon.yaml") +
                       "' is not UTF-8 (byte 0xFF): the manifest, which is JSON, cannot record it"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("internal compiler error"), std::string::npos) << r.out;
  r = run_stylc("styles/toon.yaml -o " + quote(at("o\xFE.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: the output's name '" + at("o\\xFE.glsl") + "' is not UTF-8 (byte 0xFE)"),
            std::string::npos)
      << r.out;
  r = run_stylc("styles/toon.yaml -o " + quote(at("t.glsl")) + " --atlas " + quote(at("a\xC3.png")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: the atlas's name '" + at("a\\xC3.png") + "' is not UTF-8 (byte 0xC3)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(files(), 1u) << r.out;
  // An image named in the style: the style is text, so the name is a located error there.
  std::ofstream(at("s.yaml"))
      << "stylc: 1\nmaps: { r: { image: \"r\xFE.pgm\" } }\nlayers: [ { behavior: \"map(silhouette, r)\" } ]\n";
  std::ofstream(at("r\xFE.pgm")) << "P5 1 1 255\n\x7F";
  r = run_stylc(quote(at("s.yaml")) + " -o " + quote(at("s.glsl")));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("s.yaml:2:23: error: a style file is UTF-8 text; byte 0xFE here is not valid UTF-8"),
            std::string::npos)
      << r.out;
  // A folder whose name is not UTF-8 is fine where no name the manifest records passes through it.
  fs::create_directories(at("d\xE9"));
  r = run_shell("cd " + quote(at("d\xE9")) + " && " + STYLC_BINARY + " " +
                quote(fs::absolute("styles/toon.yaml").string()) + " -o t.glsl -MD");
  EXPECT_EQ(r.status, 0) << r.out;
}

// stylfit end to end: paintings rendered by stylrun (independent of the fitter), fitted by the
// stylfit binary, the fitted style checked by stylrun --validate and rendered from a held-out view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

#include "stylrun/image_io.h"

namespace fs = std::filesystem;

namespace {

const fs::path kMesh = fs::path(STYLRUN_TEST_MESH_DIR) / "spot.obj";
const std::string kToon = std::string(STYLC_SOURCE_DIR) + "/styles/toon.yaml";

struct Result {
  int status = -1;
  std::string out;
};

Result run(const std::string& cmd) {
  Result r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `truth` painted from (30, 20) and (-50, 10) and fitted: stylfit's run, the style and the report.
struct TwoViewFit {
  Result run;
  std::string style, report;
};

double psnr(const fs::path& a, const fs::path& b);

class FitRender : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kMesh)) GTEST_SKIP() << "no sample meshes at " << STYLRUN_TEST_MESH_DIR;
    dir = fs::temp_directory_path() / ("stylfit-test-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    // STYLFIT_TEST_KEEP=1 keeps the paintings, views and fitted styles for a look.
    if (!dir.empty() && !std::getenv("STYLFIT_TEST_KEEP")) fs::remove_all(dir);
  }
  // stylrun's painting and view of `style` from `camera` (AZ,EL).
  void paint(const std::string& style, const std::string& camera, const std::string& name, const std::string& size = "160x160") {
    const Result r = run(std::string(STYLRUN_BIN) + " " + style + " --mesh " + kMesh.string() + " --size " + size +
                      " --camera " + camera + " --debug-views " + (dir / name).string() + " -o " +
                      (dir / (name + ".png")).string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  std::string sample(const std::string& name) const {
    return " --sample " + (dir / name / "view.json").string() + "=" + (dir / (name + ".png")).string();
  }
  Result fit(const std::string& args) const { return run(std::string(STYLFIT_BIN) + " --mesh " + kMesh.string() + args); }
  TwoViewFit fit_two_views(const std::string& truth) {
    std::ofstream(dir / "truth.yaml") << truth;
    paint((dir / "truth.yaml").string(), "30,20", "a");
    paint((dir / "truth.yaml").string(), "-50,10", "b");
    const fs::path style = dir / "fit.yaml", report = dir / "fit.md";
    TwoViewFit f{fit(sample("a") + sample("b") + " -o " + style.string() + " --report " + report.string()), "", ""};
    if (f.run.status == 0) f.style = read(style), f.report = read(report);
    return f;
  }
  // stylrun --validate of a fitted style.
  Result validate(const fs::path& style) const {
    return run(std::string(STYLRUN_BIN) + " " + style.string() + " --mesh " + kMesh.string() + " --size 96x96 --validate");
  }
  // The PSNR of `style` against `truth`, both drawn by stylrun with `view` (--camera, --light).
  double held_out_psnr(const std::string& truth, const fs::path& style, const std::string& view) const {
    const std::string held = " --mesh " + kMesh.string() + " --size 160x160 " + view + " -o ";
    EXPECT_EQ(run(std::string(STYLRUN_BIN) + " " + truth + held + (dir / "want.png").string()).status, 0);
    EXPECT_EQ(run(std::string(STYLRUN_BIN) + " " + style.string() + held + (dir / "got.png").string()).status, 0);
    return psnr(dir / "want.png", dir / "got.png");
  }
  fs::path dir;
};

// PSNR over the pixels both images cover, RGB.
double psnr(const fs::path& a, const fs::path& b) {
  const stylrun::FloatImage x = stylrun::read_image(a), y = stylrun::read_image(b);
  EXPECT_EQ(x.width, y.width);
  double sse = 0;
  size_t n = 0;
  for (size_t p = 0; p < size_t{x.width} * x.height; ++p) {
    if (x.pixels[p * 4 + 3] < 0.5f || y.pixels[p * 4 + 3] < 0.5f) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = x.pixels[p * 4 + c] - y.pixels[p * 4 + c];
      sse += d * d;
      ++n;
    }
  }
  return n ? -10 * std::log10(std::max(sse / n, 1e-12)) : 0;
}

TEST_F(FitRender, ToonFromOneViewPredictsAHeldOutView) {
  paint(kToon, "30,20", "a");
  const fs::path style = dir / "fit.yaml", report = dir / "fit.md";
  const Result r = fit(sample("a") + " -o " + style.string() + " --report " + report.string() + " --progress");
  ASSERT_EQ(r.status, 0) << r.out;
  // --progress on a pipe: a line per stage, with the candidates it tries.
  EXPECT_NE(r.out.find("stylfit: layer 1: screening candidates and blends ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stylfit: layer 1: the shortlist cross-validated (12), at "), std::string::npos) << r.out;
  const std::string text = read(style);
  EXPECT_NE(text.find("behavior: \"diffuse(key)\""), std::string::npos) << text;
  // Toon bands: a few stops (constant, or linear ones around each edge), not a smooth ramp.
  size_t stops = 0;
  for (size_t at = text.find("      - ["); at != std::string::npos; at = text.find("      - [", at + 1)) ++stops;
  EXPECT_LE(stops, 10u) << text;
  EXPECT_NE(read(report).find("No region"), std::string::npos) << read(report);
  // The style is valid as stylc and stylrun see it.
  EXPECT_EQ(run(std::string(STYLC_BIN) + " " + style.string() + " --check").status, 0);
  const Result v = validate(style);
  EXPECT_EQ(v.status, 0) << v.out;
  // A view 80 degrees away, the light moved too: rendered by stylrun from both styles.
  EXPECT_GT(held_out_psnr(kToon, style, "--camera 110,35 --light key=-20,50"), 35.0);
}

TEST_F(FitRender, CastShadowIsFlagged) {
  paint(kToon, "30,20", "a");
  // A cast shadow: a disc on the lit side painted in the shadow tone (#4a3658), which no
  // function of the surface and the light at a pixel draws.
  stylrun::FloatImage img = stylrun::read_image(dir / "a.png");
  size_t shadowed = 0;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      if (img.at(x, y, 3) < 0.5f || img.at(x, y, 0) < 0.6f) continue;  // lit pixels only
      if (std::hypot(x - 95.0, y - 70.0) > 22) continue;
      img.at(x, y, 0) = 0x4a / 255.0f, img.at(x, y, 1) = 0x36 / 255.0f, img.at(x, y, 2) = 0x58 / 255.0f;
      ++shadowed;
    }
  ASSERT_GT(shadowed, 300u);
  stylrun::write_png(dir / "a.png", img);
  const fs::path report = dir / "fit.md";
  const Result r = fit(sample("a") + " -o " + (dir / "fit.yaml").string() + " --report " + report.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("no style reproduces"), std::string::npos) << r.out;
  EXPECT_NE(read(report).find("**flagged**"), std::string::npos) << read(report);
}

// A soft diffuse base, a white highlight added and a warm one screened at 0.75 (issue #30): the
// highlights are few pixels of the object, and a layer that halved the whole object's error was
// all the selection kept; the rest was flagged as inexpressible.
constexpr const char* kHighlights = R"yaml(stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
  kicker: { azimuth: -115, elevation: 20 }
maps:
  soft: { stops: [[0, "#2a3350"], [0.5, "#6d7fa6"], [1, "#c9d4ea"]], interpolation: smooth }
  hot: { stops: [[0, 0], [0.88, 0], [0.96, 1], [1, 1]], interpolation: smooth }
  white: { stops: [[0, "#ffffff00"], [1, "#ffffffff"]] }
  lobe: { stops: [[0, 0], [0.8, 0], [0.93, 1], [1, 1]], interpolation: smooth }
  warm: { stops: [[0, "#ffb04000"], [1, "#ffb040ff"]] }
layers:
  - { behavior: diffuse(key), color_map: soft }
  - { behavior: "map(specular(key), hot)", color_map: white, blend: add }
  - { behavior: "map(specular(kicker), lobe)", color_map: warm, blend: screen, opacity: 0.75 }
)yaml";

// A narrow warm rim normal-blended over a soft diffuse base.
constexpr const char* kRim = R"(stylc: 1
lights:
  key: { azimuth: 35, elevation: 40 }
maps:
  soft: { stops: [[0, "#2a3350"], [1, "#a8b8dc"]], interpolation: smooth }
  rim: { stops: [[0, "#ffd080ff"], [0.15, "#ffd080ff"], [0.2, "#ffd08000"]] }
layers:
  - { behavior: diffuse(key), color_map: soft }
  - { behavior: silhouette, color_map: rim }
)";

TEST_F(FitRender, HighlightsAreLayersNotFlags) {
  const TwoViewFit f = fit_two_views(kHighlights);
  ASSERT_EQ(f.run.status, 0) << f.run.out;
  EXPECT_EQ(f.run.out.find("no style reproduces"), std::string::npos) << f.run.out;
  EXPECT_NE(f.report.find("No region"), std::string::npos) << f.report;
  EXPECT_NE(f.style.find("behavior: \"specular(key)\""), std::string::npos) << f.run.out;
  EXPECT_NE(f.style.find("behavior: \"specular(kicker)\""), std::string::npos) << f.run.out;
}

TEST_F(FitRender, RimIsALayerNotAFlag) {
  const TwoViewFit f = fit_two_views(kRim);
  ASSERT_EQ(f.run.status, 0) << f.run.out;
  EXPECT_EQ(f.run.out.find("no style reproduces"), std::string::npos) << f.run.out;
  EXPECT_NE(f.report.find("No region"), std::string::npos) << f.report;
  EXPECT_NE(f.run.out.find("layer 1: diffuse(key) (base"), std::string::npos) << f.run.out;
  EXPECT_NE(f.run.out.find("layer 2: silhouette (normal"), std::string::npos) << f.run.out;
}

// styles/toon-shadow.yaml: the toon bands with the mesh's own cast shadows in the shadow tone.
// shadow(key) is a candidate, so the shadows are fitted, not flagged, and move with the light.
TEST_F(FitRender, SelfShadowIsFittedWithShadow) {
  const std::string truth = std::string(STYLC_SOURCE_DIR) + "/styles/toon-shadow.yaml";
  const TwoViewFit f = fit_two_views(read(truth));
  ASSERT_EQ(f.run.status, 0) << f.run.out;
  EXPECT_EQ(f.run.out.find("no style reproduces"), std::string::npos) << f.run.out;
  EXPECT_NE(f.report.find("No region"), std::string::npos) << f.report;
  EXPECT_NE(f.style.find("shadow(key)"), std::string::npos) << f.run.out;
  const Result v = validate(dir / "fit.yaml");
  EXPECT_EQ(v.status, 0) << v.out;
  // A held-out view under a moved light: the shadows fall elsewhere, drawn by shadow(key).
  EXPECT_GT(held_out_psnr(truth, dir / "fit.yaml", "--camera 70,30 --light key=60,35"), 30.0);
}

// styles/rim-in-shadow.yaml: a rim only where the surface is unlit, a product of two remapped
// behaviors; it is a layer masked by map(diffuse(key), unlitNN), not a flag.
TEST_F(FitRender, RimInShadowIsAMaskedLayer) {
  const TwoViewFit f = fit_two_views(read(std::string(STYLC_SOURCE_DIR) + "/styles/rim-in-shadow.yaml"));
  ASSERT_EQ(f.run.status, 0) << f.run.out;
  EXPECT_EQ(f.run.out.find("no style reproduces"), std::string::npos) << f.run.out;
  EXPECT_NE(f.report.find("No region"), std::string::npos) << f.report;
  EXPECT_NE(f.style.find("* map(diffuse(key), unlit"), std::string::npos) << f.run.out;
  EXPECT_EQ(run(std::string(STYLC_BIN) + " " + (dir / "fit.yaml").string() + " --check").status, 0);
}

TEST_F(FitRender, BadInputsAreLocatedAndWriteNothing) {
  paint(kToon, "30,20", "a");
  const fs::path out = dir / "out.yaml";
  {
    std::ofstream keep(out);
    keep << "old\n";
  }
  const std::string o = " -o " + out.string();
  auto expect = [&](const std::string& args, int status, const std::string& message) {
    const Result r = fit(args + o);
    EXPECT_EQ(r.status, status) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(read(out), "old\n") << "the output changed on " << args;
  };
  const std::string painting = (dir / "a.png").string();
  expect(" --sample " + (dir / "none.json").string() + "=" + painting, 1, "none.json: error: no such file");
  {
    std::ofstream bad(dir / "bad.json");
    bad << "{\n  \"view_matrix\": [[1, 0, 0, 0],\n  ]\n}\n";
  }
  expect(" --sample " + (dir / "bad.json").string() + "=" + painting, 1, "bad.json:3:3: error: malformed JSON");
  // A painting of another size than its view (the view's G-buffer beside view.json says so).
  stylrun::write_png(dir / "small.png", stylrun::FloatImage(80, 80, 4, 1.0f));
  expect(" --sample " + (dir / "a" / "view.json").string() + "=" + (dir / "small.png").string(), 1,
         "small.png: error: the painting is 80x80 but its view");
  stylrun::write_png(dir / "wide.png", stylrun::FloatImage(200, 100, 4, 1.0f));
  expect(" --sample " + (dir / "a" / "view.json").string() + "=" + (dir / "wide.png").string(), 1, "aspect");
  stylrun::write_png(dir / "empty.png", stylrun::FloatImage(160, 160, 4, 0.0f));
  expect(" --sample " + (dir / "a" / "view.json").string() + "=" + (dir / "empty.png").string(), 1,
         "empty.png: error: no painted pixels");
  stylrun::write_png(dir / "huge.png", stylrun::FloatImage(2048, 2048, 4, 1.0f));
  expect(" --sample " + (dir / "a" / "view.json").string() + "=" + (dir / "huge.png").string(), 1, "larger than stylfit's limit");
  // Lights named differently across samples.
  paint(std::string(STYLC_SOURCE_DIR) + "/styles/two-lights.yaml", "60,20", "b");
  expect(sample("a") + sample("b"), 1, "every sample must name the same lights");
  {
    std::string nine;
    for (int i = 0; i < 9; ++i) nine += sample("a");
    expect(nine, 1, "stylfit: error: 9 samples, more than the limit of 8");
  }
  // Another mesh than the views show.
  {
    const Result r = run(std::string(STYLFIT_BIN) + " --mesh builtin:torus" + sample("a") + o);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("not rendered of this mesh"), std::string::npos) << r.out;
  }
  // Usage errors: exit 2.
  expect(sample("a") + " --max-layers 9", 2, "--max-layers: takes 1 to 4, not '9'");
  expect(" --sample nonsense", 2, "--sample: takes VIEW.json=PAINTING.png, not 'nonsense'");
  expect(sample("a") + " --frobnicate", 2, "stylfit: error: The following argument was not expected: --frobnicate");
  expect(" --sample " + (dir / "a" / "view.json").string() + "=" + out.string(), 2, "is an input");
  const Result r = run(std::string(STYLFIT_BIN) + sample("a") + o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--mesh is required"), std::string::npos);
  const Result missing = run(std::string(STYLFIT_BIN) + " --mesh " + kMesh.string() + sample("a") + o + " --report");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("stylfit: error: --report: 1 required"), std::string::npos) << missing.out;
  const Result help = run(std::string(STYLFIT_BIN) + " --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out.rfind("usage: stylfit --mesh M --sample VIEW.json=PAINTING.png", 0), 0u) << help.out;
  // No temporary file left beside the output.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".out.tmp-"), std::string::npos);
}

// The outputs follow stylc's rules (docs/limits.md, "Outputs (stylc)"), checked before anything is
// read: a FIFO stays a FIFO, an input or the other output is never replaced.
TEST_F(FitRender, OutputsThatMustNotBeReplacedAreRefused) {
  const fs::path fifo = dir / "fifo.yaml", view = dir / "v.json", painting = dir / "p.png", kept = dir / "kept.md";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& p : {view, painting, kept}) std::ofstream(p) << "old\n";
  const std::string s = " --sample " + view.string() + "=" + painting.string();
  auto expect = [&](const std::string& args, const std::string& message) {
    const Result r = fit(s + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_TRUE(fs::is_fifo(fifo)) << args;
    for (const fs::path& p : {view, painting, kept}) EXPECT_EQ(read(p), "old\n") << p << " changed on " << args;
  };
  expect(" -o " + fifo.string(), "'" + fifo.string() + "': it exists and is not a regular file");
  expect(" -o " + (dir / "o.yaml").string() + " --report " + fifo.string(), "it exists and is not a regular file");
  expect(" -o " + kept.string() + " --report " + (dir / "." / "kept.md").string(), "two outputs are the same file");
  expect(" -o " + painting.string(), "is an input");
  expect(" -o " + (dir / "o.yaml").string() + " --report " + view.string(), "is an input");
  expect(" -o " + dir.string(), "it exists and is not a regular file");
  expect(" -o " + (dir / "none" / "o.yaml").string(), "no such folder");
  // The view's G-buffer beside it is read too.
  expect(" -o " + (dir / "gbuffer_normal.png").string(), "is an input");
}

// Linux file names are bytes: names that are not UTF-8 work (they were an internal compiler error,
// the output's name reaching the compiler's JSON), and the report shows them as UTF-8 text.
TEST_F(FitRender, FileNamesThatAreNotUtf8Work) {
  paint(kToon, "30,20", "a");
  const fs::path views = dir / "v\xff", painting = dir / "p\xfe.png", style = dir / "s\xff.yaml", report = dir / "r\xc3.md";
  fs::create_directories(views);
  for (const auto& e : fs::directory_iterator(dir / "a")) fs::copy_file(e.path(), views / e.path().filename());
  fs::copy_file(dir / "a.png", painting);
  const Result r = fit(" --sample " + (views / "view.json").string() + "=" + painting.string() + " -o " + style.string() +
                       " --report " + report.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(read(style).find("behavior: \"diffuse(key)\""), std::string::npos);
  const std::string text = read(report);
  EXPECT_NE(text.find("v\xef\xbf\xbd/view.json` | `"), std::string::npos) << text;
  EXPECT_NE(text.find("p\xef\xbf\xbd.png`"), std::string::npos) << text;
  EXPECT_NE(text.find("s\xef\xbf\xbd.yaml`"), std::string::npos) << text;
  for (const char* bad : {"\xff", "\xfe", "\xc3."}) EXPECT_EQ(text.find(bad), std::string::npos) << text;
}

}  // namespace

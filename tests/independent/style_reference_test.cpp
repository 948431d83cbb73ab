// stylrun's images against the style evaluated from its file alone (style_reference.h), on the
// G-buffer stylrun drew (its --debug-views: the normal and the view-space position) and the
// camera it used (view.json): so the check is independent of the compiler from the style file to
// the pixel, and only the rasterization is shared. Every style of the corpus the reference
// covers, on the knot and on suzanne.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gbuffer_reference.h"
#include "harness.h"
#include "style_reference.h"

namespace {
namespace fs = std::filesystem;
using namespace independent;

struct Agreement {
  size_t covered = 0, within = 0;
  double worst = 0;
  int worst_x = 0, worst_y = 0;
};

// stylrun's image of `style` on `mesh` against the reference at every covered pixel.
Agreement compare(const fs::path& style, const std::string& mesh, const fs::path& dir, std::string& skipped) {
  Agreement a;
  const std::string failed = run_ok(std::string(STYLRUN_BINARY) + " " + style.string() + " --mesh " + mesh +
                                    " --size 160x160 --debug-views " + (dir / "views").string() + " -o " +
                                    (dir / "out.exr").string());
  EXPECT_EQ(failed, "") << style;
  const nlohmann::json view = nlohmann::json::parse(std::ifstream(dir / "views" / "view.json"));
  std::array<double, 9> rotation;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation[3 * r + c] = view["view_matrix"][r][c];
  auto reference = StyleReference::load(style, rotation, skipped);
  if (!reference) return a;
  GBufferImages g;
  g.normal = read_image(dir / "views" / "gbuffer_normal.exr");
  g.view_position = read_image(dir / "views" / "view_position.exr");
  // Drawn only for a style that reads them (curvature, thickness, noise, tangent LIC): empty otherwise.
  for (auto [image, file] : {std::pair{&g.depth, "gbuffer_depth.exr"}, {&g.back_depth, "gbuffer_back_depth.exr"},
                             {&g.position, "gbuffer_position.exr"}, {&g.tangent, "gbuffer_tangent.exr"}})
    if (fs::exists(dir / "views" / file)) *image = read_image(dir / "views" / file);
  const Image out = read_image(dir / "out.exr");
  EXPECT_TRUE(g.normal.width == out.width && g.view_position.width == out.width && out.width == 160) << style;
  if (g.normal.width != out.width || g.view_position.width != out.width) return a;
  // A style with an extending layer draws beyond the object: every pixel is compared then.
  const bool everywhere = reference->draws_outside();
  // The reference plain and with its map lookups moved by -+1e-4: a pixel is within the
  // tolerance of the range the three span (style_reference.h, set_frame).
  const auto& object = view["object"];
  const Vec3 centre{object["center"][0], object["center"][1], object["center"][2]};
  std::vector<Value> low(static_cast<size_t>(out.width) * out.height), high = low;
  reference->set_tan_half_fov(std::tan(view["fov_y_degrees"].get<double>() * 3.14159265358979323846 / 360));
  for (double bias : {0.0, -1e-4, 1e-4}) {
    reference->set_frame(g, centre, object["radius"], bias);
    size_t i = 0;
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x, ++i) {
        if (!everywhere && !g.covered(x, y)) continue;
        // Beyond the silhouette, every contour pixel as near as the nearest (a flood keeps one).
        for (size_t k = 0; k < reference->nearest_contours(x, y); ++k) {
          const Value v = reference->shade(x, y, k);
          if (bias == 0 && k == 0) low[i] = high[i] = v;
          for (int c = 0; c < 4; ++c) low[i][c] = std::min(low[i][c], v[c]), high[i][c] = std::max(high[i][c], v[c]);
        }
      }
  }
  size_t i = 0;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x, ++i) {
      if (!everywhere && !g.covered(x, y)) continue;
      const float* got = out.at(x, y);
      double e = 0;
      for (int c = 0; c < 4; ++c) e = std::max({e, low[i][c] - got[c], got[c] - high[i][c]});
      ++a.covered;
      a.within += e <= 2.0 / 255;
      if (e > a.worst) a = {a.covered, a.within, e, x, y};
    }
  return a;
}

TEST(StyleReference, ParsesTheGrammarOfTheDocs) {
  std::string error;
  auto e = parse_behavior("map(silhouette, rim) * map(diffuse(key), unlit) * 0.5", error);
  ASSERT_TRUE(e) << error;
  EXPECT_EQ(e->name, "multiply");
  ASSERT_EQ(e->args.size(), 3u);
  EXPECT_EQ(e->args[0].name, "map");
  EXPECT_EQ(e->args[0].args[0].name, "silhouette");
  EXPECT_EQ(e->args[1].args[0].args[0].name, "key");
  EXPECT_DOUBLE_EQ(e->args[2].number, 0.5);
  EXPECT_FALSE(parse_behavior("screen(a, ", error));
  EXPECT_FALSE(parse_behavior("a b", error));
}

// The share of pixels within 2/255 a style must reach: 99.9 %, but for sculpt. Beyond the
// silhouette the comparison brackets every contour pixel as near as the nearest (a flood keeps
// one of them; a glow pixel takes its colour): glow is within on every pixel (measured at
// 160x160 on the knot and suzanne; 99.77 % and 99.86 % when only the exact transform's choice
// was read). The centre line, the medial axis, moves with every such choice inside the object,
// which no bracket of one pixel's reads captures: a pixel elsewhere, at this size parts 10 to 20
// pixels wide, moves sculpt by a tenth around it (89.6 %, 93.8 %; at 1920x1080 the mean
// difference after the style's map is 0.08/255, docs/accuracy-vs-time.md).
double bar(const fs::path& style) {
  if (style.filename() == "sculptural-light.yaml") return 0.85;
  return 0.999;
}

// The corpus, each style the reference covers: 99.9 % of the covered pixels within 2/255 of the
// reference's range (measured: 34 styles on each mesh, all within but one pixel of one
// generated style, 6.1/255). The margin is for what the +-1e-4 range does not bracket: a
// parameter carried through two steep maps (that style: a 1000-texel ramp into a constant map).
// At least 30 styles must be covered on each mesh, so a reference that stops covering styles fails.
void check_corpus_on(const std::string& mesh) {
  const fs::path dir = fs::temp_directory_path() / ("style-reference-" + std::to_string(getpid()));
  fs::create_directories(dir);
  int checked = 0, not_covered = 0;
  for (const fs::path& style : style_corpus()) {
    std::string skipped;
    const Agreement a = compare(style, mesh, dir, skipped);
    if (!skipped.empty()) {
      std::cout << style.filename().string() << ": not covered: " << skipped << "\n";
      ++not_covered;
      continue;
    }
    ++checked;
    const double fraction = a.covered ? static_cast<double>(a.within) / a.covered : 0;
    std::cout << style.filename().string() << " on " << fs::path(mesh).filename().string() << ": " << 100 * fraction
              << " % of " << a.covered << " pixels within 2/255, worst " << a.worst * 255 << "/255 at (" << a.worst_x
              << ", " << a.worst_y << ")\n";
    EXPECT_GT(a.covered, 1000u) << style;
    EXPECT_GE(fraction, bar(style)) << style << " on " << mesh << ": worst " << a.worst * 255 << "/255 at (" << a.worst_x
                                    << ", " << a.worst_y << ")";
  }
  std::cout << checked << " styles checked on " << mesh << ", " << not_covered << " not covered yet\n";
  EXPECT_GE(checked, 30);
  fs::remove_all(dir);
}

TEST(StyleReference, StylrunAgreesWithTheStyleEvaluatedFromItsFile) { check_corpus_on("builtin:knot"); }

// The same on a real mesh, read from ../shared beside the checkout: skipped (and said) without it.
TEST(StyleReference, StylrunAgreesWithTheStyleEvaluatedFromItsFileOnSuzanne) {
  const fs::path suzanne = fs::path(STYLC_SOURCE_DIR) / ".." / "shared" / "meshes" / "suzanne.gltf";
  if (!fs::exists(suzanne)) GTEST_SKIP() << "the shared meshes are not beside the checkout: no " << suzanne;
  check_corpus_on(suzanne.string());
}

}  // namespace

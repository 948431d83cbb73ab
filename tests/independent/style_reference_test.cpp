// stylrun's images against the style evaluated from its file alone (style_reference.h), on the
// G-buffer stylrun drew (its --debug-views: the normal and the view-space position) and the
// camera it used (view.json): so the check is independent of the compiler from the style file to
// the pixel, and only the rasterization is shared. Every style of the corpus the reference
// covers, on the knot and on suzanne.
#include <gtest/gtest.h>
#include <unistd.h>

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
  g.position = read_image(dir / "views" / "view_position.exr");
  // Drawn only for a style that reads them (curvature, thickness): empty otherwise.
  if (fs::exists(dir / "views" / "gbuffer_depth.exr")) g.depth = read_image(dir / "views" / "gbuffer_depth.exr");
  if (fs::exists(dir / "views" / "gbuffer_back_depth.exr")) g.back_depth = read_image(dir / "views" / "gbuffer_back_depth.exr");
  const Image out = read_image(dir / "out.exr");
  EXPECT_TRUE(g.normal.width == out.width && g.position.width == out.width && out.width == 160) << style;
  if (g.normal.width != out.width || g.position.width != out.width) return a;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const float* n = g.normal.at(x, y);
      if (!(n[3] > 0.5f)) continue;
      const float* p = g.position.at(x, y);
      Surface s{{n[0], n[1], n[2]}, {p[0], p[1], p[2]}};
      if (g.depth.width == out.width) {
        s.depth = g.depth.at(x, y)[0];
        s.kappa = mean_curvature(g, x, y, reference->curvature_width());
      }
      if (g.back_depth.width == out.width) s.back_depth = g.back_depth.at(x, y)[0];
      const Value want = reference->shade(s);
      const float* got = out.at(x, y);
      double e = 0;
      for (int c = 0; c < 4; ++c) e = std::max(e, std::abs(static_cast<double>(got[c]) - want[c]));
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

// The corpus, each style the reference covers: 99.9 % of the covered pixels within 2/255
// (measured: 24 styles on two meshes, all within but one pixel in each of one generated style's
// images, 2.18/255 at worst). The margin is for a constant map's nearest texel, where the float
// and the double input may fall on either side of a texel boundary.
TEST(StyleReference, StylrunAgreesWithTheStyleEvaluatedFromItsFile) {
  const fs::path dir = fs::temp_directory_path() / ("style-reference-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::vector<std::string> meshes = {"builtin:knot"};
  const fs::path suzanne = fs::path(STYLC_SOURCE_DIR) / ".." / "shared" / "meshes" / "suzanne.gltf";
  if (fs::exists(suzanne)) meshes.push_back(suzanne.string());
  int checked = 0, not_covered = 0;
  for (const fs::path& style : style_corpus()) {
    for (const std::string& mesh : meshes) {
      std::string skipped;
      const Agreement a = compare(style, mesh, dir, skipped);
      if (!skipped.empty()) {
        ++not_covered;
        break;
      }
      ++checked;
      const double fraction = a.covered ? static_cast<double>(a.within) / a.covered : 0;
      std::cout << style.filename().string() << " on " << fs::path(mesh).filename().string() << ": " << 100 * fraction
                << " % of " << a.covered << " pixels within 2/255, worst " << a.worst * 255 << "/255 at (" << a.worst_x
                << ", " << a.worst_y << ")\n";
      EXPECT_GT(a.covered, 1000u) << style;
      EXPECT_GE(fraction, 0.999) << style << " on " << mesh << ": worst " << a.worst * 255 << "/255 at (" << a.worst_x
                                 << ", " << a.worst_y << ")";
    }
  }
  std::cout << checked << " style and mesh pairs checked, " << not_covered << " styles not covered yet\n";
  EXPECT_GE(checked, 10);
  fs::remove_all(dir);
}

}  // namespace

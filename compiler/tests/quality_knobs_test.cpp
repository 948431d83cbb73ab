// The quality knobs of the compiler: each selects what it says in the generated code, the command
// line's --quality settings go through the file's own rules, and the rational curvature mapping
// meets the bound its snippet states.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "emit/template_library.h"
#include "resolve/resolver.h"
#include "test_util.h"

namespace stylc::test {
namespace {

const char* kCurvatureStyle =
    "stylc: 1\nmaps:\n  bands: { stops: [[0, 0.2], [0.5, 0.8]], interpolation: constant }\n"
    "layers: [ { behavior: \"map(curvature, bands)\" } ]\n";

CompileResult compile_with(const std::string& yaml, std::vector<std::string> settings) {
  CompileOptions o;
  o.style_path = "knobs.yaml";
  o.style_text = yaml;
  o.quality.settings = std::move(settings);
  return compile(o);
}

// The [5/4] Pade form as the snippet writes it, in double.
double rational_map(double y) {
  const double x = std::clamp(y, -3.5, 3.5), x2 = x * x;
  const double t = x * (945 + x2 * (105 + x2)) / (945 + x2 * (420 + 15 * x2));
  return 0.5 + 0.5 * std::clamp(t, -1.0, 1.0);
}

}  // namespace

TEST(QualityKnobs, CurvatureStencilAndWidthSelectTheirSnippet) {
  CompileResult cross = compile_with(kCurvatureStyle, {});
  CompileResult box = compile_with(kCurvatureStyle, {"curvature_stencil=box", "curvature_width=2"});
  ASSERT_TRUE(cross.ok && box.ok) << box.diagnostics_text;
  EXPECT_NE(cross.glsl.find("The 5-tap cross"), std::string::npos);
  EXPECT_NE(cross.glsl.find("STYLC_CURVATURE_WIDTH = 1;"), std::string::npos);
  EXPECT_NE(box.glsl.find("The 3x3 box"), std::string::npos);
  EXPECT_NE(box.glsl.find("STYLC_CURVATURE_WIDTH = 2;"), std::string::npos);
  EXPECT_EQ(box.glsl.find("The 5-tap cross"), std::string::npos);
  // The box reads the four corners too.
  EXPECT_NE(box.glsl.find("ivec2(-w, w)"), std::string::npos);
  EXPECT_EQ(cross.glsl.find("ivec2(-w, w)"), std::string::npos);
}

TEST(QualityKnobs, CurvatureMappingSelectsItsSnippet) {
  CompileResult exact = compile_with(kCurvatureStyle, {});
  CompileResult rational = compile_with(kCurvatureStyle, {"curvature_mapping=rational"});
  ASSERT_TRUE(exact.ok && rational.ok) << rational.diagnostics_text;
  EXPECT_NE(exact.glsl.find("exp(clamp(-2.0 * y"), std::string::npos);
  EXPECT_EQ(rational.glsl.find("exp("), std::string::npos) << "the rational form needs no exp";
}

TEST(QualityKnobs, RationalCurvatureMappingMeetsItsStatedBound) {
  TemplateLibrary lib;
  const std::string text(lib.file("lib/curvature_map_rational.glsl"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("max abs error ([0-9.e+-]+)")));
  const double stated = std::stod(m[1]);
  double worst = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const double y = i / 10000.0;  // [-20, 20]
    worst = std::max(worst, std::abs(rational_map(y) - 0.5 * (1 + std::tanh(y))));
  }
  EXPECT_LE(worst, stated);
  EXPECT_GT(worst, 0.9 * stated) << "the stated bound is not tight";
  EXPECT_LT(stated, 1.0 / 255) << "within the accuracy bar";
  // Saturated curvature stays within the bound and monotone.
  EXPECT_NEAR(rational_map(1e30), 1.0, stated);
  EXPECT_NEAR(rational_map(-1e30), 0.0, stated);
  for (int i = -4000; i < 4000; ++i) EXPECT_LE(rational_map(i / 1000.0), rational_map((i + 1) / 1000.0)) << i;
}

TEST(QualityKnobs, MapFilterOverridesTheBakersChoice) {
  const std::string yaml =
      "stylc: 1\nmaps:\n  bands: { stops: [[0, 0.2], [0.5, 0.8]], interpolation: constant }\n"
      "  ramp: { stops: [[0, 0], [1, 1]], interpolation: smooth }\n"
      "layers:\n  - { behavior: \"map(silhouette, bands)\" }\n  - { behavior: \"map(silhouette, ramp)\", blend: multiply }\n";
  auto filters = [&](std::vector<std::string> settings) {
    CompileResult c = compile_with(yaml, std::move(settings));
    EXPECT_TRUE(c.ok) << c.diagnostics_text;
    std::string out;
    for (const AtlasRow& r : c.atlas->rows) out += r.filter == MapFilter::Nearest ? 'n' : 'l';
    return out;
  };
  EXPECT_EQ(filters({}), "nl");
  EXPECT_EQ(filters({"map_filter=nearest"}), "nn");
  EXPECT_EQ(filters({"map_filter=linear"}), "ll");
}

TEST(QualityKnobs, CommandLineSettingsFollowTheFilesRules) {
  Quality q;
  std::string error;
  EXPECT_TRUE(apply_quality_setting("acos=approx", q, error)) << error;
  EXPECT_TRUE(apply_quality_setting("acos_degree=5", q, error)) << error;
  EXPECT_EQ(q.acos, Quality::Acos::Approx);
  EXPECT_EQ(q.acos_degree, 5);
  EXPECT_FALSE(apply_quality_setting("acos_degree=8", q, error));
  EXPECT_NE(error.find("[1, 7]"), std::string::npos) << error;
  EXPECT_EQ(q.acos_degree, 5) << "a rejected setting changes nothing";
  EXPECT_FALSE(apply_quality_setting("curvature_stencl=box", q, error));
  EXPECT_NE(error.find("did you mean 'curvature_stencil'?"), std::string::npos) << error;
  EXPECT_FALSE(apply_quality_setting("noise_subpixel", q, error));
  EXPECT_NE(error.find("KEY=VALUE"), std::string::npos) << error;
  // A later setting wins, and a file's value is overridden.
  CompileResult c = compile_with("stylc: 1\nquality: { map_resolution: 64 }\nmaps: { r: { stops: [[0, 0.2], [1, 1]] } }\n"
                                 "layers: [ { behavior: \"map(silhouette, r)\" } ]\n",
                                 {"map_resolution=32", "map_resolution=128"});
  ASSERT_TRUE(c.ok && c.atlas) << c.diagnostics_text;
  EXPECT_EQ(c.atlas->rows.front().resolution, 128);
}

TEST(QualityKnobs, LicFieldTakesFullOrHalfAndNamesTheChoicesOtherwise) {
  Quality q;
  std::string error;
  EXPECT_TRUE(apply_quality_setting("lic_field=half", q, error)) << error;
  EXPECT_EQ(q.lic_field, Quality::LicField::Half);
  EXPECT_FALSE(apply_quality_setting("lic_field=quarter", q, error));
  EXPECT_NE(error.find("expected full or half"), std::string::npos) << error;
  EXPECT_EQ(q.lic_field, Quality::LicField::Half) << "a rejected setting changes nothing";
  CompileResult c = compile_with("stylc: 1\nquality:\n  lic_field: quarter\nlayers: [ { behavior: diffuse } ]\n", {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.diagnostics_text.find(":3:14: error:"), std::string::npos) << c.diagnostics_text;
}

TEST(QualityKnobs, LicResolutionTakesFullOrHalf) {
  Quality q;
  std::string error;
  EXPECT_TRUE(apply_quality_setting("lic_resolution=half", q, error)) << error;
  EXPECT_EQ(q.lic_resolution, Quality::LicResolution::Half);
  EXPECT_FALSE(apply_quality_setting("lic_resolution=quarter", q, error));
  EXPECT_NE(error.find("expected full or half"), std::string::npos) << error;
  CompileResult c = compile_with("stylc: 1\nquality:\n  lic_resolution: 2\nlayers: [ { behavior: diffuse } ]\n", {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.diagnostics_text.find(":3:19: error:"), std::string::npos) << c.diagnostics_text;
}


// issue #31: the surface scale changes no generated code, only the manifest's "surface_scale"
// (the engine smooths the mesh's normals), and it is checked like every knob.
TEST(QualityKnobs, SurfaceScaleIsInTheManifestAloneAndInItsRange) {
  const std::string style =
      "stylc: 1\nlights: { key: { azimuth: 35, elevation: 40 } }\nlayers: [ { behavior: \"diffuse * silhouette\" } ]\n";
  CompileResult own = compile_with(style, {}), smooth = compile_with(style, {"surface_scale=0.05"});
  ASSERT_TRUE(own.ok && smooth.ok) << smooth.diagnostics_text;
  EXPECT_EQ(own.glsl, smooth.glsl);
  EXPECT_EQ(own.manifest.find("surface_scale"), std::string::npos) << "a style without it is as before";
  EXPECT_NE(smooth.manifest.find("\"surface_scale\": 0.05"), std::string::npos) << smooth.manifest;
  EXPECT_NE(smooth.ir_text.find("quality surface_scale=0.05"), std::string::npos) << smooth.ir_text;
  Quality q;
  std::string error;
  EXPECT_FALSE(apply_quality_setting("surface_scale=1.5", q, error));
  EXPECT_NE(error.find("quality.surface_scale must be in [0, 1], got 1.5"), std::string::npos) << error;
  CompileResult bad =
      compile_with("stylc: 1\nquality:\n  surface_scale: -0.1\nlayers: [ { behavior: silhouette } ]\n", {});
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.diagnostics_text.find(":3:18: error: quality.surface_scale must be in [0, 1]"), std::string::npos)
      << bad.diagnostics_text;
}

}  // namespace stylc::test

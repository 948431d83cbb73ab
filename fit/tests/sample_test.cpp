// view.json parsing and the checks on samples: located, specific diagnostics.
#include <gtest/gtest.h>

#include "stylfit/sample.h"

namespace stylfit {
namespace {

const char* kView = R"({
  "view_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,-5],[0,0,0,1]],
  "eye": [0, 0, 5], "target": [0, 0, 0], "fov_y_degrees": 30,
  "view_uniform": [0.268, 0.268, 0, 0],
  "object": {"center": [0, 0, 0], "radius": 1},
  "lights": {"key": {"view_direction": [0.5, 0.5, 0.7], "intensity": 1}}
})";

std::string error_of(const std::string& text) {
  try {
    parse_view_json(text, "v.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Sample, ParsesAView) {
  const SampleView v = parse_view_json(kView, "v.json");
  ASSERT_EQ(v.lights.size(), 1u);
  EXPECT_EQ(v.lights[0].name, "key");
  EXPECT_NEAR(glm::length(v.lights[0].view_direction), 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(v.view[3][2], -5.0f);  // row-major in the file
  EXPECT_NEAR(v.aspect(), 1.0f, 1e-6f);
}

TEST(Sample, MalformedJsonIsLocated) {
  const std::string e = error_of("{\n  \"eye\": [0, 0,, 5]\n}");
  EXPECT_EQ(e.rfind("v.json:2:", 0), 0u) << e;
  EXPECT_NE(e.find("error: malformed JSON"), std::string::npos) << e;
}

TEST(Sample, MissingAndWrongFieldsAreNamed) {
  EXPECT_NE(error_of("{}").find("missing field 'view_matrix'"), std::string::npos);
  std::string t = kView;
  t.replace(t.find("\"fov_y_degrees\": 30"), 19, "\"fov_y_degrees\": \"x\"");
  EXPECT_NE(error_of(t).find("'fov_y_degrees' must be a number"), std::string::npos) << error_of(t);
  EXPECT_NE(error_of("[1, 2]").find("must be a JSON object"), std::string::npos);
}

TEST(Sample, LightNamesMustBeIdentifiers) {
  // The name goes into the generated YAML: anything else could inject keys.
  std::string t = kView;
  t.replace(t.find("\"key\""), 5, "\"k: {x\"");
  const std::string e = error_of(t);
  EXPECT_NE(e.find("is not an identifier"), std::string::npos) << e;
  EXPECT_TRUE(is_identifier("rim_light-2"));
  EXPECT_FALSE(is_identifier("2key"));
  EXPECT_FALSE(is_identifier("a\"b"));
  EXPECT_FALSE(is_identifier(std::string(65, 'a')));
}

TEST(Sample, LightsMustAgreeAcrossSamples) {
  Sample a, b;
  a.view = parse_view_json(kView, "a.json");
  std::string t = kView;
  t.replace(t.find("\"key\""), 5, "\"fill\"");
  b.view = parse_view_json(t, "b.json");
  try {
    check_samples({a, b});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("b.json: error: its lights are {fill} but a.json has {key}", 0), 0u) << e.what();
  }
  EXPECT_THROW(check_samples({}), InputError);
  EXPECT_THROW(check_samples(std::vector<Sample>(kMaxSamples + 1, a)), InputError);
}

}  // namespace
}  // namespace stylfit

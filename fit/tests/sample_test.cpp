// view.json parsing and the checks on samples: located, specific diagnostics.
#include <gtest/gtest.h>

#include "stylfit/sample.h"
#include "stylrun/camera.h"
#include "stylrun/view_json.h"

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

namespace stylfit {
namespace {

// stylfit reads the view.json that stylrun writes (stylrun/view_json.h): the same numbers back.
TEST(Sample, ReadsWhatStylrunWrites) {
  stylrun::BoundingSphere bounds{{0.1f, 0.2f, 0.3f}, 1.5f};
  stylrun::OrbitParams orbit;
  orbit.azimuth_deg = 40;
  orbit.elevation_deg = 25;
  stylrun::FrameUniforms frame;
  frame.camera = stylrun::orbit_camera(orbit, bounds, 1.25f);
  frame.view = frame.camera.view_uniform();
  frame.object = {0.1f, 0.2f, 0.3f, 1 / 1.5f};
  frame.lights["key"] = {glm::normalize(glm::vec3(0.3f, 0.6f, 0.7f)), 0.8f};
  frame.lights["rim-2"] = {glm::normalize(glm::vec3(-0.5f, 0.1f, -0.8f)), 1.0f};
  const SampleView want = view_from_frame(frame);
  const SampleView got = parse_view_json(stylrun::view_json_text(frame), "view.json");
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got.view[c][r], want.view[c][r], 1e-6f);
  EXPECT_NEAR(glm::length(got.eye - want.eye), 0.0f, 1e-5f);
  EXPECT_NEAR(got.fov_y_deg, want.fov_y_deg, 1e-5f);
  EXPECT_NEAR(got.aspect(), 1.25f, 1e-5f);
  EXPECT_NEAR(got.object_radius, 1.5f, 1e-5f);
  ASSERT_EQ(got.lights.size(), 2u);
  EXPECT_EQ(got.lights[0].name, "key");
  EXPECT_EQ(got.lights[1].name, "rim-2");
  EXPECT_NEAR(got.lights[0].intensity, 0.8f, 1e-6f);
  EXPECT_NEAR(glm::length(got.lights[1].view_direction - want.lights[1].view_direction), 0.0f, 1e-6f);
  // And the camera drawn again from it is the one that drew the frame.
  const stylrun::ViewSettings s = view_settings(got, bounds);
  const stylrun::Camera again = stylrun::orbit_camera(s.orbit, bounds, 1.25f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(again.view[c][r], frame.camera.view[c][r], 1e-5f);
}

}  // namespace
}  // namespace stylfit

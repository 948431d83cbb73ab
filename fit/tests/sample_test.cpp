// view.json parsing and the checks on samples: located, specific diagnostics.
#include <gtest/gtest.h>

#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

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

// stylfit reads the view.json that stylrun writes (stylrun/view_json.h): the same numbers back,
// also looking straight down or up (where eye - target alone loses the azimuth).
TEST(Sample, ReadsWhatStylrunWrites) {
  stylrun::BoundingSphere bounds{{0.1f, 0.2f, 0.3f}, 1.5f};
  for (const auto& [azimuth, elevation] : std::vector<std::pair<float, float>>{{40, 25}, {40, 90}, {-130, -90}, {200, 89.9f}}) {
    SCOPED_TRACE(std::to_string(azimuth) + "," + std::to_string(elevation));
    stylrun::OrbitParams orbit;
    orbit.azimuth_deg = azimuth;
    orbit.elevation_deg = elevation;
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
}

// A view stylrun wrote, as JSON to alter.
nlohmann::json stylrun_view() {
  stylrun::BoundingSphere bounds{{0.1f, 0.2f, 0.3f}, 1.5f};
  stylrun::OrbitParams orbit;
  orbit.azimuth_deg = 30;
  orbit.elevation_deg = 20;
  stylrun::FrameUniforms frame;
  frame.camera = stylrun::orbit_camera(orbit, bounds, 1.0f);
  frame.view = frame.camera.view_uniform();
  frame.object = {0.1f, 0.2f, 0.3f, 1 / 1.5f};
  frame.lights["key"] = {glm::normalize(glm::vec3(0.3f, 0.6f, 0.7f)), 1.0f};
  return nlohmann::json::parse(stylrun::view_json_text(frame));
}

// The rows of `view_matrix` (row-major in the file) as a glm matrix, and back.
glm::dmat4 matrix_of(const nlohmann::json& rows) {
  glm::dmat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c].get<double>();
  return m;
}
nlohmann::json rows_of(const glm::dmat4& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

// A view_matrix that disagrees with eye and target would turn the lights into world space wrongly
// (the fitted style's light pointed elsewhere): refused, naming the fields.
TEST(Sample, ViewMatrixMustAgreeWithEyeAndTarget) {
  const nlohmann::json view = stylrun_view();
  EXPECT_EQ(error_of(view.dump()), "");
  const glm::dmat4 m = matrix_of(view["view_matrix"]);
  const glm::dvec3 eye(view["eye"][0].get<double>(), view["eye"][1].get<double>(), view["eye"][2].get<double>());
  auto with = [&](const glm::dmat4& altered) {
    nlohmann::json v = view;
    v["view_matrix"] = rows_of(altered);
    return error_of(v.dump());
  };
  // Turned 10 degrees about the world's up through the eye: another direction, the eye still at the origin.
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(10.0), glm::dvec3(0, 1, 0));
  const glm::dmat4 turned = m * glm::translate(glm::dmat4(1.0), eye) * turn * glm::translate(glm::dmat4(1.0), -eye);
  EXPECT_EQ(with(turned).rfind("v.json: error: 'view_matrix' looks along another direction than from 'eye' to 'target': 9.39", 0), 0u)
      << with(turned);
  const glm::dmat4 rolled = glm::rotate(glm::dmat4(1.0), glm::radians(5.0), glm::dvec3(0, 0, 1)) * m;
  EXPECT_NE(with(rolled).find("'view_matrix' is rolled about the view direction"), std::string::npos) << with(rolled);
  const glm::dmat4 upside_down = glm::rotate(glm::dmat4(1.0), glm::radians(180.0), glm::dvec3(0, 0, 1)) * m;
  EXPECT_NE(with(upside_down).find("'view_matrix' is rolled"), std::string::npos) << with(upside_down);
  EXPECT_NE(with(glm::scale(glm::dmat4(1.0), glm::dvec3(2.0)) * m).find("'view_matrix' rows 0 to 2 are not orthonormal"),
            std::string::npos);
  EXPECT_NE(with(glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1)) * m).find("'view_matrix' mirrors"), std::string::npos);
  const std::string moved = with(glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, 0, 0)) * m);
  EXPECT_NE(moved.find("'view_matrix' puts 'eye' 0.09"), std::string::npos) << moved;
  glm::dmat4 projective = m;
  projective[0][3] = 0.5;
  EXPECT_NE(with(projective).find("'view_matrix[3]' must be [0, 0, 0, 1]"), std::string::npos) << with(projective);
  // Within the tolerance (1e-4): accepted.
  EXPECT_EQ(with(glm::translate(glm::dmat4(1.0), glm::dvec3(1e-6, 0, 0)) * m), "");
}

// Values that overflow float or the orbit camera (they made "a style stylfit wrote does not compile
// ... -nan"): refused with the field's JSON path and its range.
TEST(Sample, ValuesOutOfRangeAreNamedByTheirPath) {
  const nlohmann::json view = stylrun_view();
  auto with = [&](const std::function<void(nlohmann::json&)>& alter) {
    nlohmann::json v = view;
    alter(v);
    return error_of(v.dump());
  };
  const auto huge = [](nlohmann::json& at) { at = 1e308; };
  EXPECT_EQ(with([&](auto& v) { huge(v["eye"][0]); }), "v.json: error: 'eye[0]' is 1e+308, outside [-1e+12, 1e+12]");
  EXPECT_EQ(with([&](auto& v) { huge(v["target"][2]); }), "v.json: error: 'target[2]' is 1e+308, outside [-1e+12, 1e+12]");
  EXPECT_EQ(with([&](auto& v) { huge(v["view_matrix"][0][0]); }), "v.json: error: 'view_matrix[0][0]' is 1e+308, outside [-1e+13, 1e+13]");
  EXPECT_EQ(with([&](auto& v) { huge(v["lights"]["key"]["view_direction"][0]); }),
            "v.json: error: 'lights.key.view_direction[0]' is 1e+308, outside [-1e+06, 1e+06]");
  EXPECT_EQ(with([&](auto& v) { huge(v["lights"]["key"]["intensity"]); }), "v.json: error: 'lights.key.intensity' is 1e+308, outside [0, 1e+06]");
  EXPECT_EQ(with([&](auto& v) { huge(v["object"]["radius"]); }), "v.json: error: 'object.radius' is 1e+308, outside [1e-09, 1e+12]");
  EXPECT_EQ(with([&](auto& v) { v["object"]["radius"] = 1e-12; }), "v.json: error: 'object.radius' is 1e-12, outside [1e-09, 1e+12]");
  EXPECT_EQ(with([&](auto& v) { huge(v["object"]["center"][1]); }), "v.json: error: 'object.center[1]' is 1e+308, outside [-1e+12, 1e+12]");
  EXPECT_EQ(with([&](auto& v) { v["fov_y_degrees"] = 180; }), "v.json: error: 'fov_y_degrees' is 180, outside [0.01, 179]");
  EXPECT_EQ(with([&](auto& v) { huge(v["view_uniform"][0]); }), "v.json: error: 'view_uniform[0]' is 1e+308, outside [-1e+12, 1e+12]");
  EXPECT_NE(with([&](auto& v) { v["view_uniform"][0] = 1e9; }).find("'view_uniform[0]' is 1e+09: the aspect ratio"), std::string::npos);
  EXPECT_NE(with([&](auto& v) { v["view_uniform"][1] = 1.0; }).find("'view_uniform[1]' is 1 but 'fov_y_degrees' 30"), std::string::npos);
  // Far from the target and the origin, both within range: the camera would be 2e12 away.
  EXPECT_NE(with([&](auto& v) { v["eye"] = {1e12, 0, 0}; v["target"] = {-1e12, 0, 0}; }).find("'eye' is 2e+12 from 'target'"),
            std::string::npos);
  // JSON has no infinity; a number too large for a double stands for one (nlohmann throws out_of_range).
  nlohmann::json v = view;
  v["eye"][1] = 12345.5;
  std::string text = v.dump(1);
  text.replace(text.find("12345.5"), 7, "1e999");
  const std::string e = error_of(text);
  EXPECT_EQ(e.rfind("v.json:", 0), 0u) << e;
  EXPECT_NE(e.find(": error: the number 1e999 is too large for a double"), std::string::npos) << e;
  const size_t line = std::count(text.begin(), text.begin() + text.find("1e999"), '\n') + 1;
  EXPECT_EQ(e.rfind("v.json:" + std::to_string(line) + ":", 0), 0u) << e;
}

}  // namespace
}  // namespace stylfit

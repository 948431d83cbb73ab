#include "stylrun/view_json.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace stylrun {
namespace {

nlohmann::json matrix_json(const glm::mat4& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});  // row-major
  return rows;
}

}  // namespace

std::string view_json_text(const FrameUniforms& frame) {
  nlohmann::json view{{"view_matrix", matrix_json(frame.camera.view)},
                      {"projection_matrix", matrix_json(frame.camera.projection)},
                      {"matrix_layout", "row-major; the projection flips Y (row 0 is the top)"},
                      {"eye", {frame.camera.eye.x, frame.camera.eye.y, frame.camera.eye.z}},
                      {"target", {frame.camera.target.x, frame.camera.target.y, frame.camera.target.z}},
                      {"fov_y_degrees", glm::degrees(frame.camera.fov_y)},
                      {"view_uniform", {frame.view.x, frame.view.y, frame.view.z, frame.view.w}},
                      // The mesh's bounding sphere, as the "object" uniform gives it to object-space noise.
                      {"object", {{"center", {frame.object.x, frame.object.y, frame.object.z}}, {"radius", 1.0f / frame.object.w}}}};
  for (const auto& [name, v] : frame.lights) view["lights"][name] = {{"view_direction", {v.x, v.y, v.z}}, {"intensity", v.w}};
  return view.dump(2) + "\n";
}

}  // namespace stylrun

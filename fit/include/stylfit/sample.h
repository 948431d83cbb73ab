#pragma once
// A sample of stylfit: a view (the view.json that `stylrun --debug-views` or `--export-view`
// writes: camera, view-space lights, the object's bounding sphere) and a painting of it, whose
// alpha is the painted mask.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "stylrun/float_image.h"
#include "stylrun/mesh.h"
#include "stylrun/style_renderer.h"

namespace stylfit {

// An input error, already located ("file: error: ..." or "file:line:col: error: ..."): exit 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SampleLight {
  std::string name;
  glm::vec3 view_direction{0, 0, 1};  // toward the light, view space
  float intensity = 1;
};

struct SampleView {
  std::string file;     // where it was read from, for messages ("" when built in memory)
  glm::mat4 view{1.0f};  // world -> view
  glm::vec3 eye{0.0f}, target{0.0f};
  float fov_y_deg = 30;
  glm::vec4 view_uniform{0.0f};  // (tan(fov/2) * aspect, tan(fov/2), 0, 0)
  glm::vec3 object_center{0.0f};
  float object_radius = 1;
  std::vector<SampleLight> lights;  // sorted by name
  float aspect() const { return view_uniform.y > 0 ? view_uniform.x / view_uniform.y : 0; }
};

struct Sample {
  SampleView view;
  std::string painting_file;
  stylrun::FloatImage painting;  // RGBA, straight alpha; alpha > 0.5 is painted
};

// Limits on what stylfit reads, checked before anything large is allocated.
inline constexpr size_t kMaxSamples = 8;
inline constexpr uint32_t kMaxImageSide = 1024;
inline constexpr size_t kMaxViewJsonBytes = 1 << 20;

// The identifier rule of the style format (docs/style-format.md, "File"): a letter or '_', then
// letters, digits, '_' or '-'; at most 64 characters here, since it is copied into YAML.
bool is_identifier(const std::string& name);

// Parses view.json text; every error names `file` and, for JSON syntax, line:col.
SampleView parse_view_json(const std::string& text, const std::string& file);
SampleView read_view_json(const std::filesystem::path& path);
// The view of a frame stylrun's renderer drew (what write_view_json writes), for callers that
// make samples in memory (bench/fit, tests).
SampleView view_from_frame(const stylrun::FrameUniforms& frame);

// Reads the painting (PNG or EXR; 3 channels: everything painted) and checks it against the view.
Sample load_sample(const std::filesystem::path& view_json, const std::filesystem::path& painting);

// Checks a set of samples: at least one, at most kMaxSamples, the same light names in each.
void check_samples(const std::vector<Sample>& samples);

// The camera of the view as stylrun's orbit camera (looking at the bounding sphere's centre),
// with every light as a world-space override, so that StyleRenderer draws this view again.
// Throws InputError when the view does not look at this mesh's bounding sphere.
stylrun::ViewSettings view_settings(const SampleView& view, const stylrun::BoundingSphere& bounds);

// A view-space direction of `view` in world space.
glm::vec3 world_direction(const SampleView& view, const glm::vec3& view_direction);

}  // namespace stylfit

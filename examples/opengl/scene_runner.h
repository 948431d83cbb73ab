#pragma once
// A stylrun scene (docs/scenes.md) drawn by the OpenGL client as an engine would draw a frame of
// several materials: each style's manifest run over the whole exported mesh (so its G-buffer,
// contours and shadow casters are the frame's), then every pixel taken from the style of the
// object nearest there, found by an object pass of its own (gl_PrimitiveID against the object
// ranges of scene.json). Each style reads its own view (its objects' sphere as `object`); its
// shadow maps are fitted to the scene's sphere, as stylrun fits them.
#include <filesystem>
#include <string>
#include <vector>

#include "gltf_mesh.h"

namespace stylgl {

// scene.json from `stylrun --scene ... --debug-views DIR` (its view.json and style_N/view.json
// beside it), the compiled manifest of each of its styles in order, the merged mesh stylrun's
// --export-mesh wrote. Straight RGBA floats, row 0 at the top.
std::vector<float> render_scene(const std::filesystem::path& scene_json, const std::vector<std::string>& manifests,
                                const GlMesh& mesh, int width, int height);

}  // namespace stylgl

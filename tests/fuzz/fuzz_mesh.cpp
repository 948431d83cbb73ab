// libFuzzer target on the mesh loaders: the input bytes are a glTF (JSON, or binary when they
// start with the GLB magic) or, built as stylc_fuzz_obj, a Wavefront OBJ file. Each unit must
// load, or fail with a stylrun::Error; any other exception, a crash, a sanitizer report or
// libFuzzer's time and memory limits are bugs. Buffers may be embedded (data: URIs); a file uri
// is confined to the unit's folder, which holds nothing else.
#include <cstring>

#include "fuzz_file_input.h"
#include "stylrun/error.h"
#include "stylrun/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
#ifdef STYLC_FUZZ_OBJ
  const std::filesystem::path path = stylc::fuzz::write_unit(data, size, "unit.obj");
#else
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::filesystem::path path = stylc::fuzz::write_unit(data, size, binary ? "unit.glb" : "unit.gltf");
#endif
  try {
    const stylrun::Mesh mesh = stylrun::load_mesh(path.string());
    if (mesh.triangle_count() == 0 || mesh.normals.size() != mesh.vertex_count() || mesh.tangents.size() != mesh.vertex_count())
      stylc::fuzz::broken("a loaded mesh", "is not finished (no triangles, or attributes missing)");
  } catch (const stylrun::Error&) {
  } catch (const std::exception& e) {
    stylc::fuzz::broken("an exception that is not stylrun::Error", e.what());
  }
  return 0;
}

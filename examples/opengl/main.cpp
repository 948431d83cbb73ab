// stylgl: a compiled style (stylc --target glsl330, either mode) rendered by OpenGL 3.3 core on
// EGL without a window (Mesa's llvmpipe here), the way an OpenGL engine integrates it
// (docs/integration.md). It draws the mesh and view that stylrun exported, so the two images can
// be compared pixel for pixel (examples/opengl/opengl_client_test.cpp).
//
//   stylgl --manifest STYLE.json --mesh MESH.gltf --view VIEW.json --size WxH -o OUT.png
//   stylgl --scene DIR/scene.json --manifest STYLE0.json --manifest STYLE1.json ... --mesh MESH.gltf ...
//
// MESH.gltf and VIEW.json: `stylrun STYLE.yaml --mesh M --export-mesh MESH.gltf --export-view
// VIEW.json`; a scene's DIR: `stylrun --scene S --debug-views DIR --export-mesh MESH.gltf`, one
// manifest per style of its scene.json, in order (scene_runner.h). Exit status 0, 1 on any
// error (printed), 2 on a usage error.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "egl_context.h"
#include "gltf_mesh.h"
#include "scene_runner.h"
#include "stylc/image_io.h"
#include "style_runner.h"

namespace {

struct Args {
  std::vector<std::string> manifests;
  std::string scene, mesh, view, output;
  int width = 512, height = 512;
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--manifest") a.manifests.push_back(v);
    else if (k == "--scene") a.scene = v;
    else if (k == "--mesh") a.mesh = v;
    else if (k == "--view") a.view = v;
    else if (k == "-o") a.output = v;
    else if (k == "--size") {
      if (std::sscanf(v.c_str(), "%dx%d", &a.width, &a.height) != 2 || a.width < 1 || a.height < 1 || a.width > 8192 ||
          a.height > 8192)
        return false;
    } else {
      return false;
    }
  }
  const bool one = a.scene.empty() && a.manifests.size() == 1 && !a.view.empty();
  const bool scene = !a.scene.empty() && !a.manifests.empty() && a.view.empty();
  return argc % 2 == 1 && (one || scene) && !a.mesh.empty() && !a.output.empty();
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::cerr << "usage: stylgl --manifest STYLE.json --mesh MESH.gltf --view VIEW.json [--size WxH] -o OUT.png\n"
                 "       stylgl --scene SCENE.json --manifest STYLE0.json [--manifest STYLE1.json ...] --mesh MESH.gltf "
                 "[--size WxH] -o OUT.png\n";
    return 2;
  }
  try {
    stylgl::EglContext context;
    stylgl::GlMesh mesh = stylgl::load_mesh(a.mesh);
    std::vector<float> rgba;
    if (!a.scene.empty()) {
      rgba = stylgl::render_scene(a.scene, a.manifests, mesh, a.width, a.height);
    } else {
      stylgl::StyleRunner runner(a.manifests[0], a.width, a.height);
      rgba = runner.render(mesh, stylgl::read_view(a.view));
    }
    stylgl::destroy(mesh);
    std::vector<unsigned char> bytes(rgba.size());
    for (size_t i = 0; i < rgba.size(); ++i)
      bytes[i] = static_cast<unsigned char>(std::lround(std::fmin(std::fmax(rgba[i], 0.0f), 1.0f) * 255.0f));
    std::string error;
    if (!stylc::image::write(a.output, "png", a.width, a.height, 4, stylc::image::Type::U8, bytes.data(), error))
      throw std::runtime_error(a.output + ": " + error);
  } catch (const std::exception& e) {
    std::cerr << "stylgl: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

#pragma once
// `stylrun --serve STYLE.yaml`: the designer's loop (docs/live.md). An HTTP server on 127.0.0.1
// renders the style on the server with Vulkan and sends each frame to a page that orbits the
// camera and drags the lights; a watcher recompiles the style whenever it, or an image it reads,
// changes on disk, and the page shows the new image, or the located diagnostics over the last
// good one.
//
// Routes (GET but for /edit and /fit; a request whose Host is not this server's own address is
// refused, so another site cannot reach it through DNS rebinding, and so is one a browser marks
// as sent by another page (Sec-Fetch-Site); nothing else is served, no file path is ever read
// from a request):
//   /, /live.js, /edit.js  the page (compiled into the binary)
//   /state[?after=V]   JSON {version, ok, compiling, diagnostics, style, width, height, lights,
//                      camera}; with `after`, waits (at most 10 s, 8 at once) until the version
//                      passes V
//   /frame?az=&el=&light.NAME=x,y,z
//                      the current good style rendered from that orbit (degrees) with those
//                      world light directions: width * height * 4 bytes of RGBA8, row 0 at the
//                      top, header X-Stylc-Version
//   /panels, /view?node=N&..., /atlas, /probe?x=&y=&...
//                      what the page shows beside the image: the layers, parametrizations and
//                      maps; one node's debug view; the map atlas; every node's value at a pixel
//                      (one pixel evaluated)
//   /source            JSON {base, layers, maps}: the style file as written, for the page's edits
//   POST /edit         JSON {base, op, path, value | from, to}: one edit written into STYLE.yaml
//                      if it is still the text `base` names (else 409); JSON from this page only
//   POST /fit?base=&az=&...  strokes (RGBA8) fitted by stylfit into a style that replaces STYLE.yaml
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "stylrun/mesh.h"

namespace stylrun {

struct LiveOptions {
  std::string style;                 // STYLE.yaml
  std::string mesh = "builtin:knot";
  MeshOptions mesh_options;
  uint32_t width = 512, height = 512;
  int port = 0;                      // 0: any free port
  std::vector<std::string> quality;  // --quality KEY=VALUE
  std::string device;
  int poll_ms = 5;                   // how often the watcher looks at the files
};

// Serves until the process is stopped (SIGTERM, SIGINT, SIGHUP: it then kills a fit's stylfit and
// removes its folder, and ends by that signal). `ready` is called once with the page's URL after the
// socket is bound and the first compile is done (stylrun prints it as its first line). Throws
// stylrun::Error when the port cannot be bound or the mesh cannot be read; a style with errors
// is served, with its diagnostics, until it is fixed.
void serve_live(const LiveOptions& options, const std::function<void(const std::string& url)>& ready);

}  // namespace stylrun

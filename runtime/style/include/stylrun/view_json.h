#pragma once
// The view.json of a frame: its camera, projection, lights (view space) and object sphere, as a
// client needs them to draw the same image (stylrun --export-view, --debug-views) and as
// stylfit reads a sample's view (docs/fit.md). One writer, so every reader sees one format.
#include <string>

#include "stylrun/style_renderer.h"

namespace stylrun {

std::string view_json_text(const FrameUniforms& frame);

}  // namespace stylrun

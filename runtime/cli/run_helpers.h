#pragma once
// What stylrun's one-style run and its scene run share (main.cpp defines them).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "images.h"
#include "options.h"
#include "staged_files.h"
#include "stylc/compiler.h"
#include "stylrun/style_renderer.h"

namespace stylrun::cli {

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The style compiled in-process to SPIR-V; its diagnostics go to stderr. Throws Failure.
stylc::CompileResult compile_style(const std::string& path, const std::vector<std::string>& quality = {},
                                   bool forward = false);
void write_image(const std::filesystem::path& path, const FloatImage& img);
// OUT.png -> OUT_0003.png (or OUT<suffix>.png)
std::filesystem::path numbered(const std::filesystem::path& out, int i, const char* suffix = nullptr);
// --debug-views into `dir`: the G-buffer (unless !with_gbuffer), the style's node views, view.json.
void write_debug_views(const std::filesystem::path& dir, StyleRenderer& renderer,
                       const stylc::CompileResult* compiled, const FrameUniforms& frame, StagedFiles& staged,
                       bool with_gbuffer);
void write_view_json(const std::filesystem::path& path, const FrameUniforms& frame, StagedFiles& staged);
// Frame i of o.frames: the camera or the lights turned by i / frames of a full turn.
ViewSettings turntable_view(const Options& o, int i);
// Throws Failure when -o, --export-mesh or --export-view names one of `inputs` (the mesh, a
// style, a scene's files): checked before anything is read or written.
void refuse_overwriting_inputs(const Options& o, const std::vector<std::filesystem::path>& inputs);
// The contact sheet of a turntable with -o (none for one frame).
std::optional<ContactSheet> turntable_sheet(const Options& o);

}  // namespace stylrun::cli

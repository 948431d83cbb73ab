#pragma once
// The conformance corpus for Vulkan drivers (docs/conformance.md). An entry is one folder: a
// style's compiled passes (its manifest, SPIR-V and atlas), the G-buffer images they read, the
// uniform block, and the image the CPU reference expects there with its tolerance.
// `stylrun STYLE --write-corpus DIR` records an entry from the frame it drew; `stylrun
// --check-corpus DIR --device D` replays every entry on a device and prints a pass/fail table.
// Replaying recorded G-buffers, not meshes, keeps rasterization out: what is checked is the
// driver's compilation and execution of stylc's fragment shaders.
#include <filesystem>
#include <ostream>
#include <string>

#include "stylc/compiler.h"
#include "stylrun/context.h"
#include "stylrun/style_renderer.h"

namespace stylrun::cli {

// The largest tolerance an entry may have: at 1, any image passes and the entry tests nothing.
constexpr double kMaxCorpusTolerance = 16.0 / 255.0;

// Writes the entry into `dir`, which must not exist: into a temporary folder beside it, renamed
// into place when complete. Throws stylrun::Error.
void write_corpus_entry(const std::filesystem::path& dir, const stylc::CompileResult& compiled,
                        const StyleRenderer& renderer, const FrameUniforms& frame, const std::string& rendered_on,
                        double tolerance);

// Every entry of `dir` (the folder itself, or each of its subfolders holding an entry.json) on
// `ctx`, one row each on `out`; true when there is one and every one passes. An entry that
// cannot be read is a failing row naming why, and the others still run.
bool check_corpus(const std::filesystem::path& dir, const Context& ctx, std::ostream& out);

}  // namespace stylrun::cli

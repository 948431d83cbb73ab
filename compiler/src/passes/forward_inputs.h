#pragma once
// Forward mode (docs/forward.md): the material reads its own fragment's values from varyings, so
// only what lies at other pixels or behind the surface comes from images its prepasses draw:
// curvature's neighbours (normal and depth, with quality.curvature_estimator: stencil), the
// farthest back face's depth (thickness), and the G-buffer of the screen passes (LIC).
#include <set>
#include <string>

#include "stylc/diagnostics.h"
#include "stylc/ir.h"
#include "stylc/requirements.h"

namespace stylc {

// The images the material samples, from what its live nodes need.
std::set<GBuffer> material_images(const ir::Module& m, const Requirements& style);

// With prepasses ruled out (--no-prepass, or a target that draws none), each layer that needs one
// is a located error naming the layer and saying which input needs it, with the approximation
// where one exists. `ruled_out_by` ends each message ("--no-prepass", "a Godot spatial shader").
// Forward mode: a layer with `extend` is a located error (the material covers the mesh only).
void check_forward(const ir::Module& m, const std::string& ruled_out_by, Diagnostics& diags);
void check_without_prepasses(const ir::Module& m, const std::string& ruled_out_by, Diagnostics& diags);

}  // namespace stylc

#pragma once
// Resource planning: which uniforms, G-buffer images, atlas and pass images each pass binds, and
// where (stylc/resources.h holds the plan's types).
#include <string>

#include "stylc/ir.h"
#include "stylc/resources.h"

namespace stylc {

// One pass's plan. The uniform block is the style's, shared by all its passes (laid out from
// `uniforms`, the needs of every pass together); the G-buffer images and the atlas are this
// pass's own (`pass`), then `lic_images` results of LIC passes (GLSL g_lic0, g_lic1, ...).
ResourcePlan plan_resources(const ir::Module& module, const Requirements& uniforms, const Requirements& pass, bool has_atlas,
                            int lic_images = 0);

// A LIC pass's inputs: the pre-pass images holding its noise and its guide, then the G-buffer.
// With `field` >= 0 it reads its directions from that field pass instead (no guide, no tangents).
ResourcePlan plan_lic_resources(int noise_attachment, int guide_attachment, bool tangent_field, int field = -1);
// A field pass's inputs: the pre-pass image holding its guide (guide_attachment >= 0), coverage
// and depth; or coverage and the tangents (guide_attachment < 0).
ResourcePlan plan_field_resources(int guide_attachment);

}  // namespace stylc

#pragma once
// Resource planning: which uniforms, G-buffer images, atlas and pass images each pass binds, and
// where (stylc/resources.h holds the plan's types).
#include <string>
#include <vector>

#include "stylc/ir.h"
#include "stylc/resources.h"

namespace stylc {

// An image of a screen pass (passes/screen_pass_kind.h) that the style pass samples.
struct ScreenImage {
  std::string glsl_name;  // "g_lic0"
  std::string resource;   // "pass:lic0"
  std::string format;     // "rgba32f"
};

// One pass's plan. The uniform block is the style's, shared by all its passes (laid out from
// `uniforms`, the needs of every pass together); the G-buffer images and the atlas are this
// pass's own (`pass`), then the screen passes' images it reads.
ResourcePlan plan_resources(const ir::Module& module, const Requirements& uniforms, const Requirements& pass, bool has_atlas,
                            const std::vector<ScreenImage>& screen_images = {});

// An image at the next binding, for a screen pass's own plan.
void add_image(ResourcePlan& plan, const std::string& name, const std::string& resource, const std::string& format);

}  // namespace stylc

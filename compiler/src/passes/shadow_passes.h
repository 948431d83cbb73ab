#pragma once
// The shadow passes of shadow(L): one mesh pass per light that a live node's shadow reads, drawn
// from the light into its shadow map before every other pass (stylc/shadow.h holds the map's
// conventions). A style without shadow(L) has none, and its passes are what they were.
#include <string>
#include <vector>

#include "passes/resources.h"
#include "stylc/artifacts.h"
#include "stylc/ir.h"

namespace stylc {

// "shadow<L>", L the light's Module::lights index: the pass, its output and (with "g_") its image.
std::string shadow_pass_name(int light);

// The shadow passes of `all.shadows`, in light order, with the style's uniform block.
void plan_shadow_passes(const ir::Module& m, const Requirements& all, std::vector<PassArtifact>& out);

// The shadow maps a pass reading `pass.shadows` binds.
std::vector<ScreenImage> shadow_images(const Requirements& pass);

}  // namespace stylc

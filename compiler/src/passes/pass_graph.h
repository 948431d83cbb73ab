#pragma once
// The pass graph: every pass of a compiled style in execution order (stylc/artifacts.h's one
// record per pass), with the resources it binds (earlier passes' images among them) and the
// images it writes. The driver only walks this list: the writers emit each pass, the back end
// turns it into its file, the manifest lists it.
#include <string>
#include <vector>

#include "stylc/artifacts.h"
#include "stylc/ir.h"
#include "stylc/requirements.h"
#include "stylc/resources.h"
#include "stylc/shading_mode.h"
#include "passes/varyings.h"

namespace stylc {

// What each kind of pass needs, and the style as a whole.
struct PassRequirements {
  Requirements style;    // the style pass
  Requirements prepass;  // the pre-pass: the guides, and what the screen pass kinds add (LIC's noises)
  Requirements screen;   // what the screen passes (field, LIC) read besides the pre-pass
  Requirements all;      // every pass together: the G-buffer and uniforms an engine provides
  // Forward: the style pass's needs with the images it samples as its G-buffer (the rest it
  // reads from varyings), and the channels the front- and back-face prepasses draw.
  Requirements material;
  std::set<GBuffer> surface;
  bool back_surface = false;
};

// Needs module.passes (partition()) to be filled in.
PassRequirements pass_requirements(const ir::Module& m, ShadingMode mode = ShadingMode::Deferred);

// The pass evaluating the layers: the deferred style pass or the forward material (always last).
inline bool is_style_pass(const PassArtifact& p) { return p.kind == "style" || p.kind == "material"; }

// The passes in execution order, the style pass last, planned: what the writers, the back end
// and the driver's paths fill in is left empty.
std::vector<PassArtifact> plan_passes(const ir::Module& m, const PassRequirements& requirements, bool has_atlas,
                                      ShadingMode mode = ShadingMode::Deferred);

}  // namespace stylc

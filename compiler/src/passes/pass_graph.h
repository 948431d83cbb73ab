#pragma once
// The pass graph: every pass of a compiled style in execution order, with what it evaluates, the
// resources it binds (earlier passes' images among them) and the images it writes. The driver
// only walks this list: the writers emit each pass, the back end turns it into its file, the
// manifest lists it.
#include <string>
#include <vector>

#include "stylc/ir.h"
#include "stylc/requirements.h"
#include "stylc/resources.h"
#include "stylc/shading_mode.h"
#include "passes/varyings.h"

namespace stylc {

// What each kind of pass needs, and the style as a whole.
struct PassRequirements {
  Requirements style;    // the style pass
  Requirements prepass;  // the LIC pre-pass: the guides, and the smeared noises
  Requirements lic;      // what the field and LIC passes read besides the pre-pass
  Requirements all;      // every pass together: the G-buffer and uniforms an engine provides
  // Forward: the style pass's needs with the images it samples as its G-buffer (the rest it
  // reads from varyings), and the channels the front- and back-face prepasses draw.
  Requirements material;
  std::set<GBuffer> surface;
  bool back_surface = false;
};

// Needs module.passes (partition()) to be filled in.
PassRequirements pass_requirements(const ir::Module& m, ShadingMode mode = ShadingMode::Deferred);

struct PassOutput {
  std::string name;    // "pre0", "field0", "lic0", "color"
  std::string format;  // "rgba32f", "rgba8_unorm"
};

struct PassPlan {
  // Surface (forward): the mesh drawn into G-buffer channels; Material (forward): the mesh drawn
  // with the style. The others are full-screen.
  enum class Kind { Surface, Prepass, Field, Lic, Style, Material } kind = Kind::Style;
  std::string name;            // "surface", "back", "pre", "field0", ..., "lic0", ..., "style" or "material"
  int index = -1;              // Field, Lic: the module's FieldPass / LicPass
  const Requirements* evaluates = nullptr;  // Prepass, Style: what its shader computes
  ResourcePlan resources;      // set 0: the style's uniform block, then its images
  std::vector<PassOutput> outputs;
  // Drawn over ((width + 1) / 2, (height + 1) / 2) with outputs that size (field passes).
  bool half_resolution = false;
  // Surface: the channels it writes (its outputs, in order), and whether it draws the back faces
  // keeping the farthest (front faces culled, depth cleared to 0, compare greater).
  std::vector<GBuffer> channels;
  bool back_faces = false;
  std::vector<VaryingId> varyings;  // mesh passes: what the shader reads from the vertex stage
  bool mesh() const { return kind == Kind::Surface || kind == Kind::Material; }
};

// "surface", "prepass", "field", "lic", "style", "material"
const char* pass_kind_name(PassPlan::Kind kind);

// The passes in execution order, the style pass last; `requirements` must outlive the result.
std::vector<PassPlan> plan_passes(const ir::Module& m, const PassRequirements& requirements, bool has_atlas,
                                  ShadingMode mode = ShadingMode::Deferred);

}  // namespace stylc

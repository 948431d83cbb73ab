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

namespace stylc {

// What each kind of pass needs, and the style as a whole.
struct PassRequirements {
  Requirements style;    // the style pass
  Requirements prepass;  // the LIC pre-pass: the guides, and the smeared noises
  Requirements lic;      // what the field and LIC passes read besides the pre-pass
  Requirements all;      // every pass together: the G-buffer and uniforms an engine provides
};

// Needs module.passes (partition()) to be filled in.
PassRequirements pass_requirements(const ir::Module& m);

struct PassOutput {
  std::string name;    // "pre0", "field0", "lic0", "color"
  std::string format;  // "rgba32f", "rgba8_unorm"
};

struct PassPlan {
  enum class Kind { Prepass, Field, Lic, Style } kind = Kind::Style;
  std::string name;            // "pre", "field0", ..., "lic0", ..., "style"
  int index = -1;              // Field, Lic: the module's FieldPass / LicPass
  const Requirements* evaluates = nullptr;  // Prepass, Style: what its shader computes
  ResourcePlan resources;      // set 0: the style's uniform block, then its images
  std::vector<PassOutput> outputs;
  // Drawn over ((width + 1) / 2, (height + 1) / 2) with outputs that size (field passes).
  bool half_resolution = false;
};

const char* pass_kind_name(PassPlan::Kind kind);  // "prepass", "field", "lic", "style"

// The passes in execution order, the style pass last; `requirements` must outlive the result.
std::vector<PassPlan> plan_passes(const ir::Module& m, const PassRequirements& requirements, bool has_atlas);

}  // namespace stylc

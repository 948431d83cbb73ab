#pragma once
// Pass partitioning: which scalars the pre-pass stores and which screen passes a module needs,
// each kind finding its own work (passes/screen_pass_kind.h; stylc/pass_layout.h says how the
// passes fit together).
#include "stylc/pass_layout.h"
#include "stylc/requirements.h"

namespace stylc {

class Diagnostics;

// A kind that cannot place its work reports a located error (LIC: a guide that itself contains
// a smeared noise, whose image would need a pass of its own before the pre-pass).
PassLayout partition(const ir::Module& m, const Requirements& style_pass, Diagnostics& diags);

// The pre-pass channel holding `c`, added if no channel holds it yet: a screen pass reads it.
int add_prepass_channel(PassLayout& layout, const PrepassChannel& c);

}  // namespace stylc

#pragma once
// Pass partitioning: which scalars the LIC pre-pass stores, which field passes and which LIC
// passes a module needs (stylc/pass_layout.h says how the passes fit together).
#include "stylc/pass_layout.h"
#include "stylc/requirements.h"

namespace stylc {

class Diagnostics;

// Reports a guide that itself contains a smeared noise (its image would need a pass of its own
// before the pre-pass): a located error.
PassLayout partition(const ir::Module& m, const Requirements& style_pass, Diagnostics& diags);

}  // namespace stylc

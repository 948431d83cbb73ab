#pragma once
// Stage 3, lower: resolved behaviors (trees) to the IR (a DAG in an arena). Lowering is literal:
// `diffuse(key)` written three times gives three nodes; sharing is the CSE pass's job, so each
// transform can be tested on its own. The module owns copies of the lights, parameters, maps,
// noises and quality knobs; after lowering, nothing reads the Style.
#include "stylc/ir.h"

namespace stylc {

ir::Module lower(const Style& style);

}  // namespace stylc

#pragma once
// Stage 3, lower: resolved behaviors (trees) to the IR (a DAG in an arena). Lowering is literal:
// `diffuse(key)` written three times gives three nodes; sharing is the CSE pass's job, so each
// transform can be tested on its own.
#include "ir/ir.h"

namespace stylc {

ir::Module lower(const Style& style);

}  // namespace stylc

#pragma once
// Analysis: what the live nodes of a module need (stylc/requirements.h), found from the op table.
#include <vector>

#include "stylc/requirements.h"

namespace stylc {

// What the style pass needs: everything the layers reach, except what Lic nodes compute in
// passes of their own (their guides).
Requirements analyze(const ir::Module& m);
// What evaluating `roots` needs, for other passes (the LIC pre-pass).
Requirements analyze_nodes(const ir::Module& m, const std::vector<ir::NodeId>& roots);
// Both together: what the style as a whole asks of the engine (G-buffer, uniforms).
Requirements merge(const Requirements& a, const Requirements& b);

}  // namespace stylc

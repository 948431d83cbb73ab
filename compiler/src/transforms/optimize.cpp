// The transform pipeline. Identity maps are removed between two folds: removing map(x, identity)
// can expose new constants (map(0.5, identity) * x), and folding can expose nothing for it.
#include "transforms/transform.h"

namespace stylc {

ir::Module optimize(const ir::Module& m, TransformContext& ctx) {
  ir::Module out = fold_constants(m, ctx);
  out = remove_identity_maps(out, ctx);
  out = fold_constants(out, ctx);
  out = eliminate_common_subexpressions(out);
  return eliminate_dead_code(out, ctx);
}

}  // namespace stylc

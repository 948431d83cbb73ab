// map(a, M) where M is the identity (linear, every stop on y = x, no paint) is a: removing it
// saves two texel fetches and the lookup's quantization error.
#include "transforms/rebuilder.h"
#include "transforms/transform.h"

namespace stylc {

ir::Module remove_identity_maps(const ir::Module& m, TransformContext& ctx) {
  Rebuilder b(m);
  return b.run([&](ir::Node n) -> ir::NodeId {
    if (n.op == ir::Op::Map && is_identity_map(m.maps[n.ref])) return n.args[0];
    return b.add(std::move(n));
  });
}

}  // namespace stylc

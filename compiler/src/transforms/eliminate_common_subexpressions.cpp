// Value numbering over the arena: nodes equal in op, payload and operands (operands of multiply
// and screen as a multiset) become one. This is what makes `diffuse(key)` used by three layers
// one shader computation, and `a * b` equal to `b * a`.
#include <cstring>
#include <map>
#include <tuple>

#include "transforms/rebuilder.h"
#include "transforms/transform.h"
#include "mutants/mutants.h"

namespace stylc {

ir::Module eliminate_common_subexpressions(const ir::Module& m) {
  using Key = std::tuple<int, int, uint64_t, std::vector<ir::NodeId>>;
  std::map<Key, ir::NodeId> seen;
  Rebuilder b(m);
  return b.run([&](ir::Node n) -> ir::NodeId {
    if (ir::is_commutative(n.op)) std::sort(n.args.begin(), n.args.end());
    uint64_t bits = 0;
    double v = n.value == 0 ? 0.0 : n.value;  // -0 and 0 are one constant
    std::memcpy(&bits, &v, sizeof bits);
    Key key{static_cast<int>(n.op), mutant("cse-ignores-reference") ? 0 : n.ref, bits, n.args};
    auto it = seen.find(key);
    if (it != seen.end()) return it->second;
    ir::NodeId id = b.add(std::move(n));
    seen.emplace(std::move(key), id);
    return id;
  });
}

}  // namespace stylc

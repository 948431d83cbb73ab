#pragma once
// The shape every transform shares: walk the old arena in order (operands first, invariant 1),
// decide what each node becomes in a new arena, and remap the layers at the end.
#include <functional>

#include "stylc/ir.h"

namespace stylc {

class Rebuilder {
 public:
  // The new module starts as the old one's declarations (lights, params, maps, noises, quality)
  // with no nodes.
  explicit Rebuilder(const ir::Module& old) : old_(old), map_(old.nodes.size(), 0), out_(old.declarations()) {}

  // `visit(node_with_new_operands)` returns the new id the old node becomes.
  ir::Module run(const std::function<ir::NodeId(ir::Node)>& visit) {
    for (ir::NodeId id = 0; id < old_.nodes.size(); ++id) {
      ir::Node n = old_.nodes[id];
      for (auto& a : n.args) a = map_[a];
      map_[id] = visit(std::move(n));
    }
    out_.layers = old_.layers;
    for (auto& l : out_.layers) l.behavior = map_[l.behavior];
    return std::move(out_);
  }

  ir::NodeId add(ir::Node n) { return out_.add(std::move(n)); }
  const ir::Module& current() const { return out_; }

 private:
  const ir::Module& old_;
  std::vector<ir::NodeId> map_;
  ir::Module out_;
};

}  // namespace stylc

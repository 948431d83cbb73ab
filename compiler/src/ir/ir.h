#pragma once
// The stylc IR: what every transform and writer works on.
//
// Invariants (checked by verify(), relied on everywhere):
//  1. Nodes live in one arena, Module::nodes, and refer to operands by NodeId. An operand's id is
//     always smaller than its user's, so the arena order is a topological order: a single forward
//     walk visits operands before users, and rebuilding passes never need a work list.
//  2. Nodes are pure scalar functions of one pixel's G-buffer values and the uniforms, with values
//     in [0, 1]. No side effects: two nodes with the same op, payload and operands are equal (CSE).
//  3. Every node carries the span of the style text it came from.
//  4. `ref` indexes Style::lights (Diffuse, Specular), Style::maps (Map) or Style::noises (Noise).
//  5. Layers are in compositing order, bottom first; each references one node. A node that no
//     layer reaches is dead (DCE removes it).
#include <cstdint>
#include <string>
#include <vector>

#include "diag/span.h"
#include "resolve/style.h"

namespace stylc::ir {

using NodeId = uint32_t;

enum class Op {
  Const,       // value
  Diffuse,     // ref = light
  Specular,    // ref = light
  Silhouette,
  Curvature,
  Thickness,
  Noise,       // ref = noise: d_N at the pixel's model-space position
  Multiply,    // n-ary product
  Screen,      // n-ary 1 - prod(1 - a_i)
  Invert,      // 1 - a
  Map,         // ref = value map, args = {a}
  Offset,      // clamp(a + value * (d - 0.5), 0, 1), args = {a, d}
  Lic,         // ref = noise with `lic`: its image smeared along a field; args = {guide} for
               // field: gradient (the expression being perturbed), {} for field: tangent.
               // Computed by passes of its own (passes/partition.h); the style pass reads it.
};

struct Node {
  Op op = Op::Const;
  std::vector<NodeId> args;
  double value = 0;  // Const: the constant; Offset: the scale
  int ref = -1;
  Span span;
};

struct Layer {
  std::string name;
  Span span;
  NodeId behavior = 0;
  int color_map = -1;  // Style::maps index, -1 for grey
  BlendMode blend = BlendMode::Normal;
  double opacity = 1;
  bool enabled = true;
};

struct Module {
  std::vector<Node> nodes;
  std::vector<Layer> layers;

  NodeId add(Node n) {
    nodes.push_back(std::move(n));
    return static_cast<NodeId>(nodes.size() - 1);
  }
  const Node& operator[](NodeId id) const { return nodes[id]; }
};

const char* op_name(Op op);
bool is_commutative(Op op);

// Text form used by --emit-ir and the transform tests:
//   %3 = multiply %1, %2            ; 12:15
//   layer 'rim' (11:5): %3 color_map cyan blend screen opacity 0.9
std::string print(const Module& m, const Style& style, bool with_spans = true);

// Returns an empty string when the invariants hold, else what is wrong (a stylc bug).
std::string verify(const Module& m, const Style& style);

}  // namespace stylc::ir

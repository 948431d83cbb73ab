#pragma once
// The IR's operations and the one table that describes them (src/ops/op_table.cpp). Every stage that
// needs to know something about an operation asks the table instead of spelling operations out:
// the printer and parser (name), verify (arity, reference kind), CSE (commutative), analysis
// (what it needs from the G-buffer and the uniforms), the writers (the snippet that computes it)
// and the resolver (which parametrizations a behavior may name).
//
// Adding a base parametrization: an enumerator here, a row in src/ops/op_table.cpp, its snippet in
// templates/nodes.glsl and templates/lib/, its formula in the CPU reference
// (runtime/reference/reference_evaluator.cpp), and tests. docs/compiler.md walks through it.
#include <cstdint>
#include <optional>
#include <string_view>

namespace stylc::ir {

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
  Contour,     // distance to the nearest contour pixel / contour_width (the distance passes)
  Outside,     // distance beyond the silhouette / value (the layer's extend)
  Sculpt,      // sculptural light: d_c / (d_c + d_m), the distances to the contour and the centre line
  Shadow,      // ref = light: 1 where the light reaches the surface, 0 in a cast shadow (its shadow pass)
};
inline constexpr int kOpCount = static_cast<int>(Op::Shadow) + 1;

// What a node's `ref` indexes in the module.
enum class RefKind { None, Light, Map, Noise };

// What computing an operation at a pixel reads besides its operands. The normal image is always
// bound (it carries coverage); these say what else the pass binds and computes.
enum Need : uint32_t {
  kNeedNone = 0,
  kNeedNormal = 1u << 0,      // the unit normal n
  kNeedViewVector = 1u << 1,  // v, from depth and the view uniform
  kNeedDepth = 1u << 2,
  kNeedNeighbours = 1u << 3,  // other pixels' G-buffer values (screen-space differences)
  kNeedPosition = 1u << 4,    // the model-space position
  kNeedTangent = 1u << 5,
  kNeedBackDepth = 1u << 6,   // the other surfaces: depth of the farthest back face
  kNeedDistance = 1u << 7,    // the distance passes' nearest contour pixel (passes/distance_passes.h)
  kNeedShadow = 1u << 8,      // the light's shadow map, drawn by a mesh pass from the light (passes/shadow_passes.h)
};

struct OpInfo {
  Op op;
  const char* name;        // IR text; for parametrizations also the behavior function's name
  int min_args, max_args;  // max_args -1: any number
  RefKind ref;
  uint32_t needs;          // Need bits
  const char* param;       // the `params:` entry it reads as a uniform, or nullptr
  const char* snippet;     // templates/nodes.glsl entry (and templates/lib function) computing
                           // it, for operations the writer emits from a snippet alone
  bool commutative;        // operands may be reordered (CSE compares them as a multiset)
  bool parametrization;    // a base parametrization: a behavior may name it bare
  const char* formula;     // the definition, as docs/style-format.md states it
};

const OpInfo& op_info(Op op);
const char* op_name(Op op);
bool is_commutative(Op op);
std::optional<Op> find_op(std::string_view name);
// The table in order, for stages that walk every operation.
const OpInfo* op_table_begin();
const OpInfo* op_table_end();

}  // namespace stylc::ir

#pragma once
// The stylc IR: what every transform, analysis, pass builder and back end works on. Lowering
// copies everything the back half of the compiler needs out of the resolved style into the
// module; nothing after lowering reads the `Style`.
//
// Invariants (checked by verify(), relied on everywhere):
//  1. Nodes live in one arena, Module::nodes, and refer to operands by NodeId. An operand's id is
//     always smaller than its user's, so the arena order is a topological order: a single forward
//     walk visits operands before users, and rebuilding passes never need a work list.
//  2. Nodes are pure scalar functions of one pixel's G-buffer values and the uniforms, with values
//     in [0, 1]. No side effects: two nodes with the same op, payload and operands are equal (CSE).
//     Constants are in [0, 1].
//  3. Every node carries the span of the style text it came from (parsed IR text may have none).
//  4. A node's arity and reference kind are those of its operation's row in the op table
//     (stylc/ops.h); `ref` indexes the module's lights, maps or noises accordingly, and the
//     param its row names is declared. A map node references a value map; a Lic node a noise
//     with `lic`, with one operand (its guide) for field: gradient and none for field: tangent;
//     an offset's second operand is a noise or a Lic node. Only constants, offsets and outside (its width) carry a
//     value. Maps have stops or an image and a resolution in [1, 16384].
//  5. Layers are in compositing order, bottom first; each references one node and a colour map
//     (or grey). A node that no layer reaches is dead (DCE removes it).
//  6. Names of lights, params, maps and noises are unique within their kind (the IR text
//     refers to them by name).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stylc/ops.h"
#include "stylc/pass_layout.h"
#include "stylc/span.h"
#include "stylc/style.h"

namespace stylc::ir {

using NodeId = uint32_t;  // an arena index: operands are compared and ordered by it (invariant 1)

// A typed index into one of the module's lists, so a map cannot be passed where a light is meant.
template <class Tag>
struct Handle {
  static constexpr uint32_t kNone = UINT32_MAX;
  uint32_t index = kNone;
  constexpr Handle() = default;
  constexpr explicit Handle(uint32_t i) : index(i) {}
  constexpr bool valid() const { return index != kNone; }
  friend constexpr bool operator==(Handle, Handle) = default;
  friend constexpr auto operator<=>(Handle, Handle) = default;
};
using LightId = Handle<struct LightTag>;
using ParamId = Handle<struct ParamTag>;
using MapId = Handle<struct MapTag>;
using NoiseId = Handle<struct NoiseTag>;

struct Node {
  Op op = Op::Const;
  std::vector<NodeId> args;
  double value = 0;  // Const: the constant; Offset: the scale
  int ref = -1;      // see ref_kind(); -1 for operations without a reference
  Span span;

  RefKind ref_kind() const { return op_info(op).ref; }
  LightId light() const { return ref_kind() == RefKind::Light ? LightId(ref) : LightId(); }
  MapId map() const { return ref_kind() == RefKind::Map ? MapId(ref) : MapId(); }
  NoiseId noise() const { return ref_kind() == RefKind::Noise ? NoiseId(ref) : NoiseId(); }
};

struct Layer {
  std::string name;
  Span span;
  NodeId behavior = 0;
  int color_map = -1;  // Module::maps index, -1 for grey
  BlendMode blend = BlendMode::Normal;
  double opacity = 1;
  bool enabled = true;
  double extend = 0;  // drawn this many pixels at 1080 lines beyond the silhouette (0: not)

  std::optional<MapId> color() const { return color_map >= 0 ? std::optional(MapId(color_map)) : std::nullopt; }
};

// A style parameter passed as a uniform (`params:`), read by the operations whose table row
// names it.
struct Param {
  std::string name;
  double value = 1;
  Span span;
};

struct Module {
  std::string name;         // the style's, for the comments of generated code
  std::string description;  // the style's, for the manifest (not part of the IR text)
  Quality quality;   // the accuracy knobs the writers and the bake read
  std::vector<Light> lights;
  std::vector<Param> params;
  std::vector<Map> maps;      // definitions; baked on demand (transforms/transform.h MapTable)
  std::vector<Noise> noises;
  std::vector<Node> nodes;
  std::vector<Layer> layers;
  PassLayout passes;          // filled by partition() (passes/partition.h); empty before

  NodeId add(Node n) {
    nodes.push_back(std::move(n));
    return static_cast<NodeId>(nodes.size() - 1);
  }
  const Node& operator[](NodeId id) const { return nodes[id]; }
  const Light& light(LightId h) const { return lights[h.index]; }
  const Param& param(ParamId h) const { return params[h.index]; }
  const Map& map(MapId h) const { return maps[h.index]; }
  const Noise& noise(NoiseId h) const { return noises[h.index]; }
  std::optional<ParamId> find_param(std::string_view name) const;
  // The widest `extend` of the layers, in pixels at 1080 lines (0: none is drawn beyond the
  // silhouette): the distance passes' reach, the style pass's and the manifest's margin.
  double widest_extend() const;
  // The same declarations (name, quality, lights, params, maps, noises) with no nodes, layers
  // or passes: what a transform starts its new module from.
  Module declarations() const;
};

// Text form used by --emit-ir, the goldens and the transform tests. Declarations first, then the
// nodes and the layers:
//   style 'toon'
//   quality lic_field=half
//   light key direction 0.5 0.5 0.707 intensity 1             ; 3:3
//   param curvature_scale 1
//   map toon value constant resolution 256 stops 0 0, 0.5 1   ; 8:5
//   noise grain gradient frequency 4 octaves 2 lacunarity 2 gain 0.5 amplitude 1 regularity 0.5 seed 0
//   %0 = diffuse key                                          ; 12:15
//   %3 = multiply %1, %2                                      ; 12:15
//   layer 'rim' (11:5): %3 color_map cyan blend screen opacity 0.9
// parse() reads it back: print(parse(print(m))) == print(m).
std::string print(const Module& m, bool with_spans = true);
// Nullopt, with "LINE:COL: message" in `error`, on text that is not IR; the result is not verified.
std::optional<Module> parse(std::string_view text, std::string& error);

// Returns an empty string when the invariants hold, else what is wrong (a stylc bug).
std::string verify(const Module& m);

}  // namespace stylc::ir

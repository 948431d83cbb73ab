#pragma once
// What a (transformed) module needs from the outside world: G-buffer images, lights, maps,
// noises, parameters. Everything the writers declare comes from here, so a style pays only for
// what its live nodes use.
#include <set>
#include <string>
#include <vector>

#include "ir/ir.h"

namespace stylc {

enum class GBuffer { Normal, Depth, Position, Tangent, BackDepth };
const char* gbuffer_name(GBuffer g);

struct Requirements {
  std::set<GBuffer> gbuffer;     // normal always: it carries coverage
  std::vector<int> lights;       // Style::lights indices, ascending
  std::vector<int> maps;         // value maps of Map nodes and layers' color maps, ascending
  std::vector<int> noises;
  bool view_vector = false;      // specular or silhouette: needs depth and the view uniform
  bool curvature_scale = false;
  bool thickness_range = false;
  std::set<ir::Op> ops;          // live ops, to pick shader library functions
  std::set<BlendMode> blends;    // of the layers after the first (the first composites onto nothing)
  std::vector<ir::NodeId> lics;  // Lic nodes the pass reads as images, ascending
};

// What the style pass needs: everything the layers reach, except what Lic nodes compute in
// passes of their own (their guides).
Requirements analyze(const ir::Module& m);
// What evaluating `roots` needs, for other passes (the LIC pre-pass).
Requirements analyze_nodes(const ir::Module& m, const std::vector<ir::NodeId>& roots);
// Both together: what the style as a whole asks of the engine (G-buffer, uniforms).
Requirements merge(const Requirements& a, const Requirements& b);

}  // namespace stylc

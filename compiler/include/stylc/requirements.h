#pragma once
// What a (transformed) module needs from the outside world: G-buffer images, lights, maps,
// noises, parameters (analysis/requirements.h computes it). Everything the writers declare comes
// from here, so a style pays only for what its live nodes use.
#include <set>
#include <vector>

#include "stylc/ir.h"

namespace stylc {

enum class GBuffer { Normal, Depth, Position, Tangent, BackDepth, MeanCurvature };
const char* gbuffer_name(GBuffer g);

struct Requirements {
  std::set<GBuffer> gbuffer;     // normal always: it carries coverage
  std::vector<int> lights;       // Module::lights indices, ascending
  std::vector<int> shadows;      // lights whose shadow(L) is read: each has a shadow pass, ascending
  std::vector<int> maps;         // value maps of Map nodes and layers' color maps, ascending
  std::vector<int> noises;
  std::vector<int> params;       // Module::params indices the live operations read, ascending
  bool view_vector = false;      // specular or silhouette: needs depth and the view uniform
  bool viewport = false;         // the image size as a uniform (forward, derivative curvature)
  bool view_uniform = false;     // the view uniform without the view vector (mesh curvature's scale)
  uint32_t needs = 0;            // ir::Need bits of the live operations, together
  std::set<ir::Op> ops;          // live ops, to pick shader library functions
  std::set<BlendMode> blends;    // of the layers after the first (the first composites onto nothing)
  std::vector<ir::NodeId> lics;  // Lic nodes the pass reads as images, ascending
};

}  // namespace stylc

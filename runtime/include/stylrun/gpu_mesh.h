#pragma once
// A Mesh uploaded for drawing. Attributes live in separate buffers (one binding each) so a
// G-buffer variant binds only those its shader reads.
#include <cstdint>

#include "stylrun/context.h"
#include "stylrun/gpu_buffer.h"
#include "stylrun/mesh.h"

namespace stylrun {

class GpuMesh {
 public:
  // The mesh must be finished (see finish_mesh): normals and tangents for every vertex.
  GpuMesh(const Context& ctx, const Mesh& mesh);
  // With `vertex_values` (one per vertex) in the mean-curvature attribute instead of the estimate:
  // the scene's object pass draws each object's number through the curvature channel.
  GpuMesh(const Context& ctx, const Mesh& mesh, const std::vector<float>& vertex_values);

  VkBuffer positions() const { return positions_.get(); }  // vec3 per vertex
  VkBuffer normals() const { return normals_.get(); }      // vec3 per vertex
  VkBuffer tangents() const { return tangents_.get(); }    // vec4 per vertex
  VkBuffer mean_curvatures() const { return mean_curvatures_.get(); }  // float per vertex (mesh_curvature.h)
  VkBuffer indices() const { return indices_.get(); }      // uint32 triangle list
  uint32_t index_count() const { return index_count_; }

 private:
  GpuBuffer positions_, normals_, tangents_, mean_curvatures_, indices_;
  uint32_t index_count_ = 0;
};

}  // namespace stylrun

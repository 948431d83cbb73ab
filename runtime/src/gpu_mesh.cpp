#include "stylrun/gpu_mesh.h"

#include <limits>

#include "stylrun/error.h"
#include "stylrun/mesh_curvature.h"

namespace stylrun {
namespace {

template <typename T>
GpuBuffer upload(const Context& ctx, const std::vector<T>& data, VkBufferUsageFlags usage, VkAccessFlags access) {
  return GpuBuffer::device_local(ctx, std::as_bytes(std::span(data)), usage,
                                 VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, access);
}

const Mesh& checked(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  if (mesh.indices.empty() || n == 0) throw Error("cannot upload a mesh without triangles");
  if (mesh.normals.size() != n || mesh.tangents.size() != n) {
    throw Error("cannot upload an unfinished mesh (normals and tangents are required; see finish_mesh)");
  }
  if (mesh.indices.size() > std::numeric_limits<uint32_t>::max()) throw Error("mesh has too many indices");
  return mesh;
}

}  // namespace

GpuMesh::GpuMesh(const Context& ctx, const Mesh& mesh)
    : positions_(upload(ctx, checked(mesh).positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      normals_(upload(ctx, mesh.normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      tangents_(upload(ctx, mesh.tangents, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      // Estimated for every upload: linear in the triangles, and a style reads it only through
      // the G-buffer channel it asks for.
      mean_curvatures_(upload(ctx, mean_curvature(mesh), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      indices_(upload(ctx, mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, VK_ACCESS_INDEX_READ_BIT)),
      index_count_(static_cast<uint32_t>(mesh.indices.size())) {}

GpuMesh::GpuMesh(const Context& ctx, const Mesh& mesh, const std::vector<float>& vertex_values)
    : positions_(upload(ctx, checked(mesh).positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      normals_(upload(ctx, mesh.normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      tangents_(upload(ctx, mesh.tangents, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      mean_curvatures_(upload(ctx, vertex_values.size() == mesh.vertex_count() ? vertex_values
                                   : throw Error("one value per vertex is needed, got " + std::to_string(vertex_values.size())),
                              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT)),
      indices_(upload(ctx, mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, VK_ACCESS_INDEX_READ_BIT)),
      index_count_(static_cast<uint32_t>(mesh.indices.size())) {}

}  // namespace stylrun

#pragma once
// A full-screen pass (docs/manifest.md "Passes"): the compiler's fragment shader run once per
// pixel over one triangle, reading set-0 bindings, writing one or more colour outputs that are
// read back or sampled by later passes (pass chains such as LIC iterations). A forward style's
// mesh passes (docs/forward.md) are the same with the mesh drawn instead of the triangle.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "stylrun/context.h"
#include "stylrun/float_image.h"
#include "stylrun/gpu_buffer.h"
#include "stylrun/gpu_image.h"
#include "stylrun/gpu_mesh.h"

namespace stylrun {

// A std140 uniform block at `binding`: the bytes exactly as the shader's layout wants them.
struct UniformBinding {
  uint32_t binding = 0;
  std::vector<std::byte> data;
};

// A combined image sampler at `binding`: a G-buffer image, an uploaded texture (the map
// atlas, see GpuImage::texture) or an earlier pass's output. Not owned: the image must outlive
// the pass or be replaced with set_image. The sampler is nearest/clamp; shaders texelFetch.
struct ImageBinding {
  uint32_t binding = 0;
  const GpuImage* image = nullptr;
};

using PassBinding = std::variant<UniformBinding, ImageBinding>;

template <typename T>
std::vector<std::byte> to_bytes(const T& value) {
  const auto bytes = std::as_bytes(std::span(&value, 1));
  return {bytes.begin(), bytes.end()};
}

struct FullscreenPassDesc {
  std::string name = "full-screen pass";  // for error messages
  std::vector<uint32_t> fragment_spirv;
  std::vector<PassBinding> bindings;  // descriptor set 0
  // Output location i is written to an image of format outputs[i]: R32G32B32A32_SFLOAT for
  // exact comparisons, R8G8B8A8_UNORM for what becomes a PNG.
  std::vector<VkFormat> outputs{VK_FORMAT_R32G32B32A32_SFLOAT};
  VkExtent2D extent{};  // normally the G-buffer's
  // Specialization constants (constant_id, value); stylc's constant 0 is STYLC_ROWS_DOWN.
  std::vector<std::pair<uint32_t, int32_t>> constants;
  // A mesh pass: the mesh set by set_mesh() drawn with runtime/shaders/forward.vert and a depth
  // test, keeping the nearest front face, or with `back_faces` the farthest back face.
  struct Mesh {
    bool back_faces = false;
    // Which varyings the fragment shader reads (bit i: location i, the manifest's "varyings"):
    // the vertex stage writes those and reads only the attributes they need.
    uint32_t varyings = 0;
  };
  std::optional<Mesh> mesh;
};

// A mesh pass's vertex transforms (forward.vert's push constants).
struct MeshTransforms {
  glm::mat4 view_projection{1.0f};
  glm::mat4 view{1.0f};
};

class FullscreenPass {
 public:
  FullscreenPass(const Context& ctx, const FullscreenPassDesc& desc);
  ~FullscreenPass();
  FullscreenPass(const FullscreenPass&) = delete;
  FullscreenPass& operator=(const FullscreenPass&) = delete;

  // Between runs: new uniform bytes (same size as at creation) or a different image.
  void set_uniform(uint32_t binding, std::span<const std::byte> data);
  void set_image(uint32_t binding, const GpuImage& image);
  // A mesh pass: what the next run() draws; the mesh must outlive it.
  void set_mesh(const GpuMesh& mesh, const MeshTransforms& transforms);

  // Clears the outputs to 0 and draws the triangle, limited to `scissor` when given (e.g. the
  // screen rectangle the object covers; it is clipped to the image). Waits for the GPU and
  // returns its time in milliseconds (nullopt without timestamp support).
  std::optional<double> run(std::optional<VkRect2D> scissor = std::nullopt);

  size_t output_count() const;
  const GpuImage& output(size_t index = 0) const;
  FloatImage read_back(size_t index = 0) const { return output(index).read_back(); }
  VkExtent2D extent() const { return extent_; }

 private:
  struct Slot;
  enum class SlotKind { uniform, image };
  Slot& slot(uint32_t binding, SlotKind kind);
  void write_image_descriptor(const Slot& slot);

  const Context& ctx_;
  std::string name_;
  VkExtent2D extent_;
  std::vector<GpuImage> outputs_;
  std::vector<Slot> slots_;
  vk::Sampler sampler_;
  vk::DescriptorSetLayout set_layout_;
  vk::DescriptorPool descriptor_pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with the pool
  vk::PipelineLayout layout_;
  vk::RenderPass render_pass_;
  vk::Framebuffer framebuffer_;
  vk::Pipeline pipeline_;
  std::optional<FullscreenPassDesc::Mesh> mesh_pass_;
  std::optional<GpuImage> depth_;  // mesh passes: the depth test's buffer
  const GpuMesh* mesh_ = nullptr;
  MeshTransforms transforms_;
};

}  // namespace stylrun

#pragma once
// A 2D single-mip image with its memory and view. Colour images double as render targets and
// sampled inputs, so one pass's output can feed the next pass without copies.
#include <cstddef>
#include <span>

#include <optional>

#include "stylrun/context.h"
#include "stylrun/float_image.h"
#include "stylrun/gpu_buffer.h"
#include "stylrun/vk_handle.h"

namespace stylrun {

class GpuImage {
 public:
  // Between operations every colour image is in this layout (see src/sync.h for why).
  static constexpr VkImageLayout kRestingLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

  // A colour attachment that can also be sampled and read back.
  static GpuImage render_target(const Context& ctx, VkExtent2D extent, VkFormat format);
  // A depth-test buffer (never sampled or read back).
  static GpuImage depth_buffer(const Context& ctx, VkExtent2D extent, VkFormat format);
  // A sampled texture filled from tightly packed rows of `format` texels, row 0 first.
  static GpuImage texture(const Context& ctx, VkExtent2D extent, VkFormat format,
                          std::span<const std::byte> texels);
  // The same from floats; `image.channels` must equal the format's channel count.
  static GpuImage texture(const Context& ctx, const FloatImage& image, VkFormat format);

  VkImage image() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  // False until something was rendered or uploaded: sampling it then would read garbage.
  bool has_contents() const { return has_contents_; }
  void mark_written() { has_contents_ = true; }

  // Replaces a texture's texels (tightly packed rows of its format, row 0 first) in place, so
  // that what samples it keeps its binding: a map edit in the live server.
  void upload(std::span<const std::byte> texels);

  // Copies the image to host memory and converts it to floats (one channel per format channel).
  // The host buffer is kept for the next read-back: fresh memory costs a page fault per 4 KiB
  // on first touch, a third of a 512x512 float frame's read-back in a VM (the live server reads
  // one a frame). Not for two threads at once, like every other call on one Context.
  FloatImage read_back() const;

 private:
  GpuImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
           VkImageAspectFlags aspect);

  const Context* ctx_ = nullptr;
  vk::Image image_;
  vk::DeviceMemory memory_;
  vk::ImageView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  bool has_contents_ = false;
  mutable std::optional<GpuBuffer> read_buffer_;  // read_back's, once it has run
};

}  // namespace stylrun

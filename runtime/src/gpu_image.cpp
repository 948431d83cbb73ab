#include "stylrun/gpu_image.h"

#include <vector>

#include "stylrun/error.h"
#include "stylrun/gpu_buffer.h"
#include "stylrun/pixel_format.h"
#include "sync.h"

namespace stylrun {

GpuImage::GpuImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                   VkImageAspectFlags aspect)
    : ctx_(&ctx), format_(format), extent_(extent) {
  if (extent.width == 0 || extent.height == 0) throw Error("cannot create an image of size 0");
  const uint32_t max_dim = ctx.properties().limits.maxImageDimension2D;
  if (extent.width > max_dim || extent.height > max_dim) {
    throw Error("image size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                " exceeds the device limit of " + std::to_string(max_dim));
  }
  VkDevice dev = ctx.device();
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  vk_check(vkCreateImage(dev, &info, nullptr, &image), "vkCreateImage");
  image_ = vk::Image(dev, image);

  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  vk_check(vkAllocateMemory(dev, &alloc, nullptr, &memory), "vkAllocateMemory");
  memory_ = vk::DeviceMemory(dev, memory);
  vk_check(vkBindImageMemory(dev, image, memory, 0), "vkBindImageMemory");

  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = format;
  view_info.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  vk_check(vkCreateImageView(dev, &view_info, nullptr, &view), "vkCreateImageView");
  view_ = vk::ImageView(dev, view);
}

GpuImage GpuImage::render_target(const Context& ctx, VkExtent2D extent, VkFormat format) {
  const PixelFormatInfo& info = pixel_format_info(format);  // also rejects unknown formats
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                      VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  if (!ctx.supports_format(format, needed)) {
    throw Error(std::string("the Vulkan device cannot render to and sample format ") + info.name);
  }
  return GpuImage(ctx, extent, format,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                  VK_IMAGE_ASPECT_COLOR_BIT);
}

GpuImage GpuImage::depth_buffer(const Context& ctx, VkExtent2D extent, VkFormat format) {
  return GpuImage(ctx, extent, format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                  VK_IMAGE_ASPECT_DEPTH_BIT);
}

namespace {

// Before any image is made: a wrong size must not allocate first and fail after.
void check_texel_bytes(VkExtent2D extent, const PixelFormatInfo& info, size_t bytes) {
  const size_t expected = size_t{extent.width} * extent.height * info.bytes_per_pixel();
  if (bytes != expected) {
    throw Error("texture data has " + std::to_string(bytes) + " bytes; a " + std::to_string(extent.width) + "x" +
                std::to_string(extent.height) + " " + info.name + " texture needs " + std::to_string(expected));
  }
}

}  // namespace

GpuImage GpuImage::texture(const Context& ctx, VkExtent2D extent, VkFormat format,
                           std::span<const std::byte> texels) {
  const PixelFormatInfo& info = pixel_format_info(format);
  check_texel_bytes(extent, info, texels.size());
  if (!ctx.supports_format(format, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT |
                                       VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
    throw Error(std::string("the Vulkan device cannot sample format ") + info.name);
  }
  // TRANSFER_SRC as well, so read_back works on every colour image.
  GpuImage image(ctx, extent, format,
                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                 VK_IMAGE_ASPECT_COLOR_BIT);
  image.upload(texels);
  return image;
}

void GpuImage::upload(std::span<const std::byte> texels) {
  check_texel_bytes(extent_, pixel_format_info(format_), texels.size());
  GpuBuffer staging = GpuBuffer::host_visible(*ctx_, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  staging.write(texels);
  ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
    // Every texel is replaced: the old contents need not be kept (UNDEFINED).
    sync::image_barrier(cmd, image(), VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                        VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.get(), image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    sync::image_barrier(cmd, image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kRestingLayout,
                        VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                        sync::kRestingStages, sync::kRestingReads);
  });
  mark_written();
}

GpuImage GpuImage::texture(const Context& ctx, const FloatImage& image, VkFormat format) {
  const PixelFormatInfo& info = pixel_format_info(format);
  if (image.channels != info.channels) {
    throw Error("a " + std::to_string(image.channels) + "-channel image cannot be uploaded as " +
                info.name + " (" + std::to_string(info.channels) + " channels)");
  }
  std::vector<std::byte> texels(image.pixels.size() * info.bytes_per_channel);
  encode_texels(info, image.pixels, texels);
  return texture(ctx, {image.width, image.height}, format, texels);
}

FloatImage GpuImage::read_back() const {
  if (!has_contents_) throw Error("read_back of an image nothing has been rendered into");
  const PixelFormatInfo& info = pixel_format_info(format_);
  const VkDeviceSize bytes = VkDeviceSize{extent_.width} * extent_.height * info.bytes_per_pixel();
  if (!read_buffer_ || read_buffer_->size() != bytes)
    read_buffer_.emplace(GpuBuffer::host_visible(*ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, /*cached=*/true));
  const GpuBuffer& staging = *read_buffer_;
  ctx_->submit_and_wait([&](VkCommandBuffer cmd) {
    sync::image_barrier(cmd, image(), kRestingLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        sync::kRestingStages, sync::kRestingWrites, VK_PIPELINE_STAGE_TRANSFER_BIT,
                        VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(), 1, &region);
    sync::image_barrier(cmd, image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kRestingLayout,
                        VK_PIPELINE_STAGE_TRANSFER_BIT, 0, sync::kRestingStages,
                        sync::kRestingReads | sync::kRestingWrites);
    VkBufferMemoryBarrier to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    to_host.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.buffer = staging.get();
    to_host.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                         nullptr, 1, &to_host, 0, nullptr);
  });
  FloatImage out(extent_.width, extent_.height, info.channels);
  decode_texels(info, staging.mapped_for_reading().first(bytes), out.pixels);
  return out;
}

}  // namespace stylrun

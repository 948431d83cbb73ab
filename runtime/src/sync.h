#pragma once
// The one synchronisation rule of the runtime: between submitted operations every colour image
// rests in SHADER_READ_ONLY_OPTIMAL (GpuImage::kRestingLayout). An operation that touches an
// image waits for everything that may have touched a resting image before it (render-pass
// colour writes, sampling, copies) and makes its own writes visible to everything that may come
// after. Conservative masks cost nothing measurable for a handful of full-screen passes, and
// they keep each operation correct regardless of what ran before it.
#include <vulkan/vulkan.h>

namespace stylrun::sync {

constexpr VkPipelineStageFlags kRestingStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                                VK_PIPELINE_STAGE_TRANSFER_BIT;
constexpr VkAccessFlags kRestingWrites =
    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
constexpr VkAccessFlags kRestingReads = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                                        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;

inline void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout old_layout,
                          VkImageLayout new_layout, VkPipelineStageFlags src_stages,
                          VkAccessFlags src_access, VkPipelineStageFlags dst_stages,
                          VkAccessFlags dst_access) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = old_layout;
  barrier.newLayout = new_layout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src_stages, dst_stages, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

// Subpass dependencies for a render pass whose colour attachments leave in the resting layout
// and whose depth buffer (if any) is reused by the next render of the same pass.
inline VkSubpassDependency incoming_dependency() {
  VkSubpassDependency d{};
  d.srcSubpass = VK_SUBPASS_EXTERNAL;
  d.dstSubpass = 0;
  d.srcStageMask = kRestingStages | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  d.srcAccessMask = kRestingWrites | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  d.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                   VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                   VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  d.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  return d;
}

inline VkSubpassDependency outgoing_dependency() {
  VkSubpassDependency d{};
  d.srcSubpass = 0;
  d.dstSubpass = VK_SUBPASS_EXTERNAL;
  d.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  d.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  d.dstStageMask = kRestingStages;
  d.dstAccessMask = kRestingReads | kRestingWrites;
  return d;
}

}  // namespace stylrun::sync

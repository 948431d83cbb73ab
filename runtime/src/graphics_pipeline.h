#pragma once
// The small amount of pipeline plumbing shared by the G-buffer and full-screen passes: shader
// modules, single-subpass render passes and graphics pipelines with one set of fixed state.
#include <cstdint>
#include <optional>
#include <utility>
#include <span>
#include <vector>

#include "stylrun/context.h"
#include "stylrun/vk_handle.h"

namespace stylrun {

// Checks the SPIR-V magic number first so a wrong file gives a clear error, not a driver crash.
vk::ShaderModule create_shader_module(const Context& ctx, std::span<const uint32_t> words, const char* what);

// One subpass; colour attachments are cleared, stored and left in GpuImage::kRestingLayout;
// the optional depth buffer is cleared and discarded.
vk::RenderPass create_render_pass(const Context& ctx, std::span<const VkFormat> color_formats,
                                  std::optional<VkFormat> depth_format);

struct PipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule fragment = VK_NULL_HANDLE;
  std::vector<VkVertexInputBindingDescription> vertex_bindings;
  std::vector<VkVertexInputAttributeDescription> vertex_attributes;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  std::optional<VkCompareOp> depth_compare;  // depth test and write when set
  uint32_t color_attachments = 1;
  VkExtent2D extent{};
  bool dynamic_scissor = false;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  // Specialization constants of the fragment shader: (constant_id, 32-bit value).
  std::vector<std::pair<uint32_t, int32_t>> fragment_constants;
};

vk::Pipeline create_graphics_pipeline(const Context& ctx, const PipelineDesc& desc);

vk::Framebuffer create_framebuffer(const Context& ctx, VkRenderPass render_pass,
                                   std::span<const VkImageView> attachments, VkExtent2D extent);

}  // namespace stylrun

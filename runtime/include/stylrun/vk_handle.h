#pragma once
// Move-only owner of one device-level Vulkan handle. Every vkDestroy*/vkFree* function that
// takes (VkDevice, handle, allocator) fits, so one template covers buffers, images, memory,
// pipelines, ... without a wrapper class per type.
#include <utility>

#include <vulkan/vulkan.h>

namespace stylrun {

template <typename T, auto Destroy>
class DeviceHandle {
 public:
  DeviceHandle() = default;
  DeviceHandle(VkDevice device, T handle) : device_(device), handle_(handle) {}
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  DeviceHandle(DeviceHandle&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, T{VK_NULL_HANDLE})) {}
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, T{VK_NULL_HANDLE});
    }
    return *this;
  }
  ~DeviceHandle() { reset(); }

  void reset() {
    if (handle_ != T{VK_NULL_HANDLE}) Destroy(device_, handle_, nullptr);
    handle_ = T{VK_NULL_HANDLE};
  }
  T get() const { return handle_; }
  explicit operator bool() const { return handle_ != T{VK_NULL_HANDLE}; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = T{VK_NULL_HANDLE};
};

namespace vk {
using Buffer = DeviceHandle<VkBuffer, vkDestroyBuffer>;
using CommandPool = DeviceHandle<VkCommandPool, vkDestroyCommandPool>;
using DescriptorPool = DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool>;
using DescriptorSetLayout = DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DeviceMemory = DeviceHandle<VkDeviceMemory, vkFreeMemory>;
using Fence = DeviceHandle<VkFence, vkDestroyFence>;
using Framebuffer = DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;
using Image = DeviceHandle<VkImage, vkDestroyImage>;
using ImageView = DeviceHandle<VkImageView, vkDestroyImageView>;
using Pipeline = DeviceHandle<VkPipeline, vkDestroyPipeline>;
using PipelineLayout = DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout>;
using QueryPool = DeviceHandle<VkQueryPool, vkDestroyQueryPool>;
using RenderPass = DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
using Sampler = DeviceHandle<VkSampler, vkDestroySampler>;
using ShaderModule = DeviceHandle<VkShaderModule, vkDestroyShaderModule>;
}  // namespace vk

}  // namespace stylrun

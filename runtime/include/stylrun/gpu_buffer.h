#pragma once
// A VkBuffer with its own memory allocation. The runtime allocates a handful of resources per
// frame, so one allocation per buffer is simpler than a sub-allocator and costs nothing here.
#include <cstddef>
#include <span>
#include <utility>

#include "stylrun/context.h"
#include "stylrun/vk_handle.h"

namespace stylrun {

class GpuBuffer {
 public:
  // Host-visible and persistently mapped: uniforms, staging and read-back buffers.
  // `cached` prefers HOST_CACHED memory, which makes CPU reads of read-back data fast.
  static GpuBuffer host_visible(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                                bool cached = false);
  // Device-local, filled once from `data` through a staging copy; `consumer_stage` and
  // `consumer_access` say who reads it next (e.g. vertex input) so the copy is made visible.
  static GpuBuffer device_local(const Context& ctx, std::span<const std::byte> data,
                                VkBufferUsageFlags usage, VkPipelineStageFlags consumer_stage,
                                VkAccessFlags consumer_access);

  GpuBuffer(GpuBuffer&& other) noexcept { *this = std::move(other); }
  GpuBuffer& operator=(GpuBuffer&& other) noexcept;

  VkBuffer get() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }

  // Host-visible buffers only: copy in (flushing when the memory is not coherent) / out
  // (invalidating first). Offsets and sizes are in bytes and must lie within the buffer.
  void write(std::span<const std::byte> data, VkDeviceSize offset = 0);
  void read(std::span<std::byte> out, VkDeviceSize offset = 0) const;
  // The whole mapped buffer, invalidated first, to read in place without a copy.
  std::span<const std::byte> mapped_for_reading() const;

 private:
  GpuBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
            VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred);

  const Context* ctx_ = nullptr;
  vk::Buffer buffer_;
  vk::DeviceMemory memory_;
  VkDeviceSize size_ = 0;
  std::byte* mapped_ = nullptr;  // unmapped implicitly when the memory is freed
  bool coherent_ = false;
};

}  // namespace stylrun

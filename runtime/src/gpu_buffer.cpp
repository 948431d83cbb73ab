#include "stylrun/gpu_buffer.h"

#include <cstring>

#include "stylrun/error.h"

namespace stylrun {

GpuBuffer::GpuBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred)
    : ctx_(&ctx), size_(size) {
  if (size == 0) throw Error("cannot create an empty GPU buffer");
  VkDevice dev = ctx.device();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  vk_check(vkCreateBuffer(dev, &info, nullptr, &buffer), "vkCreateBuffer");
  buffer_ = vk::Buffer(dev, buffer);

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(dev, buffer, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, required, preferred);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  vk_check(vkAllocateMemory(dev, &alloc, nullptr, &memory), "vkAllocateMemory");
  memory_ = vk::DeviceMemory(dev, memory);
  vk_check(vkBindBufferMemory(dev, buffer, memory, 0), "vkBindBufferMemory");

  if (required & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
    coherent_ = (ctx.memory_type_flags(alloc.memoryTypeIndex) & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    void* mapped = nullptr;
    vk_check(vkMapMemory(dev, memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
    mapped_ = static_cast<std::byte*>(mapped);
  }
}

GpuBuffer& GpuBuffer::operator=(GpuBuffer&& other) noexcept {
  if (this != &other) {
    ctx_ = other.ctx_;
    buffer_ = std::move(other.buffer_);
    memory_ = std::move(other.memory_);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);  // the moved-from buffer must not write
    coherent_ = other.coherent_;
  }
  return *this;
}

GpuBuffer GpuBuffer::host_visible(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                                  bool cached) {
  const VkMemoryPropertyFlags preferred =
      VK_MEMORY_PROPERTY_HOST_COHERENT_BIT | (cached ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : 0);
  return GpuBuffer(ctx, size, usage, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, preferred);
}

GpuBuffer GpuBuffer::device_local(const Context& ctx, std::span<const std::byte> data,
                                  VkBufferUsageFlags usage, VkPipelineStageFlags consumer_stage,
                                  VkAccessFlags consumer_access) {
  GpuBuffer staging = host_visible(ctx, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  staging.write(data);
  // DEVICE_LOCAL is preferred, not required: it is what discrete GPUs read fastest, while on
  // lavapipe all memory is host memory anyway.
  GpuBuffer buffer(ctx, data.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, 0,
                   VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, data.size()};
    vkCmdCopyBuffer(cmd, staging.get(), buffer.get(), 1, &region);
    VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = consumer_access;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = buffer.get();
    barrier.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, consumer_stage, 0, 0, nullptr, 1,
                         &barrier, 0, nullptr);
  });
  return buffer;
}

void GpuBuffer::write(std::span<const std::byte> data, VkDeviceSize offset) {
  if (!mapped_) throw Error("GpuBuffer::write on a buffer that is not host-visible");
  if (offset > size_ || data.size() > size_ - offset) throw Error("GpuBuffer::write out of range");
  std::memcpy(mapped_ + offset, data.data(), data.size());
  if (!coherent_) {
    // Whole-allocation ranges sidestep nonCoherentAtomSize alignment rules.
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_.get();
    range.size = VK_WHOLE_SIZE;
    vk_check(vkFlushMappedMemoryRanges(ctx_->device(), 1, &range), "vkFlushMappedMemoryRanges");
  }
}

std::span<const std::byte> GpuBuffer::mapped_for_reading() const {
  if (!mapped_) throw Error("GpuBuffer::read on a buffer that is not host-visible");
  if (!coherent_) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_.get();
    range.size = VK_WHOLE_SIZE;
    vk_check(vkInvalidateMappedMemoryRanges(ctx_->device(), 1, &range), "vkInvalidateMappedMemoryRanges");
  }
  return {mapped_, static_cast<size_t>(size_)};
}

void GpuBuffer::read(std::span<std::byte> out, VkDeviceSize offset) const {
  if (offset > size_ || out.size() > size_ - offset) throw Error("GpuBuffer::read out of range");
  const auto mapped = mapped_for_reading();
  std::memcpy(out.data(), mapped.data() + offset, out.size());
}

}  // namespace stylrun

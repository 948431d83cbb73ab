#pragma once
// The Vulkan instance, the chosen physical device, its logical device and one graphics queue.
// Headless by design: no surface, no swapchain; every result is read back to host memory.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "stylrun/vk_handle.h"

namespace stylrun {

struct DeviceInfo {
  uint32_t index = 0;  // position in vkEnumeratePhysicalDevices order
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t api_version = 0;
};

// "cpu", "discrete-gpu", ... for messages and device listings.
const char* device_type_name(VkPhysicalDeviceType type);

// Counts (and prints to stderr, verbatim) every warning or error the validation layer reports.
// Shared so the count can still be read after the Context is gone: leaked objects are only
// reported while the device is being destroyed.
class ValidationLog {
 public:
  void record(const char* message);
  uint64_t count() const { return count_.load(); }

 private:
  std::atomic<uint64_t> count_{0};
};

struct ContextOptions {
  // Which physical device to use:
  //   "" or "cpu"  the first CPU implementation (lavapipe): deterministic, needs no GPU;
  //   "gpu"        the first discrete GPU, else integrated, else virtual;
  //   "N"          the N-th device in enumeration order (see list_devices());
  //   other text   the first device whose name contains it, ignoring case.
  // There is deliberately no silent fallback: reference images depend on the device.
  std::string device;
  // Enable VK_LAYER_KHRONOS_validation with a VK_EXT_debug_utils messenger. Throws when the
  // layer is not installed rather than running unchecked.
  bool validation = false;
  // With `validation`, also enable synchronization validation (missing or wrong barriers).
  bool synchronization_validation = true;
  // Receives the validation messages; the context creates one when null.
  std::shared_ptr<ValidationLog> validation_log;
};

class Context {
 public:
  explicit Context(ContextOptions options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_.get(); }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_.get(); }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const DeviceInfo& device_info() const { return device_info_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits), Mesa 22.3.6 (LLVM 15.0.6)": the device and its driver
  // release (VK_KHR_driver_properties where supported), for reports and golden files.
  std::string driver_description() const;
  const VkPhysicalDeviceProperties& properties() const { return properties_; }

  bool validation_enabled() const { return validation_log_ != nullptr; }
  // Whether synchronization validation could be enabled (it needs VK_EXT_validation_features).
  bool synchronization_validation_enabled() const { return synchronization_validation_; }
  // Validation warnings and errors so far; 0 when validation is off.
  uint64_t validation_message_count() const;
  const std::shared_ptr<ValidationLog>& validation_log() const { return validation_log_; }

  // Whether the graphics queue can write timestamps, and how to convert their ticks.
  bool timestamps_supported() const { return timestamp_valid_bits_ != 0; }
  uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }
  double timestamp_period_ns() const { return properties_.limits.timestampPeriod; }

  // A memory type index allowed by `type_bits` having all `required` flags, preferring one that
  // also has `preferred`. Throws when none fits.
  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                            VkMemoryPropertyFlags preferred = 0) const;
  VkMemoryPropertyFlags memory_type_flags(uint32_t index) const {
    return memory_properties_.memoryTypes[index].propertyFlags;
  }
  bool supports_format(VkFormat format, VkFormatFeatureFlags features) const;
  // The depth-test attachment format: D32_SFLOAT when supported (it is on lavapipe and on
  // nearly all desktop GPUs), else X8_D24, else the always-supported D16.
  VkFormat depth_format() const { return depth_format_; }

  // Records commands with `record`, submits them and blocks until the GPU has finished.
  // The runtime renders one offline frame at a time, so synchronous submission keeps resource
  // lifetimes trivial; barriers inside the recorded commands still order the GPU work.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

 private:
  struct InstanceDeleter {
    void operator()(VkInstance instance) const { vkDestroyInstance(instance, nullptr); }
  };
  struct DeviceDeleter {
    void operator()(VkDevice device) const;
  };
  class Messenger;

  // Declaration order is destruction order reversed: the command pool dies before the device,
  // the messenger outlives the device (so its leak report is counted), the instance goes last.
  std::shared_ptr<ValidationLog> validation_log_;
  std::unique_ptr<VkInstance_T, InstanceDeleter> instance_;
  std::unique_ptr<Messenger> messenger_;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  DeviceInfo device_info_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::unique_ptr<VkDevice_T, DeviceDeleter> device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  uint32_t timestamp_valid_bits_ = 0;
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
  bool synchronization_validation_ = false;
  vk::CommandPool command_pool_;
};

// The devices a Context could use (creates a short-lived instance), for `stylrun --devices`.
std::vector<DeviceInfo> list_devices();

}  // namespace stylrun

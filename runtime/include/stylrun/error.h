#pragma once
// Every runtime failure surfaces as a stylrun::Error so a CLI can print one line and exit
// instead of crashing; Vulkan failures additionally carry the VkResult.
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace stylrun {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VulkanError : public Error {
 public:
  VulkanError(const std::string& call, VkResult result);
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc.; the loader ships no string helper in Debian 12.
const char* vk_result_name(VkResult result);

// Throws VulkanError naming `call` unless `result` is VK_SUCCESS. Non-error success codes
// (VK_INCOMPLETE, VK_TIMEOUT, ...) are treated as failures too: no caller here expects them.
inline void vk_check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw VulkanError(call, result);
}

}  // namespace stylrun

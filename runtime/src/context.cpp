#include "stylrun/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <limits>

#include "stylrun/error.h"

namespace stylrun {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
// 1.1 is the floor (vkEnumerateInstanceVersion, maintenance1..3 in core); nothing here needs
// 1.2+, so any driver Debian 12 ships, lavapipe included, qualifies.
constexpr uint32_t kApiVersion = VK_API_VERSION_1_1;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string version_string(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
         "." + std::to_string(VK_API_VERSION_PATCH(v));
}

bool has_layer(const char* name) {
  uint32_t count = 0;
  vk_check(vkEnumerateInstanceLayerProperties(&count, nullptr), "vkEnumerateInstanceLayerProperties");
  std::vector<VkLayerProperties> layers(count);
  vk_check(vkEnumerateInstanceLayerProperties(&count, layers.data()),
           "vkEnumerateInstanceLayerProperties");
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool has_instance_extension(const char* layer, const char* name) {
  uint32_t count = 0;
  vk_check(vkEnumerateInstanceExtensionProperties(layer, &count, nullptr),
           "vkEnumerateInstanceExtensionProperties");
  std::vector<VkExtensionProperties> extensions(count);
  vk_check(vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()),
           "vkEnumerateInstanceExtensionProperties");
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                VkDebugUtilsMessageTypeFlagsEXT,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                void* user) {
  static_cast<ValidationLog*>(user)->record(data->pMessage);
  return VK_FALSE;  // the spec requires VK_FALSE: never abort the call that triggered it
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  // Info and verbose messages are the loader narrating its search paths: not problems.
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = on_debug_message;
  info.pUserData = log;
  return info;
}

std::vector<VkPhysicalDevice> enumerate_physical_devices(VkInstance instance) {
  uint32_t count = 0;
  vk_check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  vk_check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(count);
  return devices;
}

DeviceInfo describe(VkPhysicalDevice device, uint32_t index) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(device, &props);
  return DeviceInfo{index, props.deviceName, props.deviceType, props.apiVersion};
}

std::string device_list_text(const std::vector<DeviceInfo>& infos) {
  std::string text;
  for (const DeviceInfo& d : infos) {
    text += "\n  " + std::to_string(d.index) + ": " + d.name + " (" + device_type_name(d.type) +
            ", Vulkan " + version_string(d.api_version) + ")";
  }
  return text.empty() ? std::string("\n  (none)") : text;
}

// Resolves ContextOptions::device against the enumerated devices; see context.h for the syntax.
uint32_t select_device(const std::string& selector, const std::vector<DeviceInfo>& infos) {
  const std::string want = lower(selector);
  auto first_of = [&](VkPhysicalDeviceType type) -> const DeviceInfo* {
    for (const DeviceInfo& d : infos)
      if (d.type == type) return &d;
    return nullptr;
  };
  const DeviceInfo* found = nullptr;
  std::string what;
  if (want.empty() || want == "cpu") {
    found = first_of(VK_PHYSICAL_DEVICE_TYPE_CPU);
    what = "a CPU Vulkan device (lavapipe, Debian package mesa-vulkan-drivers)";
  } else if (want == "gpu") {
    for (VkPhysicalDeviceType type : {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU,
                                      VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU,
                                      VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU}) {
      if ((found = first_of(type))) break;
    }
    what = "a GPU";
  } else if (std::all_of(want.begin(), want.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const unsigned long index = want.size() > 9 ? std::numeric_limits<unsigned long>::max()
                                                : std::stoul(want);
    if (index < infos.size()) found = &infos[index];
    what = "device index " + want;
  } else {
    for (const DeviceInfo& d : infos) {
      if (lower(d.name).find(want) != std::string::npos) {
        found = &d;
        break;
      }
    }
    what = "a device whose name contains \"" + selector + "\"";
  }
  if (!found) throw Error("no Vulkan device matches: wanted " + what + "; available:" + device_list_text(infos));
  return found->index;
}

std::vector<const char*> requested_layers(bool validation) {
  if (!validation) return {};
  if (!has_layer(kValidationLayer)) {
    throw Error(std::string("validation was requested but the Vulkan layer ") + kValidationLayer +
                " is not installed (Debian package vulkan-validationlayers)");
  }
  return {kValidationLayer};
}

// vkCreateInstance with the messages the loader's bare error codes leave out.
VkInstance create_instance(const VkInstanceCreateInfo& info) {
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult result = vkCreateInstance(&info, nullptr, &instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
    throw Error("no Vulkan driver is installed (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER); "
                "for the CPU device install mesa-vulkan-drivers");
  }
  vk_check(result, "vkCreateInstance");
  return instance;
}

}  // namespace

const char* device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

void ValidationLog::record(const char* message) {
  std::fprintf(stderr, "%s\n", message);
  count_.fetch_add(1);
}

// Owns the VkDebugUtilsMessengerEXT; the entry points are extension functions, so they are
// looked up through the instance rather than linked.
class Context::Messenger {
 public:
  Messenger(VkInstance instance, const VkDebugUtilsMessengerCreateInfoEXT& info) : instance_(instance) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    destroy_ = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (!create || !destroy_) throw Error("VK_EXT_debug_utils is enabled but its functions are missing");
    vk_check(create(instance, &info, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  }
  ~Messenger() { destroy_(instance_, messenger_, nullptr); }
  Messenger(const Messenger&) = delete;
  Messenger& operator=(const Messenger&) = delete;

 private:
  VkInstance instance_;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_ = nullptr;
};

void Context::DeviceDeleter::operator()(VkDevice device) const {
  // Destruction must not race GPU work; errors here cannot be reported from a destructor.
  vkDeviceWaitIdle(device);
  vkDestroyDevice(device, nullptr);
}

Context::Context(ContextOptions options) {
  uint32_t loader_version = VK_API_VERSION_1_0;
  vk_check(vkEnumerateInstanceVersion(&loader_version), "vkEnumerateInstanceVersion");
  if (loader_version < kApiVersion) {
    throw Error("the Vulkan loader supports only Vulkan " + version_string(loader_version) +
                "; stylrun needs " + version_string(kApiVersion));
  }

  const std::vector<const char*> layers = requested_layers(options.validation);
  std::vector<const char*> extensions;
  VkDebugUtilsMessengerCreateInfoEXT debug_info{};
  const VkValidationFeatureEnableEXT sync_validation =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  const void* instance_next = nullptr;
  if (options.validation) {
    validation_log_ = options.validation_log ? options.validation_log : std::make_shared<ValidationLog>();
    if (!has_instance_extension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
        !has_instance_extension(kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME)) {
      throw Error("validation needs the instance extension VK_EXT_debug_utils, which is missing");
    }
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    // Chained into instance creation so that vkCreateInstance/vkDestroyInstance are checked too.
    debug_info = messenger_info(validation_log_.get());
    instance_next = &debug_info;
    if (options.synchronization_validation &&
        has_instance_extension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      features.enabledValidationFeatureCount = 1;
      features.pEnabledValidationFeatures = &sync_validation;
      features.pNext = &debug_info;
      instance_next = &features;
      synchronization_validation_ = true;
    }
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "stylrun";
  app.pEngineName = "stylc";
  app.apiVersion = kApiVersion;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pNext = instance_next;
  instance_info.pApplicationInfo = &app;
  instance_info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  instance_info.ppEnabledLayerNames = layers.data();
  instance_info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  instance_info.ppEnabledExtensionNames = extensions.data();
  instance_.reset(create_instance(instance_info));
  if (options.validation) messenger_ = std::make_unique<Messenger>(instance_.get(), debug_info);

  const std::vector<VkPhysicalDevice> devices = enumerate_physical_devices(instance_.get());
  std::vector<DeviceInfo> infos;
  for (uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
  if (devices.empty()) {
    throw Error("no Vulkan device found; for the CPU device install mesa-vulkan-drivers (lavapipe)");
  }
  const uint32_t chosen = select_device(options.device, infos);
  physical_device_ = devices[chosen];
  device_info_ = infos[chosen];
  vkGetPhysicalDeviceProperties(physical_device_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
  if (properties_.apiVersion < kApiVersion) {
    throw Error("Vulkan device \"" + device_info_.name + "\" supports only Vulkan " +
                version_string(properties_.apiVersion) + "; stylrun needs " + version_string(kApiVersion));
  }

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, families.data());
  auto graphics = std::find_if(families.begin(), families.end(), [](const VkQueueFamilyProperties& f) {
    return (f.queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
  });
  if (graphics == families.end()) throw Error("Vulkan device \"" + device_info_.name + "\" has no graphics queue");
  queue_family_ = static_cast<uint32_t>(graphics - families.begin());
  timestamp_valid_bits_ = graphics->timestampValidBits;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_create{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_create.queueCreateInfoCount = 1;
  device_create.pQueueCreateInfos = &queue_info;
  VkDevice device = VK_NULL_HANDLE;
  vk_check(vkCreateDevice(physical_device_, &device_create, nullptr, &device), "vkCreateDevice");
  device_.reset(device);
  vkGetDeviceQueue(device, queue_family_, 0, &queue_);

  for (VkFormat candidate : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM}) {
    if (supports_format(candidate, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) {
      depth_format_ = candidate;
      break;
    }
  }
  if (depth_format_ == VK_FORMAT_UNDEFINED) throw Error("Vulkan device has no depth attachment format");

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;  // every command buffer is one-shot
  pool_info.queueFamilyIndex = queue_family_;
  VkCommandPool pool = VK_NULL_HANDLE;
  vk_check(vkCreateCommandPool(device, &pool_info, nullptr, &pool), "vkCreateCommandPool");
  command_pool_ = vk::CommandPool(device, pool);
}

Context::~Context() {
  // Members die in reverse order, but the pool must go before the device it belongs to.
  command_pool_.reset();
}

uint64_t Context::validation_message_count() const {
  return validation_log_ ? validation_log_->count() : 0;
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                   VkMemoryPropertyFlags preferred) const {
  int fallback = -1;
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback < 0) fallback = static_cast<int>(i);
  }
  if (fallback < 0) throw Error("Vulkan device has no memory type with the required properties");
  return static_cast<uint32_t>(fallback);
}

bool Context::supports_format(VkFormat format, VkFormatFeatureFlags features) const {
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(physical_device_, format, &props);
  return (props.optimalTilingFeatures & features) == features;
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  VkDevice dev = device();
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  vk_check(vkAllocateCommandBuffers(dev, &alloc, &cmd), "vkAllocateCommandBuffers");
  // Frees the command buffer on every path, including a throwing `record`.
  struct Release {
    VkDevice dev;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    ~Release() { vkFreeCommandBuffers(dev, pool, 1, &cmd); }
  } release{dev, command_pool_.get(), cmd};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  record(cmd);
  vk_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence_handle = VK_NULL_HANDLE;
  vk_check(vkCreateFence(dev, &fence_info, nullptr, &fence_handle), "vkCreateFence");
  vk::Fence fence(dev, fence_handle);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  vk_check(vkQueueSubmit(queue_, 1, &submit, fence.get()), "vkQueueSubmit");
  // No timeout: an offline render of a large mesh on the CPU device may legitimately take long,
  // and a hung device is reported as VK_ERROR_DEVICE_LOST.
  vk_check(vkWaitForFences(dev, 1, &fence_handle, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

std::string Context::driver_description() const {
  std::string out = device_info_.name;
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &count, extensions.data());
  for (const auto& e : extensions) {
    if (std::string(e.extensionName) != VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME) continue;
    VkPhysicalDeviceDriverPropertiesKHR driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES_KHR};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(physical_device_, &props);
    return out + ", " + driver.driverInfo;
  }
  return out;
}

std::vector<DeviceInfo> list_devices() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "stylrun";
  app.apiVersion = kApiVersion;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  std::unique_ptr<VkInstance_T, void (*)(VkInstance)> instance(
      create_instance(info), [](VkInstance i) { vkDestroyInstance(i, nullptr); });
  const std::vector<VkPhysicalDevice> devices = enumerate_physical_devices(instance.get());
  std::vector<DeviceInfo> infos;
  for (uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
  return infos;
}

}  // namespace stylrun

#include <cstdlib>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "stylrun/error.h"
#include "stylrun/fullscreen_pass.h"
#include "stylrun/gbuffer.h"
#include "stylrun/gpu_buffer.h"
#include "stylrun/gpu_image.h"
#include "stylrun_shaders/test_chain_frag.h"
#include "stylrun_shaders/test_style_frag.h"
#include "test_support.h"

namespace stylrun {
namespace {

using test::gpu;

// Sets an environment variable for one scope; the loader re-reads it at vkCreateInstance.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no stylrun::Error thrown)";
}

TEST(Context, DefaultsToTheCpuDeviceWithValidation) {
  const Context& ctx = gpu();
  EXPECT_EQ(ctx.device_info().type, VK_PHYSICAL_DEVICE_TYPE_CPU) << ctx.device_info().name;
  EXPECT_TRUE(ctx.validation_enabled());
  EXPECT_TRUE(ctx.timestamps_supported());
  EXPECT_TRUE(ctx.synchronization_validation_enabled());
  EXPECT_NE(ctx.depth_format(), VK_FORMAT_UNDEFINED);
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}

TEST(Context, ListsDevices) {
  const auto devices = list_devices();
  ASSERT_FALSE(devices.empty());
  bool has_cpu = false;
  for (const DeviceInfo& d : devices) has_cpu |= d.type == VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_TRUE(has_cpu);
}

TEST(Context, SelectsByIndexAndByName) {
  const auto devices = list_devices();
  ContextOptions by_index;
  by_index.device = std::to_string(devices.back().index);
  EXPECT_EQ(Context(by_index).device_info().name, devices.back().name);
  ContextOptions by_name;
  by_name.device = "LLVMPIPE";  // case-insensitive substring of "llvmpipe (LLVM ...)"
  EXPECT_EQ(Context(by_name).device_info().type, VK_PHYSICAL_DEVICE_TYPE_CPU);
}

TEST(Context, UnknownDeviceIsAClearError) {
  ContextOptions options;
  options.device = "no-such-gpu-anywhere";
  const std::string message = error_of([&] { Context ctx(options); });
  EXPECT_NE(message.find("no Vulkan device matches"), std::string::npos) << message;
  EXPECT_NE(message.find("llvmpipe"), std::string::npos) << "the message should list devices: " << message;
  options.device = "99";
  EXPECT_NE(error_of([&] { Context ctx(options); }).find("device index 99"), std::string::npos);
}

TEST(Context, MissingValidationLayerIsAClearError) {
  test::TempDir empty;
  // VK_LAYER_PATH replaces the loader's explicit-layer search path.
  ScopedEnv layers("VK_LAYER_PATH", empty.path().string());
  ContextOptions options;
  options.validation = true;
  const std::string message = error_of([&] { Context ctx(options); });
  EXPECT_NE(message.find("VK_LAYER_KHRONOS_validation is not installed"), std::string::npos) << message;
}

TEST(Context, NoDriverIsAClearError) {
  ScopedEnv drivers("VK_DRIVER_FILES", "/nonexistent/stylrun_icd.json");
  ScopedEnv legacy("VK_ICD_FILENAMES", "/nonexistent/stylrun_icd.json");
  const std::string message = error_of([] { Context ctx; });
  EXPECT_TRUE(message.find("no Vulkan driver") != std::string::npos ||
              message.find("no Vulkan device") != std::string::npos)
      << message;
}

// The validation counter must be able to fail: a deliberately leaked buffer is reported when
// the device is destroyed, which is why the log outlives the context.
TEST(Context, CountsValidationMessagesIncludingLeaks) {
  auto log = std::make_shared<ValidationLog>();
  {
    ContextOptions options;
    options.validation = true;
    options.validation_log = log;
    Context ctx(options);
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 64;
    info.usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    VkBuffer leaked = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateBuffer(ctx.device(), &info, nullptr, &leaked), VK_SUCCESS);
    EXPECT_EQ(log->count(), 0u);
  }
  EXPECT_GT(log->count(), 0u);
}

// Synchronization validation is on, and it would notice a missing barrier: two unordered
// copies into the same buffer are a write-after-write hazard.
TEST(Context, SynchronizationValidationCatchesMissingBarriers) {
  auto log = std::make_shared<ValidationLog>();
  ContextOptions options;
  options.validation = true;
  options.validation_log = log;
  Context ctx(options);
  GpuBuffer a = GpuBuffer::host_visible(ctx, 256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  GpuBuffer b = GpuBuffer::host_visible(ctx, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, 256};
    vkCmdCopyBuffer(cmd, a.get(), b.get(), 1, &region);
    vkCmdCopyBuffer(cmd, a.get(), b.get(), 1, &region);
  });
  EXPECT_GT(log->count(), 0u);
}

// A full frame (mesh upload, G-buffer, texture, two chained passes, read-backs) leaves nothing
// behind: any undestroyed object would be reported while the context is torn down.
TEST(Context, AFullFrameLeaksNothing) {
  auto log = std::make_shared<ValidationLog>();
  {
    ContextOptions options;
    options.validation = true;
    options.validation_log = log;
    Context ctx(options);
    const GpuMesh mesh(ctx, make_builtin("sphere"));
    GBuffer gbuffer(ctx, GBufferChannels::all(), {16, 16});
    gbuffer.render(mesh, orbit_camera({}, {glm::vec3(0.0f), 1.0f}, 1.0f));
    const FloatImage atlas(4, 2, 4, 0.5f);
    const GpuImage texture = GpuImage::texture(ctx, atlas, VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_EQ(texture.read_back().at(3, 1, 2), 128.0f / 255.0f);
    FullscreenPassDesc style;
    style.fragment_spirv.assign(std::begin(test_style_frag), std::end(test_style_frag));
    style.bindings = {UniformBinding{0, std::vector<std::byte>(32)},
                      ImageBinding{1, &gbuffer.image(GBufferChannel::normal)}, ImageBinding{2, &texture}};
    style.extent = {16, 16};
    FullscreenPass first(ctx, style);
    FullscreenPassDesc chain;
    chain.fragment_spirv.assign(std::begin(test_chain_frag), std::end(test_chain_frag));
    chain.bindings = {UniformBinding{0, std::vector<std::byte>(16)}, ImageBinding{1, &first.output()}};
    chain.outputs = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R32G32B32A32_SFLOAT};
    chain.extent = {16, 16};
    FullscreenPass second(ctx, chain);
    EXPECT_TRUE(first.run().has_value());
    EXPECT_TRUE(second.run(VkRect2D{{4, 4}, {8, 8}}).has_value());
    (void)second.read_back(1);
    (void)gbuffer.read_back(GBufferChannel::position);
  }
  EXPECT_EQ(log->count(), 0u);
}

}  // namespace
}  // namespace stylrun

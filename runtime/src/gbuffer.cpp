#include "stylrun/gbuffer.h"

#include <bit>
#include <cmath>

#include "gbuffer_shaders.h"
#include "graphics_pipeline.h"
#include "stylrun/error.h"
#include "stylrun/gpu_timer.h"

namespace stylrun {
namespace {

constexpr const char* kChannelNames[kGBufferChannelCount] = {"normal", "depth", "position", "tangent", "mean_curvature",
                                                                  "back_depth"};
constexpr VkFormat kChannelFormats[kGBufferChannelCount] = {
    VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT,
    VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32_SFLOAT};

// Channels drawn by the front-face pass; back_depth has its own pass.
constexpr uint32_t kFrontMask = 0b011111;
constexpr uint32_t kDepthOnlyMask = 1u << static_cast<uint32_t>(GBufferChannel::depth);

// Vertex inputs: one binding per attribute, binding number = shader location.
constexpr uint32_t kPositionBinding = 0, kNormalBinding = 1, kTangentBinding = 2, kCurvatureBinding = 3;

struct PushConstants {
  glm::mat4 view_projection;
  glm::mat4 view;
};
static_assert(sizeof(PushConstants) == 128, "128 bytes is the guaranteed maxPushConstantsSize");

}  // namespace

const char* channel_name(GBufferChannel channel) { return kChannelNames[static_cast<uint32_t>(channel)]; }

GBufferChannel parse_channel(std::string_view name) {
  std::string known;
  for (uint32_t i = 0; i < kGBufferChannelCount; ++i) {
    if (name == kChannelNames[i]) return static_cast<GBufferChannel>(i);
    known += (i ? ", " : "") + std::string(kChannelNames[i]);
  }
  throw Error("unknown G-buffer channel \"" + std::string(name) + "\" (known: " + known + ")");
}

VkFormat channel_format(GBufferChannel channel) { return kChannelFormats[static_cast<uint32_t>(channel)]; }

GBufferChannels::GBufferChannels(std::initializer_list<GBufferChannel> channels) {
  for (GBufferChannel c : channels) insert(c);
}

GBufferChannels GBufferChannels::all() {
  GBufferChannels set;
  for (uint32_t i = 0; i < kGBufferChannelCount; ++i) set.insert(static_cast<GBufferChannel>(i));
  return set;
}

GBufferChannels GBufferChannels::parse(const std::vector<std::string>& names) {
  GBufferChannels set;
  for (const std::string& name : names) set.insert(parse_channel(name));
  return set;
}

size_t GBufferChannels::size() const { return static_cast<size_t>(std::popcount(bits_)); }

std::vector<GBufferChannel> GBufferChannels::list() const {
  std::vector<GBufferChannel> out;
  for (uint32_t i = 0; i < kGBufferChannelCount; ++i)
    if (bits_ & (1u << i)) out.push_back(static_cast<GBufferChannel>(i));
  return out;
}

// One rasterisation of the mesh into some colour images plus a private depth-test buffer.
struct GBuffer::RasterPass {
  uint32_t mask = 0;  // variant: which of normal/depth/position/tangent its shader writes
  float clear_depth = 1.0f;
  uint32_t color_count = 0;
  GpuImage depth;
  vk::RenderPass render_pass;
  vk::PipelineLayout layout;
  vk::Pipeline pipeline;
  vk::Framebuffer framebuffer;

  bool reads(GBufferChannel c) const { return (mask & (1u << static_cast<uint32_t>(c))) != 0; }

  RasterPass(const Context& ctx, VkExtent2D extent, uint32_t variant_mask, std::vector<const GpuImage*> targets,
             VkCullModeFlags cull, VkCompareOp compare, float clear)
      : mask(variant_mask),
        clear_depth(clear),
        color_count(static_cast<uint32_t>(targets.size())),
        depth(GpuImage::depth_buffer(ctx, extent, ctx.depth_format())) {
    std::vector<VkFormat> formats;
    std::vector<VkImageView> views;
    for (const GpuImage* target : targets) {
      formats.push_back(target->format());
      views.push_back(target->view());
    }
    render_pass = create_render_pass(ctx, formats, ctx.depth_format());
    views.push_back(depth.view());
    framebuffer = create_framebuffer(ctx, render_pass.get(), views, extent);

    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(PushConstants)};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
    VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
    vk_check(vkCreatePipelineLayout(ctx.device(), &layout_info, nullptr, &pipeline_layout), "vkCreatePipelineLayout");
    layout = vk::PipelineLayout(ctx.device(), pipeline_layout);

    const GBufferShaders shaders = gbuffer_shaders(mask);
    const vk::ShaderModule vert = create_shader_module(ctx, shaders.vertex, "G-buffer vertex shader");
    const vk::ShaderModule frag = create_shader_module(ctx, shaders.fragment, "G-buffer fragment shader");
    PipelineDesc desc;
    desc.vertex = vert.get();
    desc.fragment = frag.get();
    desc.vertex_bindings.push_back({kPositionBinding, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX});
    desc.vertex_attributes.push_back({0, kPositionBinding, VK_FORMAT_R32G32B32_SFLOAT, 0});
    if (reads(GBufferChannel::normal)) {
      desc.vertex_bindings.push_back({kNormalBinding, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX});
      desc.vertex_attributes.push_back({1, kNormalBinding, VK_FORMAT_R32G32B32_SFLOAT, 0});
    }
    if (reads(GBufferChannel::tangent)) {
      desc.vertex_bindings.push_back({kTangentBinding, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX});
      desc.vertex_attributes.push_back({2, kTangentBinding, VK_FORMAT_R32G32B32A32_SFLOAT, 0});
    }
    if (reads(GBufferChannel::mean_curvature)) {
      desc.vertex_bindings.push_back({kCurvatureBinding, sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX});
      desc.vertex_attributes.push_back({3, kCurvatureBinding, VK_FORMAT_R32_SFLOAT, 0});
    }
    desc.cull = cull;
    desc.depth_compare = compare;
    desc.color_attachments = color_count;
    desc.extent = extent;
    desc.render_pass = render_pass.get();
    desc.layout = layout.get();
    pipeline = create_graphics_pipeline(ctx, desc);
  }

  void record(VkCommandBuffer cmd, VkExtent2D extent, const GpuMesh& mesh, const PushConstants& transforms) const {
    std::vector<VkClearValue> clears(color_count);  // zero = background in every channel
    VkClearValue depth_clear{};
    depth_clear.depthStencil = {clear_depth, 0};
    clears.push_back(depth_clear);
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass.get();
    begin.framebuffer = framebuffer.get();
    begin.renderArea = {{0, 0}, extent};
    begin.clearValueCount = static_cast<uint32_t>(clears.size());
    begin.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
    vkCmdPushConstants(cmd, layout.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(transforms), &transforms);
    const VkDeviceSize zero = 0;
    const VkBuffer positions = mesh.positions(), normals = mesh.normals(), tangents = mesh.tangents(),
                   curvatures = mesh.mean_curvatures();
    vkCmdBindVertexBuffers(cmd, kPositionBinding, 1, &positions, &zero);
    if (reads(GBufferChannel::normal)) vkCmdBindVertexBuffers(cmd, kNormalBinding, 1, &normals, &zero);
    if (reads(GBufferChannel::tangent)) vkCmdBindVertexBuffers(cmd, kTangentBinding, 1, &tangents, &zero);
    if (reads(GBufferChannel::mean_curvature)) vkCmdBindVertexBuffers(cmd, kCurvatureBinding, 1, &curvatures, &zero);
    vkCmdBindIndexBuffer(cmd, mesh.indices(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, mesh.index_count(), 1, 0, 0, 0);
    vkCmdEndRenderPass(cmd);
  }
};

GBuffer::GBuffer(const Context& ctx, GBufferChannels channels, VkExtent2D extent, GBufferPrecision precision)
    : ctx_(ctx), channels_(channels), extent_(extent) {
  if (channels.empty()) throw Error("a G-buffer needs at least one channel");
  for (GBufferChannel c : channels.list()) {
    const bool vector = c == GBufferChannel::normal || c == GBufferChannel::tangent;
    const VkFormat format = precision == GBufferPrecision::float32 && vector ? VK_FORMAT_R32G32B32A32_SFLOAT : channel_format(c);
    images_[static_cast<uint32_t>(c)].emplace(GpuImage::render_target(ctx, extent, format));
  }
  const uint32_t front_mask = channels.bits() & kFrontMask;
  if (front_mask != 0) {
    std::vector<const GpuImage*> targets;  // attachment order = channel order = shader locations
    for (GBufferChannel c : channels.list())
      if (c != GBufferChannel::back_depth) targets.push_back(&image(c));
    front_ = std::make_unique<RasterPass>(ctx, extent, front_mask, targets, VK_CULL_MODE_BACK_BIT,
                                          VK_COMPARE_OP_LESS, 1.0f);
  }
  if (channels.contains(GBufferChannel::back_depth)) {
    // The depth-only variant writes linear depth; culling front faces and keeping the largest
    // depth leaves the farthest back face.
    back_ = std::make_unique<RasterPass>(ctx, extent, kDepthOnlyMask,
                                         std::vector<const GpuImage*>{&image(GBufferChannel::back_depth)},
                                         VK_CULL_MODE_FRONT_BIT, VK_COMPARE_OP_GREATER, 0.0f);
  }
}

GBuffer::~GBuffer() = default;

std::optional<double> GBuffer::render(const GpuMesh& mesh, const Camera& camera) {
  const float aspect = static_cast<float>(extent_.width) / static_cast<float>(extent_.height);
  if (std::abs(camera.aspect - aspect) > 1e-4f * aspect) {
    throw Error("camera aspect " + std::to_string(camera.aspect) + " does not match the G-buffer's " +
                std::to_string(extent_.width) + "x" + std::to_string(extent_.height));
  }
  const PushConstants transforms{camera.projection * camera.view, camera.view};
  GpuTimer timer(ctx_);
  ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.begin(cmd);
    if (front_) front_->record(cmd, extent_, mesh, transforms);
    if (back_) back_->record(cmd, extent_, mesh, transforms);
    timer.end(cmd);
  });
  for (auto& img : images_)
    if (img) img->mark_written();
  return timer.milliseconds();
}

const GpuImage& GBuffer::image(GBufferChannel channel) const {
  const auto& img = images_[static_cast<uint32_t>(channel)];
  if (!img) throw Error(std::string("G-buffer channel \"") + channel_name(channel) + "\" was not requested");
  return *img;
}

uint32_t GBuffer::color_attachment_count() const {
  return (front_ ? front_->color_count : 0) + (back_ ? back_->color_count : 0);
}

uint32_t GBuffer::depth_buffer_count() const { return (front_ ? 1u : 0u) + (back_ ? 1u : 0u); }

}  // namespace stylrun

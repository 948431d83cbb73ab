#include "stylrun/fullscreen_pass.h"

#include <algorithm>
#include <iterator>
#include <set>
#include <utility>

#include "graphics_pipeline.h"
#include "stylrun/error.h"
#include "stylrun/gpu_timer.h"
#include "stylrun_shaders/fullscreen_vert.h"

namespace stylrun {

struct FullscreenPass::Slot {
  uint32_t binding = 0;
  std::optional<GpuBuffer> buffer;  // uniform slots
  const GpuImage* image = nullptr;  // image slots
  bool is_uniform() const { return buffer.has_value(); }
};

namespace {

#include "stylrun_shaders/forward_variants.inc"

// Varying bits (docs/forward.md): what each needs of the mesh.
constexpr uint32_t kNormalVarying = 1u << 0, kTangentVarying = 1u << 1, kCurvatureVarying = 1u << 4;

uint32_t binding_of(const PassBinding& b) {
  return std::visit([](const auto& x) { return x.binding; }, b);
}

}  // namespace

FullscreenPass::FullscreenPass(const Context& ctx, const FullscreenPassDesc& desc)
    : ctx_(ctx), name_(desc.name), extent_(desc.extent), mesh_pass_(desc.mesh) {
  VkDevice dev = ctx.device();
  if (desc.outputs.empty()) throw Error(name_ + ": a pass needs at least one output");
  if (desc.outputs.size() > ctx.properties().limits.maxColorAttachments) {
    throw Error(name_ + ": more outputs than the device's maxColorAttachments");
  }
  for (VkFormat format : desc.outputs) outputs_.push_back(GpuImage::render_target(ctx, extent_, format));

  // --- bindings -> descriptor set layout, uniform buffers
  std::set<uint32_t> seen;
  std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
  uint32_t uniform_count = 0, image_count = 0;
  for (const PassBinding& b : desc.bindings) {
    const uint32_t number = binding_of(b);
    if (!seen.insert(number).second) throw Error(name_ + ": binding " + std::to_string(number) + " is given twice");
    Slot slot;
    slot.binding = number;
    VkDescriptorSetLayoutBinding lb{};
    lb.binding = number;
    lb.descriptorCount = 1;
    lb.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    if (const auto* u = std::get_if<UniformBinding>(&b)) {
      if (u->data.empty()) throw Error(name_ + ": uniform binding " + std::to_string(number) + " has no data");
      if (u->data.size() > ctx.properties().limits.maxUniformBufferRange) {
        throw Error(name_ + ": uniform binding " + std::to_string(number) + " exceeds maxUniformBufferRange");
      }
      slot.buffer.emplace(GpuBuffer::host_visible(ctx, u->data.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
      slot.buffer->write(u->data);
      lb.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      ++uniform_count;
    } else {
      const auto& img = std::get<ImageBinding>(b);
      if (!img.image) throw Error(name_ + ": image binding " + std::to_string(number) + " has no image");
      slot.image = img.image;
      lb.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      ++image_count;
    }
    layout_bindings.push_back(lb);
    slots_.push_back(std::move(slot));
  }

  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  // Shaders read with texelFetch, which ignores filtering; nearest + clamp keeps any
  // accidental texture() call from blending neighbours or wrapping around the edge.
  sampler_info.magFilter = VK_FILTER_NEAREST;
  sampler_info.minFilter = VK_FILTER_NEAREST;
  sampler_info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler_info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler_info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler_info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler_info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  vk_check(vkCreateSampler(dev, &sampler_info, nullptr, &sampler), "vkCreateSampler");
  sampler_ = vk::Sampler(dev, sampler);

  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = static_cast<uint32_t>(layout_bindings.size());
  set_info.pBindings = layout_bindings.data();
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  vk_check(vkCreateDescriptorSetLayout(dev, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
  set_layout_ = vk::DescriptorSetLayout(dev, set_layout);

  std::vector<VkDescriptorPoolSize> pool_sizes;
  if (uniform_count) pool_sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniform_count});
  if (image_count) pool_sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, image_count});
  if (!pool_sizes.empty()) {
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = static_cast<uint32_t>(pool_sizes.size());
    pool_info.pPoolSizes = pool_sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vk_check(vkCreateDescriptorPool(dev, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
    descriptor_pool_ = vk::DescriptorPool(dev, pool);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &set_layout;
    vk_check(vkAllocateDescriptorSets(dev, &alloc, &set_), "vkAllocateDescriptorSets");
    for (const Slot& s : slots_) {
      if (s.is_uniform()) {
        const VkDescriptorBufferInfo info{s.buffer->get(), 0, VK_WHOLE_SIZE};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set_;
        write.dstBinding = s.binding;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        write.pBufferInfo = &info;
        vkUpdateDescriptorSets(dev, 1, &write, 0, nullptr);
      } else {
        write_image_descriptor(s);
      }
    }
  }

  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(MeshTransforms)};
  if (mesh_pass_) {
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
  }
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  vk_check(vkCreatePipelineLayout(dev, &layout_info, nullptr, &pipeline_layout), "vkCreatePipelineLayout");
  layout_ = vk::PipelineLayout(dev, pipeline_layout);

  std::optional<VkFormat> depth_format;
  if (mesh_pass_) {
    depth_format = ctx.depth_format();
    depth_.emplace(GpuImage::depth_buffer(ctx, extent_, *depth_format));
  }
  render_pass_ = create_render_pass(ctx, desc.outputs, depth_format);
  std::vector<VkImageView> views;
  for (const GpuImage& out : outputs_) views.push_back(out.view());
  if (depth_) views.push_back(depth_->view());
  framebuffer_ = create_framebuffer(ctx, render_pass_.get(), views, extent_);

  if (mesh_pass_ && mesh_pass_->varyings >= std::size(kForwardVariants))
    throw Error(name_ + ": varying mask " + std::to_string(mesh_pass_->varyings) + " has no vertex shader");
  const vk::ShaderModule vert =
      mesh_pass_ ? create_shader_module(ctx, {kForwardVariants[mesh_pass_->varyings].first, kForwardVariants[mesh_pass_->varyings].second},
                                        "the forward vertex shader")
                 : create_shader_module(ctx, fullscreen_vert, "the full-screen vertex shader");
  const std::string what = name_ + "'s fragment shader";
  const vk::ShaderModule frag = create_shader_module(ctx, desc.fragment_spirv, what.c_str());
  PipelineDesc pd;
  pd.vertex = vert.get();
  pd.fragment = frag.get();
  pd.color_attachments = static_cast<uint32_t>(outputs_.size());
  pd.extent = extent_;
  pd.dynamic_scissor = true;
  pd.render_pass = render_pass_.get();
  pd.layout = layout_.get();
  pd.fragment_constants = desc.constants;
  if (mesh_pass_) {
    // One binding per attribute, binding number = location, as GpuMesh stores them; only the
    // attributes the variant reads.
    auto attribute = [&](uint32_t location, uint32_t stride, VkFormat format) {
      pd.vertex_bindings.push_back({location, stride, VK_VERTEX_INPUT_RATE_VERTEX});
      pd.vertex_attributes.push_back({location, location, format, 0});
    };
    attribute(0, sizeof(glm::vec3), VK_FORMAT_R32G32B32_SFLOAT);
    if (mesh_pass_->varyings & kNormalVarying) attribute(1, sizeof(glm::vec3), VK_FORMAT_R32G32B32_SFLOAT);
    if (mesh_pass_->varyings & kTangentVarying) attribute(2, sizeof(glm::vec4), VK_FORMAT_R32G32B32A32_SFLOAT);
    if (mesh_pass_->varyings & kCurvatureVarying) attribute(3, sizeof(float), VK_FORMAT_R32_SFLOAT);
    pd.cull = mesh_pass_->back_faces ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT;
    pd.depth_compare = mesh_pass_->back_faces ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS;
  }
  pipeline_ = create_graphics_pipeline(ctx, pd);
}

FullscreenPass::~FullscreenPass() = default;

FullscreenPass::Slot& FullscreenPass::slot(uint32_t binding, SlotKind kind) {
  auto it = std::find_if(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.binding == binding; });
  if (it == slots_.end()) throw Error(name_ + ": has no binding " + std::to_string(binding));
  if (it->is_uniform() != (kind == SlotKind::uniform)) {
    throw Error(name_ + ": binding " + std::to_string(binding) + " is not " +
                (kind == SlotKind::uniform ? "a uniform buffer" : "an image"));
  }
  return *it;
}

void FullscreenPass::write_image_descriptor(const Slot& s) {
  const VkDescriptorImageInfo info{sampler_.get(), s.image->view(), GpuImage::kRestingLayout};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set_;
  write.dstBinding = s.binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &info;
  // Safe without waiting: run() is synchronous, so the set is never in use between calls.
  vkUpdateDescriptorSets(ctx_.device(), 1, &write, 0, nullptr);
}

void FullscreenPass::set_uniform(uint32_t binding, std::span<const std::byte> data) {
  Slot& s = slot(binding, SlotKind::uniform);
  if (data.size() != s.buffer->size()) {
    throw Error(name_ + ": uniform binding " + std::to_string(binding) + " holds " +
                std::to_string(s.buffer->size()) + " bytes, not " + std::to_string(data.size()));
  }
  s.buffer->write(data);
}

void FullscreenPass::set_image(uint32_t binding, const GpuImage& image) {
  Slot& s = slot(binding, SlotKind::image);
  s.image = &image;
  write_image_descriptor(s);
}

void FullscreenPass::set_mesh(const GpuMesh& mesh, const MeshTransforms& transforms) {
  if (!mesh_pass_) throw Error(name_ + ": a full-screen pass draws no mesh");
  mesh_ = &mesh;
  transforms_ = transforms;
}

std::optional<double> FullscreenPass::run(std::optional<VkRect2D> scissor) {
  if (mesh_pass_ && !mesh_) throw Error(name_ + ": a mesh pass run before set_mesh()");
  for (const Slot& s : slots_) {
    if (s.is_uniform()) continue;
    if (!s.image->has_contents()) {
      throw Error(name_ + ": binding " + std::to_string(s.binding) + " samples an image nothing was rendered into yet");
    }
    for (const GpuImage& out : outputs_) {
      if (&out == s.image) throw Error(name_ + ": binding " + std::to_string(s.binding) + " samples the pass's own output");
    }
  }
  // Clip to the image: Vulkan requires non-negative offsets and in-bounds rectangles.
  VkRect2D rect{{0, 0}, extent_};
  if (scissor) {
    const int64_t x0 = std::clamp<int64_t>(scissor->offset.x, 0, extent_.width);
    const int64_t y0 = std::clamp<int64_t>(scissor->offset.y, 0, extent_.height);
    const int64_t x1 = std::clamp<int64_t>(int64_t{scissor->offset.x} + scissor->extent.width, x0, extent_.width);
    const int64_t y1 = std::clamp<int64_t>(int64_t{scissor->offset.y} + scissor->extent.height, y0, extent_.height);
    rect = {{static_cast<int32_t>(x0), static_cast<int32_t>(y0)},
            {static_cast<uint32_t>(x1 - x0), static_cast<uint32_t>(y1 - y0)}};
  }

  GpuTimer timer(ctx_);
  ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.begin(cmd);
    std::vector<VkClearValue> clears(outputs_.size());  // alpha 0: "object absent"
    if (depth_) {
      VkClearValue depth_clear{};
      depth_clear.depthStencil = {mesh_pass_->back_faces ? 0.0f : 1.0f, 0};
      clears.push_back(depth_clear);
    }
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass_.get();
    begin.framebuffer = framebuffer_.get();
    begin.renderArea = {{0, 0}, extent_};  // the whole image is cleared, the scissor limits drawing
    begin.clearValueCount = static_cast<uint32_t>(clears.size());
    begin.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    if (set_ != VK_NULL_HANDLE) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
    }
    vkCmdSetScissor(cmd, 0, 1, &rect);
    if (rect.extent.width > 0 && rect.extent.height > 0 && mesh_) {
      vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(MeshTransforms), &transforms_);
      const VkBuffer buffers[] = {mesh_->positions(), mesh_->normals(), mesh_->tangents(), mesh_->mean_curvatures()};
      const uint32_t used[] = {0u, kNormalVarying, kTangentVarying, kCurvatureVarying};  // position: always
      const VkDeviceSize zero = 0;
      for (uint32_t b = 0; b < 4; ++b)
        if (b == 0 || (mesh_pass_->varyings & used[b])) vkCmdBindVertexBuffers(cmd, b, 1, &buffers[b], &zero);
      vkCmdBindIndexBuffer(cmd, mesh_->indices(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, mesh_->index_count(), 1, 0, 0, 0);
    } else if (rect.extent.width > 0 && rect.extent.height > 0) {
      vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
    timer.end(cmd);
  });
  for (GpuImage& out : outputs_) out.mark_written();
  return timer.milliseconds();
}

size_t FullscreenPass::output_count() const { return outputs_.size(); }

const GpuImage& FullscreenPass::output(size_t index) const {
  if (index >= outputs_.size()) throw Error(name_ + ": has no output " + std::to_string(index));
  return outputs_[index];
}

}  // namespace stylrun

#include "stylrun/image_passes.h"

#include "stylrun/error.h"
#include "stylrun/pixel_format.h"

namespace stylrun {

ImagePasses::ImagePasses(const Context& ctx, const StylePlan& plan, const std::map<GBufferChannel, FloatImage>& gbuffer,
                         const std::vector<std::byte>& uniforms)
    : plan_(plan), uniforms_(uniforms) {
  const std::string style = "style '" + plan.name + "'";
  if (plan.forward) throw Error(style + " is forward: its G-buffer is drawn by its own surface passes");
  if (uniforms.size() != plan.uniform_size)
    throw Error(style + ": a uniform block of " + std::to_string(uniforms.size()) + " bytes, the manifest's is " +
                std::to_string(plan.uniform_size));
  for (GBufferChannel ch : plan.gbuffer.list()) {
    auto it = gbuffer.find(ch);
    if (it == gbuffer.end()) throw Error(style + " reads G-buffer channel '" + std::string(channel_name(ch)) + "', which is not given");
    const FloatImage& img = it->second;
    const uint32_t channels = pixel_format_info(channel_format(ch)).channels;
    if (gbuffer_.empty()) extent_ = {img.width, img.height};
    if (img.width != extent_.width || img.height != extent_.height || img.channels != channels || img.width == 0)
      throw Error(style + ": G-buffer channel '" + std::string(channel_name(ch)) + "' is " + std::to_string(img.width) + "x" +
                  std::to_string(img.height) + " with " + std::to_string(img.channels) + " channels, expected " +
                  std::to_string(extent_.width) + "x" + std::to_string(extent_.height) + " with " +
                  std::to_string(channels));
    gbuffer_[ch] = std::make_unique<GpuImage>(GpuImage::texture(ctx, img, channel_format(ch)));
  }
  if (gbuffer_.empty()) throw Error(style + " reads no G-buffer channel: nothing gives the image's size");
  if (plan.atlas.width > 0) atlas_ = std::make_unique<GpuImage>(GpuImage::texture(ctx, plan.atlas, plan.atlas_format));
  // Created and run in order, so each pass's inputs from earlier passes exist and are written.
  for (const PassPlan& p : plan.passes) {
    FullscreenPassDesc desc;
    desc.name = "pass '" + p.name + "' of " + style;
    desc.fragment_spirv = p.fragment_spirv;
    desc.bindings = bindings(p);
    desc.outputs.clear();
    for (const auto& [name, format] : p.outputs) desc.outputs.push_back(format);
    desc.extent = p.half_resolution ? VkExtent2D{(extent_.width + 1) / 2, (extent_.height + 1) / 2} : extent_;
    passes_.push_back(std::make_unique<FullscreenPass>(ctx, desc));
    passes_.back()->run();
  }
}

ImagePasses::~ImagePasses() = default;

std::vector<PassBinding> ImagePasses::bindings(const PassPlan& pass) const {
  std::vector<PassBinding> out;
  for (const auto& [binding, resource] : pass.inputs) {
    if (resource == "uniforms") {
      out.push_back(UniformBinding{binding, uniforms_});
      continue;
    }
    const GpuImage* image = nullptr;
    if (resource == "atlas") image = atlas_.get();
    else if (resource.rfind("gbuffer:", 0) == 0) image = &gbuffer_image(parse_channel(resource.substr(8)));
    else if (resource.rfind("pass:", 0) == 0)
      for (size_t p = 0; p < passes_.size(); ++p)
        for (size_t o = 0; o < plan_.passes[p].outputs.size(); ++o)
          if (plan_.passes[p].outputs[o].first == resource.substr(5)) image = &passes_[p]->output(o);
    if (!image) throw Error("style '" + plan_.name + "': pass '" + pass.name + "' reads \"" + resource + "\", which nothing provides");
    out.push_back(ImageBinding{binding, image});
  }
  return out;
}

const GpuImage& ImagePasses::gbuffer_image(GBufferChannel channel) const {
  auto it = gbuffer_.find(channel);
  if (it == gbuffer_.end()) throw Error("style '" + plan_.name + "' reads no G-buffer channel '" + std::string(channel_name(channel)) + "'");
  return *it->second;
}

FloatImage ImagePasses::color() const { return passes_.back()->read_back(); }

FloatImage ImagePasses::output(const std::string& name) const {
  for (size_t p = 0; p < passes_.size(); ++p)
    for (size_t o = 0; o < plan_.passes[p].outputs.size(); ++o)
      if (plan_.passes[p].outputs[o].first == name) return passes_[p]->read_back(o);
  throw Error("style '" + plan_.name + "': no pass writes \"" + name + "\"");
}

}  // namespace stylrun

#include "gbuffer_fixture.h"

#include <cmath>
#include <cstring>

#include "reference_evaluator.h"
#include "test_support.h"

namespace stylrun::test {
namespace {

std::vector<float>& channel_data(GBufferImages& g, GBufferChannel c) {
  switch (c) {
    case GBufferChannel::normal: return g.normal;
    case GBufferChannel::depth: return g.depth;
    case GBufferChannel::position: return g.position;
    case GBufferChannel::tangent: return g.tangent;
    case GBufferChannel::back_depth: return g.back_depth;
    case GBufferChannel::mean_curvature: return g.mean_curvature;
  }
  return g.normal;
}

uint32_t channel_count(GBufferChannel c) {
  return c == GBufferChannel::depth || c == GBufferChannel::back_depth || c == GBufferChannel::mean_curvature ? 1 : 4;
}

}  // namespace

bool all_finite(const FloatImage& image) {
  for (float v : image.pixels)
    if (!std::isfinite(v)) return false;
  return true;
}

GBufferFixture::GBufferFixture(const stylc::CompileResult& c, const GBufferImages& g, const UniformValues& u)
    : compiled_(c), uniforms_(u), plan_(plan_from(c)) {
  seen_.width = g.width;
  seen_.height = g.height;
  const std::vector<uint8_t> bytes = pack_uniforms(c.resources, u);
  uniform_bytes_.resize(bytes.size());
  if (!bytes.empty()) std::memcpy(uniform_bytes_.data(), bytes.data(), bytes.size());  // data() may be null
  if (plan_.atlas.width > 0)
    inputs_.emplace_back("atlas", std::make_unique<GpuImage>(GpuImage::texture(gpu(), plan_.atlas, plan_.atlas_format)));
  GBufferImages input = g;
  for (GBufferChannel ch : plan_.gbuffer.list()) {
    FloatImage img(static_cast<uint32_t>(g.width), static_cast<uint32_t>(g.height), channel_count(ch));
    img.pixels = channel_data(input, ch);
    EXPECT_EQ(img.pixels.size(), static_cast<size_t>(g.width) * g.height * channel_count(ch))
        << "the test's G-buffer lacks " << channel_name(ch);
    img.pixels.resize(static_cast<size_t>(g.width) * g.height * channel_count(ch));
    auto image = std::make_unique<GpuImage>(GpuImage::texture(gpu(), img, channel_format(ch)));
    channel_data(seen_, ch) = image->read_back().pixels;
    inputs_.emplace_back(std::string("gbuffer:") + channel_name(ch), std::move(image));
  }
  for (const PassPlan& p : plan_.passes) {
    FullscreenPassDesc desc;
    desc.name = "pass '" + p.name + "'";
    desc.fragment_spirv = p.fragment_spirv;
    desc.bindings = bindings(p);
    desc.outputs.clear();
    for (const auto& [name, format] : p.outputs) desc.outputs.push_back(format);
    desc.extent = {static_cast<uint32_t>(g.width), static_cast<uint32_t>(g.height)};
    passes_.push_back(std::make_unique<FullscreenPass>(gpu(), desc));
    passes_.back()->run();
  }
}

GBufferFixture::~GBufferFixture() = default;

std::vector<PassBinding> GBufferFixture::bindings(const PassPlan& pass) const {
  std::vector<PassBinding> out;
  for (const auto& [binding, resource] : pass.inputs) {
    if (resource == "uniforms") {
      out.push_back(UniformBinding{binding, uniform_bytes_});
      continue;
    }
    const GpuImage* image = nullptr;
    for (const auto& [name, img] : inputs_)
      if (name == resource) image = img.get();
    if (resource.rfind("pass:", 0) == 0) {
      for (size_t p = 0; p < passes_.size(); ++p)
        for (size_t o = 0; o < plan_.passes[p].outputs.size(); ++o)
          if (plan_.passes[p].outputs[o].first == resource.substr(5)) image = &passes_[p]->output(o);
    }
    if (!image) ADD_FAILURE() << "no image for " << resource;
    out.push_back(ImageBinding{binding, image});
  }
  return out;
}

FloatImage GBufferFixture::color() const { return passes_.back()->read_back(); }

FloatImage GBufferFixture::output(const std::string& name) const {
  for (size_t p = 0; p < passes_.size(); ++p)
    for (size_t o = 0; o < plan_.passes[p].outputs.size(); ++o)
      if (plan_.passes[p].outputs[o].first == name) return passes_[p]->read_back(o);
  ADD_FAILURE() << "no output " << name;
  return {};
}

FloatImage GBufferFixture::node_view(stylc::ir::NodeId node) {
  std::string error;
  auto spirv = stylc::compile_debug_view(compiled_, node, error);
  EXPECT_TRUE(spirv) << error;
  if (!spirv) return {};
  FullscreenPassDesc desc;
  desc.name = "debug view";
  desc.fragment_spirv = *spirv;
  desc.bindings = bindings(plan_.passes.back());
  desc.outputs = {VK_FORMAT_R32G32B32A32_SFLOAT};
  desc.extent = {static_cast<uint32_t>(seen_.width), static_cast<uint32_t>(seen_.height)};
  FullscreenPass pass(gpu(), desc);
  pass.run();
  return pass.read_back();
}

ValidationReport GBufferFixture::validate(double tolerance) {
  ValidationReport report;
  report.tolerance = tolerance;
  const ReferenceImage ref = evaluate_reference(compiled_, seen_, uniforms_);
  const ReferenceImage below = evaluate_reference(compiled_, seen_, uniforms_, {-1e-4});
  const ReferenceImage above = evaluate_reference(compiled_, seen_, uniforms_, {1e-4});
  for (size_t i = 0; i < compiled_.module.layers.size(); ++i) {
    const FloatImage gpu_view = node_view(compiled_.module.layers[i].behavior);
    std::vector<float> red(gpu_view.pixels.size() / 4);
    for (size_t p = 0; p < red.size(); ++p) red[p] = gpu_view.pixels[p * 4];
    report.entries.push_back({"layer " + std::to_string(i) + " behavior",
                              compare_images(red, {&ref.behaviors[i], &below.behaviors[i], &above.behaviors[i]}, 1, seen_, tolerance)});
  }
  report.entries.push_back({"final image", compare_images(color().pixels, {&ref.color, &below.color, &above.color}, 4, seen_, tolerance)});
  return report;
}

}  // namespace stylrun::test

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

bool prepass_values_finite(const FloatImage& pre, const GBufferImages& g) {
  if (pre.channels != 4 || static_cast<int>(pre.width) != g.width || static_cast<int>(pre.height) != g.height) return false;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      for (int ch = 1; ch < 4; ++ch)
        if (!std::isfinite(pre.at(x, y, ch))) return false;
      const float key = pre.at(x, y, 0), depth = g.depth[g.pixel(x, y)];
      const bool same = key == depth || (std::isnan(key) && std::isnan(depth));
      if (g.covered(x, y) ? !same : !std::isnan(key)) return false;
    }
  return true;
}

GBufferFixture::GBufferFixture(const stylc::CompileResult& c, const GBufferImages& g, const UniformValues& u)
    : compiled_(c), uniforms_(u), plan_(plan_from(c)) {
  seen_.width = g.width;
  seen_.height = g.height;
  const std::vector<uint8_t> packed = pack_uniforms(c.resources, u);
  std::vector<std::byte> bytes(packed.size());
  if (!packed.empty()) std::memcpy(bytes.data(), packed.data(), packed.size());  // data() may be null
  GBufferImages input = g;
  std::map<GBufferChannel, FloatImage> images;
  for (GBufferChannel ch : plan_.gbuffer.list()) {
    FloatImage img(static_cast<uint32_t>(g.width), static_cast<uint32_t>(g.height), channel_count(ch));
    img.pixels = channel_data(input, ch);
    EXPECT_EQ(img.pixels.size(), static_cast<size_t>(g.width) * g.height * channel_count(ch))
        << "the test's G-buffer lacks " << channel_name(ch);
    img.pixels.resize(static_cast<size_t>(g.width) * g.height * channel_count(ch));
    images.emplace(ch, std::move(img));
  }
  passes_ = std::make_unique<ImagePasses>(gpu(), plan_, images, bytes);
  for (GBufferChannel ch : plan_.gbuffer.list()) channel_data(seen_, ch) = passes_->gbuffer_image(ch).read_back().pixels;
}

GBufferFixture::~GBufferFixture() = default;

FloatImage GBufferFixture::color() const { return passes_->color(); }

FloatImage GBufferFixture::output(const std::string& name) const { return passes_->output(name); }

FloatImage GBufferFixture::node_view(stylc::ir::NodeId node) {
  std::string error;
  auto spirv = stylc::compile_debug_view(compiled_, node, error);
  EXPECT_TRUE(spirv) << error;
  if (!spirv) return {};
  FullscreenPassDesc desc;
  desc.name = "debug view";
  desc.fragment_spirv = *spirv;
  desc.bindings = passes_->bindings(plan_.passes.back());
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
                              compare_images(red, {&ref.behaviors[i], &below.behaviors[i], &above.behaviors[i]}, 1, seen_, tolerance,
                                             &ref.drawn)});
  }
  report.entries.push_back({"final image", compare_images(color().pixels, {&ref.color, &below.color, &above.color}, 4, seen_, tolerance, &ref.drawn)});
  return report;
}

}  // namespace stylrun::test

#pragma once
// The G-buffer pass: renders a mesh into exactly the images a style asks for (docs/manifest.md
// "G-buffer conventions").
//
//   normal      rgba16f  view-space unit normal of the nearest front face; a = coverage
//   depth       r32f     view-space linear depth (-z_view) of the nearest front face
//   position    rgba32f  model-space position of the nearest front face; a = coverage
//   tangent     rgba16f  view-space unit tangent of the nearest front face; a = coverage
//   mean_curvature r32f  the mesh's per-vertex mean curvature (mesh_curvature.h), interpolated
//   back_depth  r32f     linear depth of the farthest back face
// Background texels are 0 in every channel.
//
// The first five come from one front-face pass whose render pass has one colour attachment
// per requested channel (plus a depth-test buffer) and whose shaders are the build-time
// variant for that subset. back_depth, when requested, is a second pass over the same mesh
// that culls front faces and keeps the farthest fragment (depth cleared to 0, compare GREATER).
#include <array>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stylrun/camera.h"
#include "stylrun/context.h"
#include "stylrun/float_image.h"
#include "stylrun/gpu_image.h"
#include "stylrun/gpu_mesh.h"

namespace stylrun {

enum class GBufferChannel : uint32_t { normal, depth, position, tangent, mean_curvature, back_depth };
constexpr size_t kGBufferChannelCount = 6;

const char* channel_name(GBufferChannel channel);       // the manifest's name, e.g. "back_depth"
GBufferChannel parse_channel(std::string_view name);    // throws on an unknown name
VkFormat channel_format(GBufferChannel channel);

// A set of channels (a bit mask in GBufferChannel order).
class GBufferChannels {
 public:
  GBufferChannels() = default;
  GBufferChannels(std::initializer_list<GBufferChannel> channels);
  static GBufferChannels all();
  // The manifest's "gbuffer" list; throws on unknown names.
  static GBufferChannels parse(const std::vector<std::string>& names);

  void insert(GBufferChannel c) { bits_ |= bit(c); }
  bool contains(GBufferChannel c) const { return (bits_ & bit(c)) != 0; }
  bool empty() const { return bits_ == 0; }
  size_t size() const;
  uint32_t bits() const { return bits_; }
  std::vector<GBufferChannel> list() const;  // in GBufferChannel order

 private:
  static uint32_t bit(GBufferChannel c) { return 1u << static_cast<uint32_t>(c); }
  uint32_t bits_ = 0;
};

// `manifest`: the formats above. `float32`: every channel in 32-bit floats, for tests that
// separate what the float16 normal and tangent cost from everything else (a forward material
// reads them unrounded from its varyings).
enum class GBufferPrecision { manifest, float32 };

class GBuffer {
 public:
  // Creates the images, render passes and pipelines for `channels` at `extent`; reusable for
  // any number of renders (e.g. a turntable).
  GBuffer(const Context& ctx, GBufferChannels channels, VkExtent2D extent,
          GBufferPrecision precision = GBufferPrecision::manifest);
  ~GBuffer();
  GBuffer(const GBuffer&) = delete;
  GBuffer& operator=(const GBuffer&) = delete;

  // Renders and waits. Returns the GPU time of both passes in milliseconds (nullopt when the
  // device has no timestamps). Throws when the camera's aspect does not match the extent.
  std::optional<double> render(const GpuMesh& mesh, const Camera& camera);

  GBufferChannels channels() const { return channels_; }
  VkExtent2D extent() const { return extent_; }
  // The image of a requested channel, in GpuImage::kRestingLayout, ready to be sampled.
  const GpuImage& image(GBufferChannel channel) const;
  FloatImage read_back(GBufferChannel channel) const { return image(channel).read_back(); }

  // What was actually created, so tests can hold the "only what was asked" promise:
  uint32_t color_attachment_count() const;  // == channels().size()
  uint32_t depth_buffer_count() const;      // 1 per pass: front and/or back

 private:
  struct RasterPass;
  const Context& ctx_;
  GBufferChannels channels_;
  VkExtent2D extent_;
  std::array<std::optional<GpuImage>, kGBufferChannelCount> images_;
  std::unique_ptr<RasterPass> front_, back_;
};

}  // namespace stylrun

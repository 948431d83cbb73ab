#include "stylrun/style_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "stylc/shadow.h"
#include "stylrun/error.h"
#include "stylrun/pixel_format.h"

namespace stylrun {
namespace {

VkExtent2D half_extent(VkExtent2D e) { return {(e.width + 1) / 2, (e.height + 1) / 2}; }

FloatImage flip_rows(FloatImage img) {
  const size_t row = size_t{img.width} * img.channels;
  for (uint32_t y = 0; y < img.height / 2; ++y)
    std::swap_ranges(img.pixels.begin() + y * row, img.pixels.begin() + (y + 1) * row,
                     img.pixels.begin() + (img.height - 1 - y) * row);
  return img;
}

// The texels of a half-resolution pass that full-resolution pixels in `r` read (texel h holds
// pixel 2h; pixel p reads texel p / 2).
VkRect2D half_rect(VkRect2D r) {
  const int32_t x0 = std::max(r.offset.x, 0) / 2, y0 = std::max(r.offset.y, 0) / 2;
  const int64_t x1 = (std::max<int64_t>(int64_t{r.offset.x} + r.extent.width, 0) + 1) / 2;
  const int64_t y1 = (std::max<int64_t>(int64_t{r.offset.y} + r.extent.height, 0) + 1) / 2;
  return {{x0, y0}, {static_cast<uint32_t>(std::max<int64_t>(x1 - x0, 0)), static_cast<uint32_t>(std::max<int64_t>(y1 - y0, 0))}};
}

VkRect2D grown(VkRect2D r, int32_t by, VkExtent2D e) {
  const int64_t x0 = std::max<int64_t>(int64_t{r.offset.x} - by, 0), y0 = std::max<int64_t>(int64_t{r.offset.y} - by, 0);
  const int64_t x1 = std::min<int64_t>(int64_t{r.offset.x} + r.extent.width + by, e.width);
  const int64_t y1 = std::min<int64_t>(int64_t{r.offset.y} + r.extent.height + by, e.height);
  return {{static_cast<int32_t>(x0), static_cast<int32_t>(y0)},
          {static_cast<uint32_t>(std::max<int64_t>(x1 - x0, 0)), static_cast<uint32_t>(std::max<int64_t>(y1 - y0, 0))}};
}

}  // namespace

glm::mat4 shadow_transform(const glm::vec3& toward_light, const BoundingSphere& bounds) {
  const stylc::ShadowMatrix m = stylc::shadow_matrix({toward_light.x, toward_light.y, toward_light.z},
                                                     {bounds.center.x, bounds.center.y, bounds.center.z}, bounds.radius);
  glm::mat4 out;
  for (int i = 0; i < 16; ++i) glm::value_ptr(out)[i] = static_cast<float>(m[i]);
  return out;
}

std::map<std::string, glm::vec3> world_lights(const StylePlan& plan, const ViewSettings& view) {
  std::map<std::string, glm::vec3> out;
  // An override naming no light the style uses would otherwise be silently ignored (a typo).
  for (const auto& [name, direction] : view.light_overrides) {
    std::string used;
    bool found = false;
    for (const UniformMember& m : plan.uniforms)
      if (m.semantic == "light") {
        found = found || m.light == name;
        used += (used.empty() ? "" : ", ") + m.light;
      }
    if (!found)
      throw Error("--light " + name + "=...: the style uses no light named '" + name + "'" +
                  (used.empty() ? std::string(" (it uses none)") : " (it uses: " + used + ")"));
  }
  const float a = glm::radians(view.light_orbit_deg);
  for (const UniformMember& m : plan.uniforms) {
    if (m.semantic != "light") continue;
    auto it = view.light_overrides.find(m.light);
    glm::vec3 d = it != view.light_overrides.end() ? it->second : m.world_direction;
    // About +Y, turning +Z toward +X like an azimuth.
    d = {std::cos(a) * d.x + std::sin(a) * d.z, d.y, -std::sin(a) * d.x + std::cos(a) * d.z};
    out[m.light] = glm::normalize(d);
  }
  return out;
}

StyleRenderer::StyleRenderer(const Context& ctx, const StylePlan& plan, VkExtent2D extent, RowOrder rows,
                             GBufferPrecision precision, std::shared_ptr<GBuffer> reuse, GBufferReuse reuse_rule)
    : ctx_(ctx), plan_(plan), extent_(extent), uniform_bytes_(plan.uniform_size), rows_(rows) {
  if (plan.forward && rows == RowOrder::up) throw Error("style '" + plan.name + "': a forward style runs with Vulkan's row order only");
  const uint32_t have = reuse ? reuse->channels().bits() : 0, want = plan.gbuffer.bits();
  const bool channels_fit = reuse_rule == GBufferReuse::exact ? have == want : (have & want) == want;
  const bool fits = reuse && precision == GBufferPrecision::manifest && channels_fit &&
                    reuse->extent().width == extent.width && reuse->extent().height == extent.height;
  if (!plan.forward) gbuffer_ = fits ? std::move(reuse) : std::make_shared<GBuffer>(ctx, plan.gbuffer, extent, precision);
  // The whole image: the object's screen rectangle is computed for rows going down.
  if (rows_ == RowOrder::up) scissor_enabled_ = false;
  if (plan.atlas.width > 0) atlas_.emplace(GpuImage::texture(ctx, plan.atlas, plan.atlas_format));
  // Passes are created in order, so each one's inputs from earlier passes already exist.
  for (const PassPlan& p : plan.passes) {
    FullscreenPassDesc desc;
    desc.name = "pass '" + p.name + "' of style '" + plan.name + "'";
    desc.fragment_spirv = p.fragment_spirv;
    desc.bindings = bindings(p);
    desc.outputs.clear();
    for (const auto& [name, format] : p.outputs) desc.outputs.push_back(format);
    desc.extent = p.size > 0 ? VkExtent2D{p.size, p.size} : p.half_resolution ? half_extent(extent) : extent;
    if (rows_ == RowOrder::up) desc.constants = {{0u, -1}};  // STYLC_ROWS_DOWN
    if (p.mesh) desc.mesh = FullscreenPassDesc::Mesh{p.back_faces, p.varyings};
    passes_.push_back(std::make_unique<FullscreenPass>(ctx, desc));
  }
}

StyleRenderer::~StyleRenderer() = default;

const GpuImage& StyleRenderer::output_image(const std::string& name) const {
  for (size_t p = 0; p < passes_.size(); ++p)
    for (size_t o = 0; o < plan_.passes[p].outputs.size(); ++o)
      if (plan_.passes[p].outputs[o].first == name)
        return p < shared_maps_.size() && shared_maps_[p] ? *shared_maps_[p] : passes_[p]->output(o);
  throw Error("style '" + plan_.name + "': no pass writes \"" + name + "\" before it is read");
}

FloatImage StyleRenderer::read_output(const std::string& name) const { return output_image(name).read_back(); }

const GpuImage& StyleRenderer::pass_output(size_t pass) const { return passes_.at(pass)->output(0); }

void StyleRenderer::bind_pass_inputs(FullscreenPass& pass, const PassPlan& plan) {
  for (const auto& [binding, resource] : plan.inputs)
    if (resource.rfind("pass:", 0) == 0) pass.set_image(binding, output_image(resource.substr(5)));
}

void StyleRenderer::share_shadow_map(size_t pass, const GpuImage* map) {
  if (pass >= passes_.size() || plan_.passes[pass].role != "shadow")
    throw Error("style '" + plan_.name + "': pass " + std::to_string(pass) + " is no shadow pass");
  shared_maps_.resize(passes_.size(), nullptr);
  if (shared_maps_[pass] == map) return;
  shared_maps_[pass] = map;
  for (size_t p = 0; p < passes_.size(); ++p) bind_pass_inputs(*passes_[p], plan_.passes[p]);
}

// A forward style's G-buffer image: an output of one of its surface passes (load_plan checked it).
const GpuImage& StyleRenderer::surface_image(const std::string& channel) const {
  for (size_t p = 0; p < passes_.size(); ++p)
    for (size_t o = 0; o < plan_.passes[p].outputs.size(); ++o)
      if (plan_.passes[p].role == "surface" && plan_.passes[p].outputs[o].first == channel) return passes_[p]->output(o);
  throw Error("style '" + plan_.name + "': no surface pass writes \"" + channel + "\"");
}

std::vector<PassBinding> StyleRenderer::bindings(const PassPlan& pass) const {
  std::vector<PassBinding> out;
  for (const auto& [binding, resource] : pass.inputs) {
    if (resource == "uniforms") out.push_back(UniformBinding{binding, uniform_bytes_});
    else if (resource == "atlas") out.push_back(ImageBinding{binding, &*atlas_});
    else if (resource.rfind("gbuffer:", 0) == 0 && plan_.forward) out.push_back(ImageBinding{binding, &surface_image(resource.substr(8))});
    else if (resource.rfind("gbuffer:", 0) == 0) out.push_back(ImageBinding{binding, &gbuffer_->image(parse_channel(resource.substr(8)))});
    else if (resource.rfind("pass:", 0) == 0) out.push_back(ImageBinding{binding, &output_image(resource.substr(5))});
    else throw Error("style '" + plan_.name + "': unknown resource \"" + resource + "\"");
  }
  return out;
}

const GBuffer& StyleRenderer::gbuffer() const {
  if (!gbuffer_) throw Error("style '" + plan_.name + "' is forward: its G-buffer is its surface passes' outputs");
  return *gbuffer_;
}

FrameUniforms StyleRenderer::render(const GpuMesh& mesh, const BoundingSphere& bounds, const ViewSettings& view,
                                    bool draw_gbuffer, const SceneScope* scene) {
  const VkExtent2D e = extent_;
  const BoundingSphere& framed = scene ? scene->scene : bounds;
  FrameUniforms u;
  u.camera = orbit_camera(view.orbit, framed, static_cast<float>(e.width) / static_cast<float>(e.height));
  u.view = u.camera.view_uniform();
  u.object = {bounds.center, 1.0f / bounds.radius};
  const auto lights = world_lights(plan_, view);
  for (const UniformMember& m : plan_.uniforms) {
    float v[4] = {0, 0, 0, 0};
    if (m.semantic == "light") {
      const glm::vec3 d = u.camera.to_view_direction(lights.at(m.light));
      u.lights[m.light] = {d, m.intensity};
      std::memcpy(v, &u.lights[m.light], sizeof v);
    } else if (m.semantic == "view") {
      std::memcpy(v, &u.view, sizeof v);
    } else if (m.semantic == "object") {
      std::memcpy(v, &u.object, sizeof v);
    } else if (m.semantic == "shadow_matrix") {
      const glm::mat4& s = u.shadow_matrices[m.light] = shadow_transform(lights.at(m.light), framed);
      std::memcpy(uniform_bytes_.data() + m.offset, glm::value_ptr(s), 64);
      continue;
    } else if (m.semantic == "viewport") {
      v[0] = static_cast<float>(e.width);
      v[1] = static_cast<float>(e.height);
    } else {
      u.params[m.param] = m.default_value;
      v[0] = m.default_value;
    }
    std::memcpy(uniform_bytes_.data() + m.offset, v, m.size);
  }
  for (size_t p = 0; p < passes_.size(); ++p)
    for (const auto& [binding, resource] : plan_.passes[p].inputs)
      if (resource == "uniforms") passes_[p]->set_uniform(binding, uniform_bytes_);
  // lavapipe shades masked-off pixels at full cost: draw only where the object can be.
  scissor_ = !scissor_enabled_ ? std::nullopt
             : scene           ? std::optional<VkRect2D>(scene->rect)
                               : std::optional<VkRect2D>(screen_bounds(u.camera, bounds, e.width, e.height));
  // A layer drawn beyond the silhouette reaches `extend` pixels at 1080 lines past the object.
  if (scissor_ && plan_.extend > 0) scissor_ = grown(*scissor_, static_cast<int32_t>(std::ceil(plan_.extend * e.height / 1080.0)) + 1, e);
  // A shadow pass draws the mesh from its light, its matrix as the vertex stage's transform.
  for (size_t p = 0; p < passes_.size(); ++p)
    if (plan_.passes[p].role == "shadow") passes_[p]->set_mesh(mesh, {shadow_transform(lights.at(plan_.passes[p].light), framed), glm::mat4(1.0f)});
  if (plan_.forward) {
    const MeshTransforms transforms{u.camera.projection * u.camera.view, u.camera.view};
    gbuffer_ms_ = 0.0;
    for (size_t p = 0; p < passes_.size(); ++p) {
      if (!plan_.passes[p].mesh || plan_.passes[p].role == "shadow") continue;  // drawn from its light (above)
      passes_[p]->set_mesh(mesh, transforms);
      if (plan_.passes[p].role != "surface") continue;
      const auto ms = passes_[p]->run(scissor_);
      gbuffer_ms_ = ms && gbuffer_ms_ ? std::optional<double>(*gbuffer_ms_ + *ms) : std::nullopt;
    }
    style_ms_ = rerun_style();
    return u;
  }
  gbuffer_ms_ = draw_gbuffer || rows_ == RowOrder::up ? gbuffer_->render(mesh, u.camera) : std::optional<double>(0.0);
  if (rows_ == RowOrder::up) {
    for (GBufferChannel c : plan_.gbuffer.list())
      upside_down_.insert_or_assign(c, GpuImage::texture(ctx_, flip_rows(gbuffer_->read_back(c)), gbuffer_->image(c).format()));
    for (size_t p = 0; p < passes_.size(); ++p)
      for (const auto& [binding, resource] : plan_.passes[p].inputs)
        if (resource.rfind("gbuffer:", 0) == 0) passes_[p]->set_image(binding, upside_down_.at(parse_channel(resource.substr(8))));
  }
  style_ms_ = rerun_style();
  return u;
}

std::optional<double> StyleRenderer::rerun_style() {
  std::optional<double> total = 0.0;
  pass_ms_.assign(passes_.size(), std::nullopt);
  for (size_t p = 0; p < passes_.size(); ++p) {
    if (plan_.passes[p].role == "surface") continue;  // render() drew the G-buffer
    if (p < shared_maps_.size() && shared_maps_[p]) continue;  // another style drew this map
    const bool half = plan_.passes[p].half_resolution;
    // A shadow map covers the object's bounding sphere as the light sees it, not the image.
    const auto ms = plan_.passes[p].role == "shadow" ? passes_[p]->run(std::nullopt) : passes_[p]->run(half && scissor_ ? std::optional<VkRect2D>(half_rect(*scissor_)) : scissor_);
    pass_ms_[p] = ms;
    total = ms && total ? std::optional<double>(*total + *ms) : std::nullopt;
  }
  return total;
}

void StyleRenderer::reload_atlas() {
  if (!atlas_ || atlas_->extent().width != plan_.atlas.width || atlas_->extent().height != plan_.atlas.height ||
      atlas_->format() != plan_.atlas_format)
    throw Error("style '" + plan_.name + "': the atlas changed size or format: a new renderer is needed");
  const PixelFormatInfo& info = pixel_format_info(plan_.atlas_format);
  std::vector<std::byte> texels(plan_.atlas.pixels.size() * info.bytes_per_channel);
  encode_texels(info, plan_.atlas.pixels, texels);
  atlas_->upload(texels);
}

FloatImage StyleRenderer::color() const {
  FloatImage img = passes_.back()->read_back();
  return rows_ == RowOrder::up ? flip_rows(std::move(img)) : img;
}

FloatImage StyleRenderer::run_with(const std::vector<uint32_t>& spirv, const std::string& name) {
  if (plan_.forward) throw Error("style '" + plan_.name + "' is forward: debug views run deferred");
  auto& pass = views_[spirv];
  if (!pass) {
    FullscreenPassDesc desc;
    desc.name = name;
    desc.fragment_spirv = spirv;
    desc.bindings = bindings(plan_.passes.back());
    desc.outputs = {VK_FORMAT_R32G32B32A32_SFLOAT};
    desc.extent = extent_;
    pass = std::make_unique<FullscreenPass>(ctx_, desc);
  }
  bind_pass_inputs(*pass, plan_.passes.back());  // a shadow map shared since it was made
  pass->run(scissor_);
  return pass->read_back();
}

}  // namespace stylrun

#include "stylrun/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "stylrun/error.h"

namespace stylrun {
namespace {

VkRect2D join(const VkRect2D& a, const VkRect2D& b) {
  if (a.extent.width == 0 || a.extent.height == 0) return b;
  if (b.extent.width == 0 || b.extent.height == 0) return a;
  const int32_t x0 = std::min(a.offset.x, b.offset.x), y0 = std::min(a.offset.y, b.offset.y);
  const int64_t x1 = std::max(int64_t{a.offset.x} + a.extent.width, int64_t{b.offset.x} + b.extent.width);
  const int64_t y1 = std::max(int64_t{a.offset.y} + a.extent.height, int64_t{b.offset.y} + b.extent.height);
  return {{x0, y0}, {static_cast<uint32_t>(x1 - x0), static_cast<uint32_t>(y1 - y0)}};
}

bool contains(const VkRect2D& r, uint32_t x, uint32_t y) {
  return int64_t{x} >= r.offset.x && int64_t{x} < int64_t{r.offset.x} + r.extent.width &&
         int64_t{y} >= r.offset.y && int64_t{y} < int64_t{r.offset.y} + r.extent.height;
}

// Whether the sphere lies wholly behind the eye or beyond one side plane of the view: nowhere on
// screen. screen_bounds() cannot say: its rectangle keeps a pixel of slack at the image's border,
// and is the whole image for a sphere reaching behind the near plane.
bool outside_view(const Camera& camera, const BoundingSphere& sphere) {
  const glm::vec3 c = glm::vec3(camera.view * glm::vec4(sphere.center, 1.0f));
  const float r = sphere.radius;
  if (c.z - r > 0.0f) return true;
  const glm::vec4 t = camera.view_uniform();  // tan of the half angles, x and y
  // The plane x = -z tan_x has the outward normal (1, 0, tan_x) / |.|; likewise the others.
  const float nx = std::sqrt(1.0f + t.x * t.x), ny = std::sqrt(1.0f + t.y * t.y);
  return (c.x + c.z * t.x) / nx > r || (-c.x + c.z * t.x) / nx > r || (c.y + c.z * t.y) / ny > r ||
         (-c.y + c.z * t.y) / ny > r;
}

// The overrides naming lights this style has (a scene's light reaches the styles that have one of its name).
ViewSettings view_for(const StylePlan& plan, const ViewSettings& view) {
  ViewSettings v = view;
  v.light_overrides.clear();
  for (const UniformMember& m : plan.uniforms)
    if (m.semantic == "light")
      if (auto it = view.light_overrides.find(m.light); it != view.light_overrides.end())
        v.light_overrides[m.light] = it->second;
  return v;
}

}  // namespace

SceneRenderer::SceneRenderer(const Context& ctx, const std::vector<SceneObject>& objects,
                             std::vector<SceneStyle> styles, VkExtent2D extent)
    : styles_(std::move(styles)), style_of_object_(objects.size(), UINT32_MAX) {
  if (objects.empty()) throw Error("the scene has no objects");
  if (objects.size() > kMaxSceneObjects)
    throw Error("the scene has " + std::to_string(objects.size()) + " objects, more than the " +
                std::to_string(kMaxSceneObjects) + " stylrun draws");
  GBufferChannels channels{GBufferChannel::normal};  // coverage, for the composite and the debug views
  for (size_t s = 0; s < styles_.size(); ++s) {
    const StylePlan& plan = *styles_[s].plan;
    if (plan.forward)
      throw Error("style '" + plan.name + "' is forward: a scene is drawn deferred (docs/scenes.md)");
    for (GBufferChannel c : plan.gbuffer.list()) channels.insert(c);
    std::vector<const Mesh*> meshes;
    for (size_t k : styles_[s].objects) {
      if (k >= objects.size()) throw Error("style '" + plan.name + "' is bound to a missing object");
      style_of_object_[k] = static_cast<uint32_t>(s);
      meshes.push_back(&objects[k].mesh);
    }
    style_bounds_.push_back(bounding_sphere(meshes));
  }
  for (size_t k = 0; k < objects.size(); ++k) {
    if (style_of_object_[k] == UINT32_MAX) throw Error("object '" + objects[k].name + "' has no style");
    object_bounds_.push_back(bounding_sphere(objects[k].mesh));
  }
  std::vector<float> numbers;
  merged_ = merge_objects(objects, &numbers);
  bounds_ = bounding_sphere(merged_);
  gpu_mesh_ = std::make_unique<GpuMesh>(ctx, merged_);
  gpu_numbered_ = std::make_unique<GpuMesh>(ctx, merged_, numbers);
  gbuffer_ = std::make_shared<GBuffer>(ctx, channels, extent);
  objects_ = std::make_unique<GBuffer>(ctx, GBufferChannels{GBufferChannel::mean_curvature}, extent);
  for (const SceneStyle& s : styles_)
    renderers_.push_back(std::make_unique<StyleRenderer>(
        ctx, *s.plan, extent, RowOrder::down, GBufferPrecision::manifest, gbuffer_, GBufferReuse::superset));
}

SceneRenderer::~SceneRenderer() = default;

const SceneFrame& SceneRenderer::render(const ViewSettings& view) {
  const VkExtent2D e = gbuffer_->extent();
  frame_.scene = bounds_;
  frame_.camera =
      orbit_camera(view.orbit, bounds_, static_cast<float>(e.width) / static_cast<float>(e.height));
  std::vector<VkRect2D> rects(styles_.size(), VkRect2D{});
  for (size_t k = 0; k < object_bounds_.size(); ++k) {
    if (outside_view(frame_.camera, object_bounds_[k])) continue;
    rects[style_of_object_[k]] =
        join(rects[style_of_object_[k]], screen_bounds(frame_.camera, object_bounds_[k], e.width, e.height));
  }
  const auto on_screen = [&](size_t s) { return rects[s].extent.width > 0 && rects[s].extent.height > 0; };
  const auto visible = static_cast<size_t>(std::count_if(rects.begin(), rects.end(), [](const VkRect2D& r) {
    return r.extent.width > 0 && r.extent.height > 0;
  }));
  gbuffer_ms_ = gbuffer_->render(*gpu_mesh_, frame_.camera);
  objects_drawn_ = visible > 1;
  objects_ms_ = objects_drawn_ ? objects_->render(*gpu_numbered_, frame_.camera) : std::optional<double>(0.0);
  frame_.styles.assign(styles_.size(), std::nullopt);
  // The shadow maps drawn so far this frame: a later style whose map would be the same reads that
  // one instead of drawing it. docs/manifest.md fixes a map's texels (1 - z of the light's
  // shadow_matrix, nearest front face) whatever the style: the same light direction and size over
  // the same scene (and sphere) give the same map, though the shaders differ in their uniform layout.
  struct Drawn {
    glm::vec3 toward;
    const PassPlan* pass;
    const GpuImage* map;
  };
  std::vector<Drawn> drawn;
  for (size_t s = 0; s < styles_.size(); ++s) {
    if (!on_screen(s)) continue;
    const StylePlan& plan = *styles_[s].plan;
    const ViewSettings v = view_for(plan, view);
    const auto lights = world_lights(plan, v);
    std::vector<size_t> own;
    for (size_t p = 0; p < plan.passes.size(); ++p) {
      const PassPlan& pass = plan.passes[p];
      if (pass.role != "shadow") continue;
      const auto same = std::find_if(drawn.begin(), drawn.end(), [&](const Drawn& d) {
        return d.toward == lights.at(pass.light) && d.pass->size == pass.size &&
               d.pass->back_faces == pass.back_faces;
      });
      renderers_[s]->share_shadow_map(p, same != drawn.end() ? same->map : nullptr);
      if (same == drawn.end()) own.push_back(p);
    }
    const SceneScope scope{bounds_, rects[s]};
    frame_.styles[s] = renderers_[s]->render(*gpu_mesh_, style_bounds_[s], v, false, &scope);
    for (size_t p : own)
      drawn.push_back({lights.at(plan.passes[p].light), &plan.passes[p], &renderers_[s]->pass_output(p)});
  }
  return frame_;
}

FloatImage SceneRenderer::object_image() const {
  if (objects_drawn_) return objects_->read_back(GBufferChannel::mean_curvature);
  const FloatImage normal = gbuffer_->read_back(GBufferChannel::normal);
  FloatImage out(normal.width, normal.height, 1, 0.0f);
  size_t first = 0;  // the one style on screen (or none): its first object stands for all of them
  for (size_t s = 0; s < styles_.size(); ++s)
    if (frame_.styles[s] && !styles_[s].objects.empty()) {
      first = styles_[s].objects.front() + 1;
      break;
    }
  for (uint32_t y = 0; y < normal.height; ++y)
    for (uint32_t x = 0; x < normal.width; ++x)
      if (normal.at(x, y, 3) > 0.5f) out.at(x, y) = static_cast<float>(first);
  return out;
}

FloatImage SceneRenderer::color() const {
  const VkExtent2D e = gbuffer_->extent();
  std::vector<std::optional<FloatImage>> colors(styles_.size());
  size_t shown = 0, last = 0;
  for (size_t s = 0; s < styles_.size(); ++s)
    if (frame_.styles[s]) {
      colors[s] = renderers_[s]->color();
      ++shown;
      last = s;
    }
  if (shown == 0) return FloatImage(e.width, e.height, 4, 0.0f);
  if (shown == 1) return *colors[last];
  const FloatImage numbers = objects_->read_back(GBufferChannel::mean_curvature);
  FloatImage out(e.width, e.height, 4, 0.0f);
  for (uint32_t y = 0; y < e.height; ++y)
    for (uint32_t x = 0; x < e.width; ++x) {
      const auto k = static_cast<size_t>(std::lround(numbers.at(x, y)));
      const FloatImage* from = nullptr;
      if (k > 0 && k <= style_of_object_.size()) {
        from = colors[style_of_object_[k - 1]] ? &*colors[style_of_object_[k - 1]] : nullptr;
      } else {
        for (size_t s = 0; s < styles_.size() && !from; ++s)
          if (colors[s] && styles_[s].plan->extend > 0 && renderers_[s]->scissor() &&
              contains(*renderers_[s]->scissor(), x, y) && colors[s]->at(x, y, 3) > 0.0f)
            from = &*colors[s];
      }
      if (from)
        for (uint32_t c = 0; c < 4; ++c) out.at(x, y, c) = from->at(x, y, c);
    }
  return out;
}

}  // namespace stylrun

// stylrun --scene: the scene's styles compiled, its objects drawn in one deferred frame per
// turntable step, and the outputs of a one-style run (image, sheet, validation, debug views,
// exported mesh and view) made for the whole frame or per style.
#include "scene_run.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "run_helpers.h"
#include "scene_file.h"
#include "stylrun/error.h"
#include "stylrun/image_io.h"
#include "stylrun/scene_renderer.h"
#include "stylrun/validation.h"
#include "stylrun/view_json.h"

namespace fs = std::filesystem;

namespace stylrun::cli {
namespace {

constexpr uint64_t kSceneFrameMemoryBudget = uint64_t{4} << 30;

struct CompiledStyle {
  std::string file;
  stylc::CompileResult compiled;
  StylePlan plan;
};

// The G-buffer (its union), the object pass, every style's pass outputs and the composite.
void check_frame_memory(const std::vector<std::unique_ptr<CompiledStyle>>& styles, const Options& o) {
  GBufferChannels channels{GBufferChannel::normal};
  uint64_t images = 2 + 2 + 2;  // depth buffers, the object image, read-backs
  for (const auto& s : styles) {
    for (GBufferChannel c : s->plan.gbuffer.list()) channels.insert(c);
    for (const PassPlan& p : s->plan.passes) images += p.outputs.size();
  }
  images += channels.size();
  const uint64_t bytes = uint64_t{o.width} * o.height * 16 * images;
  if (bytes > kSceneFrameMemoryBudget)
    throw Failure("--size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " needs about " +
                  std::to_string(bytes >> 20) + " MiB for this scene's " + std::to_string(images) +
                  " images, more than the " + std::to_string(kSceneFrameMemoryBudget >> 20) +
                  " MiB stylrun allows");
}

// A --light must name a light some style of the scene has (a typo would be silently ignored).
void check_light_overrides(const std::vector<std::unique_ptr<CompiledStyle>>& styles,
                           const ViewSettings& view) {
  for (const auto& [name, d] : view.light_overrides) {
    bool found = false;
    for (const auto& s : styles)
      for (const UniformMember& m : s->plan.uniforms)
        found = found || (m.semantic == "light" && m.light == name);
    if (!found)
      throw Failure("--light " + name + "=...: no style of the scene uses a light named '" + name + "'");
  }
}

// The frame as a one-style view.json gives it, for the whole scene: its sphere as `object` (what
// the camera frames and the shadow maps fit), each light from the first style on screen having it.
FrameUniforms scene_uniforms(const SceneFrame& frame) {
  FrameUniforms u;
  u.camera = frame.camera;
  u.view = frame.camera.view_uniform();
  u.object = {frame.scene.center, 1.0f / frame.scene.radius};
  for (const auto& s : frame.styles)
    if (s) {
      for (const auto& [name, l] : s->lights) u.lights.emplace(name, l);
      for (const auto& [name, m] : s->shadow_matrices) u.shadow_matrices.emplace(name, m);
    }
  return u;
}

std::string scene_json(const SceneRenderer& r, const SceneFrame& frame,
                       const std::vector<std::unique_ptr<CompiledStyle>>& styles,
                       const std::vector<SceneObject>& objects) {
  nlohmann::json j{{"objects", nlohmann::json::array()}, {"styles", nlohmann::json::array()}};
  std::vector<size_t> style_of(objects.size(), 0);
  for (size_t s = 0; s < r.style_count(); ++s) {
    nlohmann::json objs = nlohmann::json::array();
    for (size_t k : r.scene_style(s).objects) {
      objs.push_back(k);
      style_of[k] = s;
    }
    j["styles"].push_back({{"index", s},
                           {"file", styles[s]->file},
                           {"name", styles[s]->plan.name},
                           {"objects", objs},
                           {"drawn", frame.styles[s].has_value()},
                           {"views", "style_" + std::to_string(s)}});
  }
  size_t first = 0;  // the objects' triangles follow one another in the exported mesh
  for (size_t k = 0; k < objects.size(); ++k) {
    const size_t n = objects[k].mesh.triangle_count();
    j["objects"].push_back({{"index", k},
                            {"number", k + 1},
                            {"name", objects[k].name},
                            {"material", objects[k].material},
                            {"style", style_of[k]},
                            {"first_triangle", first},
                            {"triangles", n}});
    first += n;
  }
  j["object_image"] = "objects.exr: r = object index + 1, 0 in the background";
  return j.dump(2) + "\n";
}

void write_scene_views(const fs::path& dir, SceneRenderer& r, const SceneFrame& frame,
                       const std::vector<std::unique_ptr<CompiledStyle>>& styles,
                       const std::vector<SceneObject>& objects, StagedFiles& staged) {
  bool top = false;
  for (size_t s = 0; s < r.style_count(); ++s) {
    if (!frame.styles[s]) continue;
    // The G-buffer is the scene's, written once at the top with the scene's view.json.
    if (!top) write_debug_views(dir, r.style(s), nullptr, scene_uniforms(frame), staged, true);
    top = true;
    write_debug_views(dir / ("style_" + std::to_string(s)), r.style(s), &styles[s]->compiled,
                      *frame.styles[s], staged, false);
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Failure("cannot make the folder " + dir.string() + ": " + ec.message());
  const FloatImage numbers = r.object_image();
  write_exr(staged.stage(dir / "objects.exr"), numbers);
  FloatImage grey(numbers.width, numbers.height, 1, 0.0f);
  for (size_t i = 0; i < numbers.pixels.size(); ++i)
    grey.pixels[i] = numbers.pixels[i] / static_cast<float>(objects.size());
  write_png(staged.stage(dir / "objects.png"), grey);
  const fs::path json = staged.stage(dir / "scene.json");
  std::ofstream out(json);
  out << scene_json(r, frame, styles, objects);
  if (!out.flush()) throw Failure("cannot write " + (dir / "scene.json").string());
}

void print_timing(SceneRenderer& r, const ViewSettings& view, const Options& o, const Context& ctx) {
  std::vector<double> gbuffer, objects, total, shadow_total;
  std::vector<std::vector<double>> style(r.style_count()), shadow(r.style_count());
  for (int k = 0; k < o.repeat; ++k) {
    const SceneFrame& f = r.render(view);
    double sum = r.gbuffer_ms().value_or(0) + r.objects_ms().value_or(0), shadows = 0;
    if (r.gbuffer_ms()) gbuffer.push_back(*r.gbuffer_ms());
    if (r.objects_ms()) objects.push_back(*r.objects_ms());
    for (size_t s = 0; s < r.style_count(); ++s)
      if (f.styles[s] && r.style(s).style_ms()) {
        style[s].push_back(*r.style(s).style_ms());
        sum += *r.style(s).style_ms();
        // Its shadow maps' share (the style's time includes them).
        double maps = 0;
        bool any = false;
        for (size_t p = 0; p < r.style(s).plan().passes.size(); ++p)
          if (r.style(s).plan().passes[p].role == "shadow" && r.style(s).pass_ms()[p]) {
            maps += *r.style(s).pass_ms()[p];
            any = true;
          }
        if (any) shadow[s].push_back(maps);
        shadows += maps;
      }
    total.push_back(sum);
    if (std::any_of(shadow.begin(), shadow.end(), [](const std::vector<double>& v) { return !v.empty(); }))
      shadow_total.push_back(shadows);
  }
  auto line = [](const std::string& what, std::vector<double> ms) {
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    std::printf("%s ms: min %.3f median %.3f max %.3f\n", what.c_str(), ms.front(), ms[ms.size() / 2],
                ms.back());
  };
  std::printf("timing: %d frames at %ux%u on %s\n", o.repeat, o.width, o.height,
              ctx.driver_description().c_str());
  line("gbuffer", gbuffer);
  line("objects", objects);
  for (size_t s = 0; s < r.style_count(); ++s) {
    line("style " + std::to_string(s) + " '" + r.style(s).plan().name + "'", style[s]);
    line("  of which its shadow maps", shadow[s]);
  }
  line("frame", total);
  line("  of which shadow maps", shadow_total);
}

}  // namespace

int run_scene(const Options& o) {
  std::string ext = fs::path(o.scene).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  SceneSpec spec = ext == ".gltf" || ext == ".glb"
                       ? load_scene_gltf(o.scene, o.bindings, o.default_style, o.mesh_options)
                       : load_scene_file(o.scene, o.mesh_options);
  std::vector<fs::path> inputs = spec.inputs;
  inputs.push_back(o.scene);
  inputs.insert(inputs.end(), spec.styles.begin(), spec.styles.end());
  refuse_overwriting_inputs(o, inputs);
  for (const std::string& w : spec.warnings) std::cerr << "stylrun: warning: " << w << "\n";
  std::vector<std::unique_ptr<CompiledStyle>> styles;
  for (const std::string& file : spec.styles) {
    auto s = std::make_unique<CompiledStyle>(CompiledStyle{file, compile_style(file, o.quality), {}});
    s->plan = plan_from(s->compiled);
    styles.push_back(std::move(s));
  }
  check_frame_memory(styles, o);
  check_light_overrides(styles, o.view);
  ContextOptions copts;
  copts.device = o.device;
  copts.validation = o.vulkan_validation;
  Context ctx(copts);
  std::vector<SceneStyle> bound;
  for (size_t s = 0; s < styles.size(); ++s) bound.push_back({&styles[s]->plan, spec.style_objects[s]});
  SceneRenderer renderer(ctx, spec.objects, std::move(bound), {o.width, o.height});
  StagedFiles staged;
  if (!o.export_mesh.empty()) save_gltf(renderer.merged_mesh(), staged.stage(o.export_mesh));
  bool all_valid = true;
  std::optional<ContactSheet> sheet = turntable_sheet(o);
  for (int i = 0; i < o.frames; ++i) {
    ViewSettings view = turntable_view(o, i);
    // The scene's lights (glTF, scene file) unless the command line turns one itself.
    for (const auto& [name, d] : spec.lights) view.light_overrides.emplace(name, d);
    const SceneFrame& frame = renderer.render(view);
    if (o.validate) {
      if (o.frames > 1) std::cout << "frame " << i << "\n";
      for (size_t s = 0; s < styles.size(); ++s) {
        std::cout << "style " << s << " '" << styles[s]->plan.name << "' (" << styles[s]->file << "): ";
        if (!frame.styles[s]) {
          std::cout << "no object on screen, not drawn\n";
          continue;
        }
        const ValidationReport report =
            validate(renderer.style(s), styles[s]->compiled, *frame.styles[s], o.tolerance);
        std::cout << "\n" << report.text();
        all_valid = all_valid && report.passed();
      }
    }
    if (!o.debug_views.empty() && i == 0)
      write_scene_views(o.debug_views, renderer, frame, styles, spec.objects, staged);
    if (!o.export_view.empty() && i == 0) write_view_json(o.export_view, scene_uniforms(frame), staged);
    if (o.repeat > 0 && i == 0) print_timing(renderer, view, o, ctx);
    if (!o.output.empty()) {
      if (o.repeat > 0 && i == 0) renderer.render(view);  // the timing rendered other frames since
      const FloatImage img = over_background(renderer.color(), o.background);
      const fs::path path = o.frames > 1 ? numbered(o.output, i) : fs::path(o.output);
      write_image(staged.stage(path), img);
      if (sheet) sheet->add(static_cast<size_t>(i), img);
    }
  }
  if (sheet)
    write_image(staged.stage(numbered(o.output, 0, "_sheet")), over_background(sheet->image(), o.background));
  if (ctx.validation_message_count() > 0)
    throw Failure(std::to_string(ctx.validation_message_count()) + " Vulkan validation message(s)");
  staged.commit();
  return all_valid ? 0 : 1;
}

}  // namespace stylrun::cli

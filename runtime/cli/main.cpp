// stylrun: renders a mesh with a style on headless Vulkan and checks it against the CPU
// reference. Exit status: 0 success, 1 errors (input, device, validation), 2 usage errors.
#include <charconv>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "corpus.h"
#include "images.h"
#include "options.h"
#include "stylrun/live_server.h"
#include "run_helpers.h"
#include "scene_run.h"
#include "staged_files.h"
#include "stylc/compiler.h"
#include "stylrun/error.h"
#include "stylrun/image_io.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_smoothing.h"
#include "stylrun/style_renderer.h"
#include "stylrun/validation.h"
#include "stylrun/view_json.h"

namespace fs = std::filesystem;
using namespace stylrun;

namespace stylrun::cli {

stylc::CompileResult compile_style(const std::string& path, const std::vector<std::string>& quality, bool forward) {
  stylc::CompileOptions o;
  o.style_path = path;
  o.quality.settings = quality;
  o.mode = forward ? stylc::ShadingMode::Forward : stylc::ShadingMode::Deferred;
  o.target = "spirv";
  o.output_path = fs::path(path).stem().string() + ".spv";
  stylc::CompileResult r = stylc::compile(o);
  std::cerr << r.diagnostics_text;
  if (!r.ok) throw Failure("the style has errors");
  return r;
}

void write_image(const fs::path& path, const FloatImage& img) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".exr") write_exr(path, img);
  else write_png(path, img);
}

// OUT.png -> OUT_0003.png
fs::path numbered(const fs::path& out, int i, const char* suffix) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "_%04d", i);
  return out.parent_path() / (out.stem().string() + (suffix ? suffix : buf) + out.extension().string());
}

std::string node_name(const stylc::CompileResult& c, const stylc::ir::Node& n) {
  std::string s = std::string("param_") + stylc::ir::op_name(n.op);
  if (n.light().valid()) s += "_" + c.module.light(n.light()).name;
  if (n.noise().valid()) s += "_" + c.module.noise(n.noise()).name;
  // `outside` of layers with different extends: one view each, named by the width.
  if (n.op == stylc::ir::Op::Outside) {
    char w[32];
    s += "_" + std::string(w, std::to_chars(w, w + sizeof w, n.value).ptr);
  }
  return s;
}

void write_debug_views(const fs::path& dir, StyleRenderer& renderer, const stylc::CompileResult* compiled,
                       const FrameUniforms& frame, StagedFiles& staged, bool with_gbuffer) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Failure("cannot make the folder " + dir.string() + ": " + ec.message());
  const auto write_exr = [&](const fs::path& path, const FloatImage& img) { stylrun::write_exr(staged.stage(path), img); };
  const auto write_png = [&](const fs::path& path, const FloatImage& img) { stylrun::write_png(staged.stage(path), img); };
  const GBuffer& g = renderer.gbuffer();
  const FloatImage normal = g.read_back(GBufferChannel::normal);
  for (GBufferChannel ch : with_gbuffer ? g.channels().list() : std::vector<GBufferChannel>{}) {
    const FloatImage img = g.read_back(ch);
    const std::string name = std::string("gbuffer_") + channel_name(ch);
    write_exr(dir / (name + ".exr"), img);
    const bool vector = ch == GBufferChannel::normal || ch == GBufferChannel::tangent;
    write_png(dir / (name + ".png"), vector ? cli::signed_rgb(img)
                                            : ch == GBufferChannel::position ? cli::signed_rgb(img)
                                                                             : cli::normalized_grey(img, 0, &normal));
  }
  if (with_gbuffer && g.channels().contains(GBufferChannel::depth)) {
    const FloatImage depth = g.read_back(GBufferChannel::depth);
    FloatImage p(depth.width, depth.height, 4, 0.0f);
    for (uint32_t y = 0; y < depth.height; ++y)
      for (uint32_t x = 0; x < depth.width; ++x) {
        if (normal.at(x, y, 3) < 0.5f) continue;
        const float d = depth.at(x, y), nx = (x + 0.5f) / depth.width * 2 - 1, ny = 1 - (y + 0.5f) / depth.height * 2;
        p.at(x, y, 0) = nx * frame.view.x * d;
        p.at(x, y, 1) = ny * frame.view.y * d;
        p.at(x, y, 2) = -d;
        p.at(x, y, 3) = 1;
      }
    write_exr(dir / "view_position.exr", p);
    write_png(dir / "view_position.png", cli::normalized_grey(p, 2, &normal));
  }
  if (compiled) {
    auto grey = [&](stylc::ir::NodeId id, const std::string& name) {
      std::string error;
      auto spirv = stylc::compile_debug_view(*compiled, id, error);
      if (!spirv) throw Failure("debug view '" + name + "': " + error);
      const FloatImage img = renderer.run_with(*spirv, name);
      write_exr(dir / (name + ".exr"), img);
      write_png(dir / (name + ".png"), img);
    };
    for (stylc::ir::NodeId id = 0; id < compiled->module.nodes.size(); ++id) {
      // Every base parametrization (the op table says which), and every noise, plain or smeared.
      const stylc::ir::Node& n = compiled->module.nodes[id];
      if (stylc::ir::op_info(n.op).parametrization || n.noise().valid()) grey(id, node_name(*compiled, n));
    }
    for (const auto& layer : compiled->module.layers) grey(layer.behavior, "layer_" + layer.name);
    // The distance passes' last images, as the distance the style pass reads at each pixel.
    const stylc::DistanceWork& distance = compiled->module.passes.distance;
    for (const char* flood : {"contour", "centre"}) {
      if (!distance.contour || (!distance.centre && std::string(flood) == "centre")) continue;
      const std::string last = std::string(flood) + "_jump" + std::to_string(distance.settings.steps.size() - 1);
      const FloatImage d = cli::flood_distances(renderer.read_output(last), normal.width, normal.height, distance.settings.reach);
      write_exr(dir / ("distance_" + std::string(flood) + ".exr"), d);
      write_png(dir / ("distance_" + std::string(flood) + ".png"), cli::normalized_grey(d, 0, &d));
    }
  }
  write_view_json(dir / "view.json", frame, staged);
}

// The frame's view.json (stylrun/view_json.h), staged.
void write_view_json(const fs::path& path, const FrameUniforms& frame, StagedFiles& staged) {
  const fs::path staged_path = staged.stage(path);
  std::ofstream out(staged_path);
  out << view_json_text(frame);
  if (!out.flush()) throw Failure("cannot write " + path.string());
}

ViewSettings turntable_view(const Options& o, int i) {
  ViewSettings view = o.view;
  const float turn = 360.0f * static_cast<float>(i) / static_cast<float>(o.frames);
  if (o.orbit == cli::Options::Orbit::Camera) view.orbit.azimuth_deg += turn;
  else view.light_orbit_deg += turn;
  return view;
}

void refuse_overwriting_inputs(const Options& o, const std::vector<fs::path>& inputs) {
  const auto same = [](const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
  };
  for (const auto& [option, output] : {std::pair<const char*, const std::string*>{"-o", &o.output},
                                       {"--export-mesh", &o.export_mesh}, {"--export-view", &o.export_view}}) {
    if (output->empty()) continue;
    for (const fs::path& input : inputs)
      if (same(*output, input))
        throw Failure(std::string(option) + " " + *output + " is an input of this run (" + input.string() +
                      "): refused, nothing written");
  }
}

std::optional<ContactSheet> turntable_sheet(const Options& o) {
  // Cells of at most 256 pixels, the sheet at most 2048 a side (1024 frames: 64-pixel cells).
  const auto columns = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(o.frames))));
  const uint32_t cell = std::clamp<uint32_t>(2048 / columns, 16, 256);
  std::optional<ContactSheet> sheet;
  if (o.frames > 1 && !o.output.empty()) sheet.emplace(static_cast<size_t>(o.frames), o.width, o.height, 4, cell);
  return sheet;
}

}  // namespace stylrun::cli

namespace {

using namespace cli;

// The style a manifest was compiled from: "file" is relative to the manifest's folder, like its
// shaders; "source" (the path as stylc was given it) is only a fallback for manifests written
// before "file" existed.
fs::path manifest_style_file(const std::string& manifest) {
  std::ifstream in(manifest);
  const auto m = nlohmann::json::parse(in, nullptr, false);  // load_plan() has parsed it already
  const nlohmann::json* style = !m.is_discarded() && m.is_object() && m.contains("style") ? &m.at("style") : nullptr;
  if (style && style->is_object() && style->contains("file") && style->at("file").is_string())
    return fs::path(manifest).parent_path() / style->at("file").get<std::string>();
  if (style && style->is_object() && style->contains("source") && style->at("source").is_string())
    return fs::path(style->at("source").get<std::string>());
  throw Failure(manifest + ": style.file (a string) is needed to find the style for --validate or --debug-views");
}

// What the G-buffer, the passes' outputs and the read-backs of one frame take, checked before any
// of it is allocated: an image 8193 pixels square would otherwise ask for gigabytes.
constexpr uint64_t kFrameMemoryBudget = uint64_t{4} << 30;

void check_frame_memory(const StylePlan& plan, const cli::Options& o) {
  uint64_t images = plan.gbuffer.list().size() + 2;  // the channels, a depth buffer, a read-back
  for (const PassPlan& p : plan.passes) images += p.outputs.size();
  const uint64_t bytes = uint64_t{o.width} * o.height * 16 * images;  // RGBA32F
  if (bytes > kFrameMemoryBudget)
    throw Failure("--size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " needs about " +
                  std::to_string(bytes >> 20) + " MiB for this style's " + std::to_string(images) +
                  " images, more than the " + std::to_string(kFrameMemoryBudget >> 20) + " MiB stylrun allows");
}

// From an explicit camera distance the mesh may be far too small to see: say so rather than
// write an empty image.
void check_visible(const BoundingSphere& bounds, const cli::Options& o) {
  if (!o.view.orbit.distance) return;
  const float half = std::tan(glm::radians(o.view.orbit.fov_y_deg) * 0.5f);
  const float pixels = bounds.radius / (*o.view.orbit.distance * half) * static_cast<float>(o.height) * 0.5f;
  if (pixels < 0.5f)
    throw Failure("from camera distance " + std::to_string(*o.view.orbit.distance) + " the mesh (bounding radius " +
                  std::to_string(bounds.radius) + ") is smaller than a pixel");
}

// Whole frames again (G-buffer and style pass), the first one's JIT warm-up excluded: median
// and spread, since lavapipe shares the CPU with everything else.
void print_timing(StyleRenderer& renderer, const GpuMesh& mesh, const BoundingSphere& bounds, const ViewSettings& view,
                  const cli::Options& o, const Context& ctx) {
  std::vector<double> gbuffer, style;
  for (int k = 0; k < o.repeat; ++k) {
    renderer.render(mesh, bounds, view);
    if (renderer.gbuffer_ms()) gbuffer.push_back(*renderer.gbuffer_ms());
    if (renderer.style_ms()) style.push_back(*renderer.style_ms());
  }
  auto line = [](const char* what, std::vector<double> ms) {
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    std::printf("%s ms: min %.3f median %.3f max %.3f\n", what, ms.front(), ms[ms.size() / 2], ms.back());
  };
  std::printf("timing: %d frames at %ux%u on %s\n", o.repeat, o.width, o.height, ctx.driver_description().c_str());
  line("gbuffer", gbuffer);
  line("style", style);
}

int run(const cli::Options& o) {
  std::optional<stylc::CompileResult> compiled;
  StylePlan plan;
  if (!o.style.empty()) {
    compiled = compile_style(o.style, o.quality, o.forward);
    plan = plan_from(*compiled);
  } else {
    plan = load_plan(o.manifest);
    if (plan.forward && (o.validate || !o.debug_views.empty()))
      throw Failure(o.manifest + " is a forward style: --validate and --debug-views check deferred passes against the CPU reference");
    if (o.validate || !o.debug_views.empty()) {
      // The reference (and per-node debug views) need the style itself: the manifest names it.
      const fs::path source = manifest_style_file(o.manifest);
      std::ifstream in(o.manifest);
      const auto m = nlohmann::json::parse(in, nullptr, false);
      // With the quality settings it was compiled with, or the reference would be another style's.
      std::vector<std::string> settings;
      if (!m.is_discarded() && m.contains("style") && m.at("style").contains("quality_settings")) {
        const auto& q = m.at("style").at("quality_settings");
        for (const auto& v : q.is_array() ? q : nlohmann::json::array()) {
          if (!v.is_string()) throw Failure(o.manifest + ": style.quality_settings must be strings");
          settings.push_back(v.get<std::string>());
        }
      }
      compiled = compile_style(source.string(), settings);
      // The style found must be the one the manifest was compiled from: another one would be
      // validated against (and its debug views bound to) resources that are not there.
      const StylePlan again = plan_from(*compiled);
      std::string why;
      if (again.gbuffer.bits() != plan.gbuffer.bits()) why = "it reads other G-buffer images";
      else if (again.uniform_size != plan.uniform_size || again.uniforms.size() != plan.uniforms.size()) why = "its uniform block differs";
      for (size_t i = 0; why.empty() && i < plan.uniforms.size(); ++i) {
        const UniformMember &a = again.uniforms[i], &b = plan.uniforms[i];
        if (a.name != b.name || a.semantic != b.semantic || a.offset != b.offset || a.light != b.light || a.param != b.param)
          why = "its uniform block differs at member '" + b.name + "'";
      }
      if (why.empty() && again.passes.size() != plan.passes.size()) why = "it has other passes";
      for (size_t i = 0; why.empty() && i < plan.passes.size(); ++i)
        if (again.passes[i].inputs != plan.passes[i].inputs) why = "pass '" + plan.passes[i].name + "' binds other resources";
      if (!why.empty())
        throw Failure("the manifest's style '" + source.string() + "' is not the style " + o.manifest +
                      " was compiled from (" + why + ")");
    }
  }
  check_frame_memory(plan, o);
  refuse_overwriting_inputs(o, {o.mesh, o.style.empty() ? o.manifest : o.style});
  Mesh mesh = load_mesh(o.mesh, o.mesh_options);
  for (const std::string& w : mesh.warnings) std::cerr << "stylrun: warning: " << o.mesh << ": " << w << "\n";
  apply_surface_scale(mesh, plan.surface_scale);  // before the upload and --export-mesh: both carry it
  const BoundingSphere bounds = bounding_sphere(mesh);
  check_visible(bounds, o);
  ContextOptions copts;
  copts.device = o.device;
  copts.validation = o.vulkan_validation;
  Context ctx(copts);
  GpuMesh gpu_mesh(ctx, mesh);
  StyleRenderer renderer(ctx, plan, {o.width, o.height});
  StagedFiles staged;
  if (!o.export_mesh.empty()) save_gltf(mesh, staged.stage(o.export_mesh));

  bool all_valid = true;
  // Frames are written as they are rendered and drawn into the sheet; none is kept.
  std::optional<cli::ContactSheet> sheet = turntable_sheet(o);
  for (int i = 0; i < o.frames; ++i) {
    const ViewSettings view = turntable_view(o, i);
    const FrameUniforms frame = renderer.render(gpu_mesh, bounds, view);
    if (o.validate) {
      ValidationReport report = validate(renderer, *compiled, frame, o.tolerance);
      std::cout << (o.frames > 1 ? "frame " + std::to_string(i) + "\n" : "") << report.text();
      all_valid = all_valid && report.passed();
    }
    if (!o.debug_views.empty() && i == 0)
      write_debug_views(o.debug_views, renderer, compiled ? &*compiled : nullptr, frame, staged, true);
    if (!o.export_view.empty() && i == 0) write_view_json(o.export_view, frame, staged);
    if (!o.write_corpus.empty() && i == 0)
      cli::write_corpus_entry(o.write_corpus, *compiled, renderer, frame, ctx.driver_description(), o.tolerance);
    if (o.repeat > 0 && i == 0) print_timing(renderer, gpu_mesh, bounds, view, o, ctx);
    if (!o.output.empty()) {
      const FloatImage img = cli::over_background(renderer.color(), o.background);
      const fs::path path = o.frames > 1 ? numbered(o.output, i) : fs::path(o.output);
      write_image(staged.stage(path), img);
      if (sheet) sheet->add(static_cast<size_t>(i), img);
    }
  }
  // Empty cells of the sheet take the background too.
  if (sheet) write_image(staged.stage(numbered(o.output, 0, "_sheet")), cli::over_background(sheet->image(), o.background));
  if (ctx.validation_message_count() > 0)
    throw Failure(std::to_string(ctx.validation_message_count()) + " Vulkan validation message(s)");
  staged.commit();
  return all_valid ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  cli::Options options;
  try {
    options = cli::parse_options(argc, argv);
  } catch (const cli::UsageError& e) {
    std::cerr << "stylrun: error: " << e.what() << "\nstylrun: note: run 'stylrun --help' for usage\n";
    return 2;
  }
  if (options.help) {
    std::cout << cli::kHelp;
    return 0;
  }
  if (options.version) {
    std::cout << "stylrun " << stylc::version() << "\n";
    return 0;
  }
  try {
    if (options.list_devices) {
      for (const DeviceInfo& d : list_devices())
        std::cout << d.index << ": " << d.name << " (" << device_type_name(d.type) << ")\n";
      return 0;
    }
    if (options.serve) {
      LiveOptions live;
      live.style = options.style;
      live.mesh = options.mesh;
      live.mesh_options = options.mesh_options;
      live.width = options.width;
      live.height = options.height;
      live.port = options.port;
      live.quality = options.quality;
      live.device = options.device;
      serve_live(live, [](const std::string& url) { std::cout << url << std::endl; });
      return 0;
    }
    if (!options.check_corpus.empty()) {
      ContextOptions copts;
      copts.device = options.device;
      Context ctx(copts);
      return cli::check_corpus(options.check_corpus, ctx, std::cout) ? 0 : 1;
    }
    return options.scene.empty() ? run(options) : cli::run_scene(options);
  } catch (const std::exception& e) {
    std::cerr << "stylrun: error: " << e.what() << "\n";
    return 1;
  }
}

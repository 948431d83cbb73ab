// stylc_bench_artist_loop: the artist's loop at 512x512 — save the style file, see the new
// image. For a two-layer style (artist-two-layer.yaml), from the moment the edited file is
// written to the new image read back: in-process (inotify wake-up, compile, plan, renderer
// and pipeline creation, first frame, read-back) and through the command lines. lavapipe
// JIT-compiles a shader at its first draw, not at pipeline creation, so the first frame is
// measured with MESA_SHADER_CACHE_DISABLE=true (no disk cache hides the JIT) and steady
// frames separately. Writes DIR/artist-loop.md.
#include <sys/inotify.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "bench/harness.h"
#include "process_timer.h"
#include "study_util.h"

namespace fs = std::filesystem;
using namespace stylrun;
using namespace stylbench;

namespace {

constexpr uint32_t kSize = 512;
constexpr double kGoalMs = 100;

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// Edit i of the loop: even edits change a constant of the edge behavior (new shader code),
// odd ones a colour stop of the base map (same code, new atlas).
std::string edited(const std::string& templ, int i, int& last_scale, int& last_color) {
  if (i % 2 == 0) last_scale = 99 - i;
  else last_color = 0x40 + 8 * i;
  char color[16];
  std::snprintf(color, sizeof color, "#d8%02x2a", last_color & 0xff);
  // The template's own values are "* 0.99" and "#d8692a"; both occur once.
  return replace_all(replace_all(templ, "* 0.99", "* 0." + std::to_string(last_scale)), "\"#d8692a\"", "\"" + std::string(color) + "\"");
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

struct Edit {
  bool shader_change = false;
  double detect = 0, compile = 0, plan = 0, renderer = 0, first_frame = 0, read_back = 0, total = 0;
  double first_gbuffer_gpu = 0, first_style_gpu = 0;
  stylc::StageTimings stages;
  std::vector<double> steady_wall, steady_gpu, steady_gbuffer_gpu, steady_style_gpu;
};

struct CliEdit {
  bool shader_change = false;
  double chain = 0, stylc = 0, stylrun_manifest = 0, stylrun_style = 0;
};

}  // namespace

int main(int argc, char** argv) try {
  // Before any Vulkan: no disk cache, so every new shader is JIT-compiled as on a first run.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  const bench::Options opt = bench::parse_options(
      argc, argv,
      "stylc_bench_artist_loop [--repeats N] [--out DIR]\n"
      "Writes DIR/artist-loop.md: edit-to-image time at 512x512 (--size is ignored: the loop is defined at 512x512).");
  fs::create_directories(opt.out);
  load_line();
  const std::string templ = read_text(fs::path(bench::source_dir()) / "bench/cost/artist-two-layer.yaml");
  const fs::path dir = fs::temp_directory_path() / ("stylc-artist-loop-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path style = dir / "artist-two-layer.yaml";
  int scale = 99, color = 0x69;
  write_file(style, edited(templ, 0, scale, color));

  const bench::Scene scene("builtin:knot");
  const Context& ctx = scene.context();
  const GpuMesh& gpu_mesh = scene.gpu_mesh();
  const BoundingSphere& bounds = scene.bounds();
  const ViewSettings& view = scene.view();

  const int inotify = inotify_init1(IN_CLOEXEC);
  if (inotify < 0 || inotify_add_watch(inotify, dir.c_str(), IN_CLOSE_WRITE) < 0) throw std::runtime_error("inotify failed");
  const int edits = 2 * opt.repeats + 1;  // edit 0 warms up the process (first compile, first Vulkan objects)
  std::vector<Edit> loop;
  std::unique_ptr<StylePlan> plan;
  std::unique_ptr<StyleRenderer> renderer;
  for (int i = 0; i < edits; ++i) {
    Edit e;
    e.shader_change = i % 2 == 0;
    const std::string text = edited(templ, i, scale, color);
    const double t0 = now_ms();
    write_file(style, text);
    alignas(inotify_event) char buf[4096];
    if (read(inotify, buf, sizeof buf) <= 0) throw std::runtime_error("inotify read failed");
    const double t1 = now_ms();
    stylc::CompileOptions o;
    o.style_path = style.string();
    o.target = "spirv";
    o.output_path = (dir / "out.spv").string();
    const stylc::CompileResult c = stylc::compile(o);
    if (!c.ok) throw std::runtime_error("the edited style does not compile:\n" + c.diagnostics_text);
    const double t2 = now_ms();
    renderer.reset();  // the old pipelines go; a tool would replace them the same way
    plan = std::make_unique<StylePlan>(plan_from(c));
    const double t3 = now_ms();
    renderer = std::make_unique<StyleRenderer>(ctx, *plan, VkExtent2D{kSize, kSize});
    const double t4 = now_ms();
    renderer->render(gpu_mesh, bounds, view);
    const double t5 = now_ms();
    const FloatImage image = renderer->color();
    const double t6 = now_ms();
    e.detect = t1 - t0, e.compile = t2 - t1, e.plan = t3 - t2, e.renderer = t4 - t3, e.first_frame = t5 - t4;
    e.read_back = t6 - t5, e.total = t6 - t0, e.stages = c.timings;
    e.first_gbuffer_gpu = renderer->gbuffer_ms().value_or(0);
    e.first_style_gpu = renderer->style_ms().value_or(0);
    for (int k = 0; k < 5; ++k) {
      const double s0 = now_ms();
      renderer->render(gpu_mesh, bounds, view);
      renderer->color();
      e.steady_wall.push_back(now_ms() - s0);
      e.steady_gbuffer_gpu.push_back(renderer->gbuffer_ms().value_or(0));
      e.steady_style_gpu.push_back(renderer->style_ms().value_or(0));
      e.steady_gpu.push_back(e.steady_gbuffer_gpu.back() + e.steady_style_gpu.back());
    }
    if (i > 0) loop.push_back(e);
  }
  renderer.reset();
  close(inotify);

  // The same edits through the command lines: stylc then stylrun on its manifest, and
  // stylrun compiling the style itself.
  std::vector<CliEdit> cli;
  const std::string size = std::to_string(kSize) + "x" + std::to_string(kSize);
  const std::string png = (dir / "out.png").string();
  for (int i = 0; i < edits; ++i) {
    CliEdit e;
    e.shader_change = i % 2 == 0;
    write_file(style, edited(templ, i, scale, color));
    const ProcessRun a = time_process({STYLC_BINARY, style.string(), "--target", "spirv", "-o", (dir / "out.spv").string()});
    const ProcessRun b = time_process({STYLRUN_BINARY, "--manifest", (dir / "out.json").string(), "--mesh", "builtin:knot",
                                       "--size", size, "-o", png});
    e.stylc = a.ms, e.stylrun_manifest = b.ms, e.chain = a.ms + b.ms;
    write_file(style, edited(templ, i, scale, color));
    const ProcessRun s = time_process({STYLRUN_BINARY, style.string(), "--mesh", "builtin:knot", "--size", size, "-o", png});
    if (a.status != 0 || b.status != 0 || s.status != 0) throw std::runtime_error("a command line failed");
    e.stylrun_style = s.ms;
    if (i > 0) cli.push_back(e);
  }
  fs::remove_all(dir);

  auto col = [](const std::vector<Edit>& v, bool shader, auto get) {
    std::vector<double> out;
    for (const Edit& e : v)
      if (e.shader_change == shader) out.push_back(get(e));
    return bench::summarize(out);
  };
  auto ccol = [](const std::vector<CliEdit>& v, bool shader, auto get) {
    std::vector<double> out;
    for (const CliEdit& e : v)
      if (e.shader_change == shader) out.push_back(get(e));
    return bench::summarize(out);
  };
  auto fmt = [](const bench::Timing& t) { return bench::ms_spread(t.min, t.median, t.max); };
  std::ostringstream md;
  md << "## The artist's loop\n\n"
     << "Measured by `stylc_bench_artist_loop` (bench/cost): " << bench::machine_line(bench::describe_machine(ctx)) << ", " << load_line()
     << ", MESA_SHADER_CACHE_DISABLE=" << std::getenv("MESA_SHADER_CACHE_DISABLE") << ". `bench/cost/artist-two-layer.yaml` "
     << "(edge-light's two layers: diffuse, and silhouette or curvature masked by the unlit side) on `builtin:knot` at "
     << kSize << "x" << kSize << ". Each edit rewrites the style file; times run from the end of the write to the new "
     << "image in host memory. **Shader edits** change a constant of a behavior (new GLSL, new SPIR-V, a new shader for "
     << "lavapipe to JIT-compile); **map edits** change a colour stop (new atlas, the same shader code). " << opt.repeats
     << " edits of each kind after one warm-up edit, median (min – max) in ms.\n\n"
     << "### In-process (one process holding the Vulkan device, as an editor's preview would)\n\n"
     << "| step | shader edit | map edit |\n|---|---|---|\n";
  auto row = [&](const char* name, auto get) {
    md << "| " << name << " | " << fmt(col(loop, true, get)) << " | " << fmt(col(loop, false, get)) << " |\n";
  };
  row("inotify wake-up", [](const Edit& e) { return e.detect; });
  row("compile (stylc::compile, total)", [](const Edit& e) { return e.compile; });
  row("  front-end", [](const Edit& e) { return e.stages.front_end; });
  row("  bake", [](const Edit& e) { return e.stages.bake; });
  row("  emit", [](const Edit& e) { return e.stages.emit; });
  row("  glslang", [](const Edit& e) { return e.stages.glslang; });
  row("  SPIRV-Tools", [](const Edit& e) { return e.stages.spirv_tools; });
  row("plan (manifest parsed)", [](const Edit& e) { return e.plan; });
  row("renderer: G-buffer, atlas upload, pipeline creation", [](const Edit& e) { return e.renderer; });
  row("first frame (wall; lavapipe JIT-compiles here)", [](const Edit& e) { return e.first_frame; });
  row("  of which G-buffer GPU", [](const Edit& e) { return e.first_gbuffer_gpu; });
  row("  of which style pass GPU", [](const Edit& e) { return e.first_style_gpu; });
  row("read-back", [](const Edit& e) { return e.read_back; });
  row("**edit to image**", [](const Edit& e) { return e.total; });
  row("steady frame after it (wall, render + read-back)", [](const Edit& e) { return bench::summarize(e.steady_wall).median; });
  row("steady frame (GPU: G-buffer + style)", [](const Edit& e) { return bench::summarize(e.steady_gpu).median; });
  row("  of which G-buffer GPU", [](const Edit& e) { return bench::summarize(e.steady_gbuffer_gpu).median; });
  row("  of which style pass GPU", [](const Edit& e) { return bench::summarize(e.steady_style_gpu).median; });
  md << "\n### Through the command lines (each a new process)\n\n| command | shader edit | map edit |\n|---|---|---|\n";
  auto crow = [&](const char* name, auto get) {
    md << "| " << name << " | " << fmt(ccol(cli, true, get)) << " | " << fmt(ccol(cli, false, get)) << " |\n";
  };
  crow("`stylc STYLE --target spirv -o OUT.spv`", [](const CliEdit& e) { return e.stylc; });
  crow("`stylrun --manifest OUT.json --size 512x512 -o OUT.png`", [](const CliEdit& e) { return e.stylrun_manifest; });
  crow("**both, edit to PNG**", [](const CliEdit& e) { return e.chain; });
  crow("**`stylrun STYLE --size 512x512 -o OUT.png`** (compiles in-process)", [](const CliEdit& e) { return e.stylrun_style; });

  const bench::Timing shader = col(loop, true, [](const Edit& e) { return e.total; });
  const bench::Timing map = col(loop, false, [](const Edit& e) { return e.total; });
  const double jit = col(loop, true, [](const Edit& e) { return e.first_frame; }).median -
                     col(loop, true, [](const Edit& e) { return bench::summarize(e.steady_wall).median; }).median;
  auto med = [&](bool shader, auto get) { return col(loop, shader, get).median; };
  const double gbuffer_jit = med(true, [](const Edit& e) { return e.first_gbuffer_gpu; }) -
                             med(true, [](const Edit& e) { return bench::summarize(e.steady_gbuffer_gpu).median; });
  const double style_jit = med(true, [](const Edit& e) { return e.first_style_gpu; }) -
                           med(true, [](const Edit& e) { return bench::summarize(e.steady_style_gpu).median; });
  const double compile_ms = med(true, [](const Edit& e) { return e.compile; });
  const double glslang_ms = med(true, [](const Edit& e) { return e.stages.glslang; });
  const double spirv_tools_ms = med(true, [](const Edit& e) { return e.stages.spirv_tools; });
  const double setup_ms = med(true, [](const Edit& e) { return e.renderer + e.plan; });
  const double readback_ms = med(true, [](const Edit& e) { return e.read_back; });
  const bench::Timing single = ccol(cli, true, [](const CliEdit& e) { return e.stylrun_style; });
  md << "\n**Goal: " << kGoalMs << " ms from saving the file to the new image for a two-layer style.** In-process: **"
     << (shader.median <= kGoalMs && map.median <= kGoalMs ? "met" : "not met") << "** (" << bench::fixed(shader.median, 1)
     << " ms for a shader edit, " << bench::fixed(map.median, 1) << " ms for a map edit). The cold first frame costs " << bench::fixed(jit, 1)
     << " ms more than a steady one (lavapipe's JIT compile at the first draw). Through the command lines: **"
     << (single.median <= kGoalMs ? "met" : "not met") << "** (" << bench::fixed(single.median, 1)
     << " ms for `stylrun STYLE`), where each run also pays for process start, the Vulkan instance and device, "
        "and writing the PNG.\n\n"
     << "Where a shader edit's time goes (medians): compile " << bench::fixed(compile_ms, 1) << " ms (glslang "
     << bench::fixed(glslang_ms, 1) << ", SPIRV-Tools " << bench::fixed(spirv_tools_ms, 1) << "), plan and renderer set-up " << bench::fixed(setup_ms, 1)
     << " ms, the first frame's JIT compiles — " << bench::fixed(style_jit, 1) << " ms for the style pass and "
     << bench::fixed(gbuffer_jit, 1) << " ms for the G-buffer pass (the renderer is created anew for every edit, "
     << "so its G-buffer pipelines are JIT-compiled again too; a preview that kept them when the style's G-buffer "
     << "channels do not change would save that part) — and the read-back (staging copy of the 512x512 RGBA32F "
     << "target and its conversion to floats) " << bench::fixed(readback_ms, 1) << " ms. A map edit changes no shader code, yet pays the same JIT: the pipelines are recreated with the "
     << "renderer; only re-uploading the atlas would avoid both.\n";
  bench::write_text_file((fs::path(opt.out) / "artist-loop.md").string(), md.str());
  std::printf("wrote %s/artist-loop.md\n", opt.out.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "stylc_bench_artist_loop: %s\n", e.what());
  return 1;
}

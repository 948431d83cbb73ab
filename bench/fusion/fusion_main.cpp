// stylc_bench_fusion: one style run three ways on lavapipe — (a) fused, the one pass stylc
// emits; (b) one pass per layer, each layer's own stylc shader (the style with the other
// layers disabled) compositing over the previous layer's output, as RR-9225's own
// implementation does (sec. 10.3); (c) a hand-written GLSL shader with stylc's bindings
// (handwritten/*.frag). All variants of all styles run interleaved over their style's one
// G-buffer; style-pass GPU time (timestamp queries) as medians and per-round ratios; each
// variant's image is checked against the fused one. Writes DIR/fusion.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>

#include "stylc/spirv.h"
#include "bench/harness.h"
#include "extra_pass.h"
#include "image_diff.h"
#include "layer_split.h"
#include "stylrun/camera.h"
#include "study_util.h"

namespace fs = std::filesystem;
using namespace stylrun;
using namespace stylbench;
using bench::RatioCi;
using bench::ci_text;
using bench::ratio_ci;
using bench::verdict;

namespace {

constexpr double kImageTolerance = 2.0 / 255;  // the bar `stylrun --validate` uses

struct Study {
  fs::path style;        // relative to the source folder
  fs::path handwritten;  // empty: none
  // stylc's shader for the style as it was before the opaque-stack specialization (the golden of
  // 2026-12-17), frozen: what the generated code gained is measured against it in the same run.
  fs::path baseline;
  double goal = 0;       // required per-layer / fused ratio; 0: none
  const char* goal_text = "";
};

const Study kStudies[] = {
    {"styles/toon.yaml", "bench/fusion/handwritten/toon.frag", "bench/fusion/baseline/toon.frag"},
    {"styles/edge-light.yaml", "bench/fusion/handwritten/edge-light.frag", "bench/fusion/baseline/edge-light.frag"},
    {"styles/curvature-highlight.yaml", "bench/fusion/handwritten/curvature-highlight.frag",
     "bench/fusion/baseline/curvature-highlight.frag"},
    {"bench/fusion/four-independent.yaml", "", "", 1.4, "four independent layers: fused >= 1.4x faster than per-layer"},
    {"bench/fusion/four-shared.yaml", "", "", 2.0, "four layers sharing parametrizations: fused >= 2x faster than per-layer"},
};

stylc::CompileResult compile_text(const fs::path& path, const std::string& text, bool optimize = false,
                                  const std::vector<std::string>& quality = {}) {
  stylc::CompileOptions o;
  o.optimize_spirv = optimize;
  o.quality.settings = quality;
  o.style_path = path.string();
  o.style_text = text;
  o.target = "spirv";
  o.output_path = path.stem().string() + ".spv";
  stylc::CompileResult r = stylc::compile(o);
  if (!r.ok) throw std::runtime_error(path.string() + " does not compile:\n" + r.diagnostics_text);
  return r;
}

std::vector<uint32_t> glsl_to_spirv(const std::string& glsl, const std::string& what) {
  std::string log;
  auto words = stylc::compile_glsl_fragment(glsl, log);
  if (!words) throw std::runtime_error(what + " does not compile:\n" + log);
  return *words;
}

uint32_t next_binding(const PassPlan& pass) {
  uint32_t b = 0;
  for (const auto& [binding, resource] : pass.inputs) b = std::max(b, binding + 1);
  return b;
}

double value(std::optional<double> ms) {
  if (!ms) throw std::runtime_error("the device has no timestamp queries");
  return *ms;
}

struct Case {
  Study study;
  std::string name;
  std::unique_ptr<bench::StyleRun> fused;
  std::optional<VkRect2D> scissor;
  size_t fused_instructions = 0, layer_instructions = 0, hand_instructions = 0;
  std::vector<std::string> layer_names;
  std::vector<std::unique_ptr<StylePlan>> layer_plans;
  std::vector<std::unique_ptr<ExtraPass>> layers;
  std::unique_ptr<StylePlan> optimized_plan;  // stylc -O: the SPIRV-Tools optimizer's output
  std::unique_ptr<ExtraPass> optimized;
  size_t optimized_instructions = 0;
  std::unique_ptr<StylePlan> hand_plan;  // the fused plan again: its bindings, uniforms, atlas
  // The fused shader run by the same pass mechanism as the other variants (ExtraPass); the
  // renderer's own run of it is kept as an A/A check of that mechanism.
  std::unique_ptr<ExtraPass> fused_pass;
  std::unique_ptr<ExtraPass> hand;
  // The fused shader with acos: builtin, the driver's acos the hand-written shaders call: the
  // like-for-like side of the 5 % question.
  std::unique_ptr<StylePlan> builtin_plan;
  std::unique_ptr<ExtraPass> fused_builtin;
  size_t builtin_instructions = 0;
  bench::Timing pair_builtin_ms;
  std::unique_ptr<ExtraPass> baseline;  // the frozen shader of Study::baseline
  size_t baseline_instructions = 0;
  bench::Timing pair_baseline_ms;
  ImageDiff baseline_diff;
  std::vector<std::vector<double>> layer_pass_ms;  // every call, warm-up rounds included
  bench::Timing fused_ms, renderer_ms, layers_ms, hand_ms, optimized_ms;
  bench::Timing pair_fused_ms, pair_hand_ms;  // the focused fused-against-hand-written rounds
  ImageDiff layers_diff, hand_diff, optimized_diff;
};

void build_case(Case& c, const bench::Scene& scene, const bench::Options& opt) {
  const Context& ctx = scene.context();
  const fs::path path = fs::path(bench::source_dir()) / c.study.style;
  c.name = path.stem().string();
  const std::string text = read_text(path);
  c.fused = std::make_unique<bench::StyleRun>(scene, compile_text(path, text), opt.width, opt.height);
  c.fused_instructions = bench::spirv_instructions(c.fused->compiled());
  const FrameUniforms& frame = c.fused->frame();
  c.scissor = c.fused->renderer().scissor();
  const FloatImage fused_image = c.fused->output_float();

  {
    const stylc::CompileResult o = compile_text(path, text, true);
    c.optimized_instructions = bench::spirv_instructions(o);
    c.optimized_plan = std::make_unique<StylePlan>(plan_from(o));
    c.optimized = std::make_unique<ExtraPass>(ctx, *c.optimized_plan, c.fused->renderer());
    c.optimized->set_frame(frame);
    c.optimized->run(c.scissor);
    c.optimized_diff = image_diff(c.optimized->read_back(), fused_image, kImageTolerance);
  }

  c.layer_names = layer_names(text);
  for (size_t k = 0; k < c.layer_names.size(); ++k) {
    const stylc::CompileResult one = compile_text(path, single_layer_style(text, k));
    c.layer_plans.push_back(std::make_unique<StylePlan>(plan_from(one)));
    const StylePlan& lp = *c.layer_plans.back();
    std::vector<uint32_t> spirv = lp.passes.back().fragment_spirv;
    std::vector<ImageBinding> extra;
    if (k > 0) {  // the bottom layer starts from transparent black, as stylc's shader does
      const uint32_t binding = next_binding(lp.passes.back());
      spirv = glsl_to_spirv(start_from_previous(one.passes.back().glsl, binding, layer_blend(text, k)), c.name + " layer " + c.layer_names[k]);
      extra.push_back(ImageBinding{binding, &c.layers.back()->output()});
    }
    c.layer_instructions += stylc::spirv_instruction_count(spirv);
    c.layers.push_back(std::make_unique<ExtraPass>(ctx, lp, c.fused->renderer(), spirv, extra));
    c.layers.back()->set_frame(frame);
  }
  c.layer_pass_ms.resize(c.layers.size());
  for (auto& l : c.layers) l->run(c.scissor);  // also the first-draw JIT, never timed
  c.layers_diff = image_diff(c.layers.back()->read_back(), fused_image, kImageTolerance);

  c.hand_plan = std::make_unique<StylePlan>(plan_from(c.fused->compiled()));
  c.fused_pass = std::make_unique<ExtraPass>(ctx, *c.hand_plan, c.fused->renderer());
  c.fused_pass->set_frame(frame);
  c.fused_pass->run(c.scissor);
  if (image_diff(c.fused_pass->read_back(), fused_image, 0).max_abs > 1e-6)
    throw std::runtime_error(c.name + ": the fused shader run outside the renderer gives another image");

  if (!c.study.handwritten.empty()) {
    const fs::path hand = fs::path(bench::source_dir()) / c.study.handwritten;
    const auto spirv = glsl_to_spirv(read_text(hand), c.study.handwritten.string());
    c.hand_instructions = stylc::spirv_instruction_count(spirv);
    c.hand = std::make_unique<ExtraPass>(ctx, *c.hand_plan, c.fused->renderer(), spirv);
    c.hand->set_frame(frame);
    c.hand->run(c.scissor);
    c.hand_diff = image_diff(c.hand->read_back(), fused_image, kImageTolerance);
    const stylc::CompileResult b = compile_text(path, text, false, {"acos=builtin"});
    c.builtin_instructions = bench::spirv_instructions(b);
    c.builtin_plan = std::make_unique<StylePlan>(plan_from(b));
    c.fused_builtin = std::make_unique<ExtraPass>(ctx, *c.builtin_plan, c.fused->renderer());
    c.fused_builtin->set_frame(frame);
    c.fused_builtin->run(c.scissor);
  }
  if (!c.study.baseline.empty()) {
    const auto spirv = glsl_to_spirv(read_text(fs::path(bench::source_dir()) / c.study.baseline), c.study.baseline.string());
    c.baseline_instructions = stylc::spirv_instruction_count(spirv);
    c.baseline = std::make_unique<ExtraPass>(ctx, *c.hand_plan, c.fused->renderer(), spirv);
    c.baseline->set_frame(frame);
    c.baseline->run(c.scissor);
    c.baseline_diff = image_diff(c.baseline->read_back(), fused_image, kImageTolerance);
  }
}

// --styles a,b keeps the studies whose name contains one of the words.
bool selected(const std::string& name, const std::string& filter) {
  if (filter.empty()) return true;
  std::stringstream words(filter);
  for (std::string w; std::getline(words, w, ',');)
    if (!w.empty() && name.find(w) != std::string::npos) return true;
  return false;
}

std::string diff_text(const ImageDiff& d) {
  return bench::fixed(d.max_abs * 255, 2) + "/255, " + std::to_string(d.pixels_over) + " px > 2/255";
}

std::string spread(const bench::Timing& t, int decimals = 1) {
  return bench::fixed(t.median, decimals) + " (" + bench::fixed(t.min, decimals) + " – " + bench::fixed(t.max, decimals) + ")";
}

std::string report(const std::vector<Case>& cases, const bench::Options& opt, const bench::Scene& scene) {
  std::ostringstream md;
  md << "## Fusion: one pass against one pass per layer and against hand-written GLSL\n\n"
     << "Measured by `stylc_bench_fusion` (bench/fusion): " << bench::machine_line(bench::describe_machine(scene.context()))
     << ", " << load_line() << ". `" << scene.mesh_name() << "` at " << opt.width << "x" << opt.height
     << ", camera (30°, 20°); style passes only (the G-buffer is rendered once per style and shared by its variants), "
        "each drawn over the object's screen rectangle (scissor). GPU timestamps; "
     << opt.warmup << " warm-up round(s) after a first run of every variant (lavapipe JIT-compiles at the first draw), then "
     << opt.repeats
     << " rounds, each running every variant of every style once, so load drifts on this shared machine hit all of "
        "them alike. Times: median (min – max) in ms; ratios: median (min – max) of the per-round ratios.\n\n"
     << "- **fused**: the single pass stylc emits, run like the other variants by the benchmark's own full-screen "
        "pass over the renderer's G-buffer.\n"
     << "- **per-layer**: one pass per layer, as RR-9225's implementation composites (sec. 10.3). Each layer's shader "
        "is stylc's own for the style with every other layer disabled (so it computes only what that layer needs). "
        "Compositing is by ping-pong: layer k's pass reads layer k-1's output and starts its stack from it instead "
        "of transparent black (the benchmark rewrites the stack's initialisation in the generated GLSL and, for a blend "
        "other than normal, the layer's compositing call, which stylc simplifies for a bottom layer; "
        "tests/layer_split_test.cpp checks the rewrite). Chosen over fixed-function "
        "blending because only `normal` is exact in fixed function (premultiplied `ONE, ONE_MINUS_SRC_ALPHA`) — "
        "multiply, screen, overlay and clamped add over a partly transparent backdrop with straight-alpha output are "
        "not — because the runtime's full-screen pass has no blend state, and because on lavapipe blending is itself "
        "code in the JIT-compiled fragment shader (llvmpipe reads the framebuffer there), so one texel fetch of the "
        "previous composite costs about what blending would.\n"
     << "- **hand-written**: `bench/fusion/handwritten/*.frag`, stylc's bindings and atlas, written as a graphics "
        "programmer would for that one style (the same curvature estimator, compositing reduced to what the "
        "style's opaque base allows, no generic helpers).\n\n";
  std::vector<std::vector<std::string>> rows, optimized_rows;
  for (const Case& c : cases) {
    std::string each;
    for (size_t k = 0; k < c.layers.size(); ++k) {
      std::vector<double> timed(c.layer_pass_ms[k].begin() + std::min<size_t>(opt.warmup, c.layer_pass_ms[k].size()),
                                c.layer_pass_ms[k].end());
      each += (k ? " + " : "") + bench::fixed(bench::summarize(timed).median, 1);
    }
    rows.push_back({c.name, std::to_string(c.layers.size()),
                    std::to_string(c.fused_instructions) + " / " + std::to_string(c.layer_instructions) + " / " +
                        (c.hand ? std::to_string(c.hand_instructions) : "—"),
                    spread(c.fused_ms), spread(c.layers_ms) + " = " + each, c.hand ? spread(c.hand_ms) : "—",
                    spread(bench::ratio_spread(c.fused_ms, c.layers_ms), 2),
                    c.hand ? spread(bench::ratio_spread(c.hand_ms, c.fused_ms), 3) : "—", diff_text(c.layers_diff),
                    c.hand ? diff_text(c.hand_diff) : "—"});
    optimized_rows.push_back({c.name, std::to_string(c.fused_instructions), std::to_string(c.optimized_instructions),
                              spread(c.fused_ms), spread(c.optimized_ms),
                              spread(bench::ratio_spread(c.fused_ms, c.optimized_ms), 3), diff_text(c.optimized_diff)});
  }
  md << bench::markdown_table({"style", "layers", "SPIR-V instructions fused / per-layer (sum) / hand", "fused ms",
                               "per-layer ms = each pass", "hand-written ms", "per-layer ÷ fused", "fused ÷ hand-written",
                               "per-layer image vs fused", "hand-written image vs fused"},
                              rows)
     << "\nImage checks: largest channel difference of the straight RGBA output over every pixel, and the pixels off by "
        "more than 2/255 (the `stylrun --validate` bar).\n\n"
     << "The runtime runs stylc's SPIR-V as emitted (glslang, no optimizer); `stylc -O` adds the SPIRV-Tools "
        "optimizer. Measured in the same rounds:\n\n"
     << bench::markdown_table({"style", "SPIR-V instructions", "with -O", "fused ms", "fused -O ms", "-O ÷ fused",
                               "-O image vs fused"},
                              optimized_rows)
     << "\n### Goals\n\n";
  md << "A goal counts as **met** when the 95 % confidence interval of the median per-round ratio lies on the goal's "
        "side, **not met** when it lies on the other side, **undecided** when it straddles the goal.\n\n";
  for (const Case& c : cases) {
    if (c.study.goal <= 0) continue;
    const RatioCi r = ratio_ci(c.fused_ms, c.layers_ms);
    const double extra = c.layers_ms.median - c.fused_ms.median;
    md << "- " << c.study.goal_text << ": **" << verdict(r, c.study.goal, true) << "**, " << ci_text(r, 2)
       << ". Per-layer takes " << bench::fixed(extra, 1) << " ms more than fused, "
       << bench::fixed(extra / double(std::max<size_t>(1, c.layers.size() - 1)), 1)
       << " ms per extra pass (each one fetches the G-buffer again, rebuilds n and v, recomputes what it shares with "
          "other layers, reads the composite and writes a full target); its SPIR-V totals "
       << bench::fixed(double(c.layer_instructions) / double(c.fused_instructions), 2) << "x the fused shader's.\n";
  }
  md << "\nNoise check (A/A): every variant above runs through one pass mechanism (the benchmark's own full-screen pass "
        "over the renderer's G-buffer); the renderer's own run of the same fused shader, in the same rounds, took ";
  for (size_t k = 0; k < cases.size(); ++k)
    md << (k ? ", " : "") << cases[k].name << " " << ci_text(ratio_ci(cases[k].fused_ms, cases[k].renderer_ms), 3);
  md << " the time of the fused variant: identical work, so this is how far two runs of one shader drift apart here.\n";
  for (const Case& c : cases)
    if (c.layers.size() == 1)
      md << "- (" << c.name << " has one layer: its per-layer pass runs the fused shader itself, so its per-layer ÷ fused, "
         << ci_text(ratio_ci(c.fused_ms, c.layers_ms), 3) << ", is another such check.)\n";
  md << "\nFused against hand-written is a 3 % question, finer than the scatter of the main rounds, so it is measured "
        "again on its own: the two alone, with the fused shader also compiled with `acos: builtin`, and the frozen "
        "baseline (`bench/fusion/baseline/`: stylc's shader before the opaque-stack specialization), all four through "
        "the same pass mechanism, alternating, "
     << 3 * opt.repeats << " rounds per style.\n\n";
  for (const Case& c : cases) {
    if (!c.hand) continue;
    const RatioCi r = ratio_ci(c.pair_hand_ms, c.pair_fused_ms);
    md << "- " << c.name << ", fused within 3 % of hand-written: **" << verdict(r, 1.03, false) << "**: fused takes "
       << ci_text(r, 3) << " the hand-written time; fused " << spread(c.pair_fused_ms) << " ms, hand-written "
       << spread(c.pair_hand_ms) << " ms; SPIR-V " << c.fused_instructions << " against " << c.hand_instructions
       << " instructions.\n";
    if (c.baseline)
      md << "  - against the frozen baseline: fused takes " << ci_text(ratio_ci(c.pair_baseline_ms, c.pair_fused_ms), 3)
         << " its time (" << spread(c.pair_baseline_ms) << " ms, " << c.baseline_instructions
         << " SPIR-V instructions; image " << diff_text(c.baseline_diff) << "); the baseline takes "
         << ci_text(ratio_ci(c.pair_hand_ms, c.pair_baseline_ms), 3) << " the hand-written time.\n";
    const RatioCi b = ratio_ci(c.pair_hand_ms, c.pair_builtin_ms);
    md << "  - with `acos: builtin` (the driver's acos, which the hand-written shader calls; stylc's default is a "
          "float32-accurate polynomial): **"
       << verdict(b, 1.03, false) << "**: " << ci_text(b, 3) << " the hand-written time, " << spread(c.pair_builtin_ms)
       << " ms, " << c.builtin_instructions << " SPIR-V instructions.\n";
  }
  md << "\nWhere fused and hand-written still differ: stylc's acos is a float32-accurate polynomial by default "
        "(`acos: builtin` above is the driver's, which Vulkan bounds only loosely), every normal is normalized with a "
        "fallback for zero and NaN vectors (hand-written: covered pixels have unit normals), the view vector "
        "selects between perspective and orthographic, map lookups clamp their parameter and texel index even for a "
        "NaN, and each curvature neighbour is normalized with a fallback. Over an opaque base layer stylc now keeps "
        "the stack as straight colour with no alpha and no division, as the hand-written shaders do; before, the "
        "stack was composited premultiplied with a division for every blend's backdrop and for the output (the "
        "frozen baseline). The image is the same either way (columns above).\n";
  return md.str();
}

}  // namespace

int main(int argc, char** argv) try {
  const bench::Options opt = bench::parse_options(
      argc, argv,
      "stylc_bench_fusion [--styles a,b] [--size WxH] [--repeats N] [--warmup N] [--mesh M] [--out DIR]\n"
      "Writes DIR/fusion.md: fused against per-layer against hand-written style passes.");
  fs::create_directories(opt.out);
  load_line();
  bench::Scene scene(opt.mesh);
  std::vector<Case> cases;
  for (const Study& s : kStudies) {
    Case c;
    c.study = s;
    if (!selected(s.style.stem().string(), opt.styles)) continue;
    build_case(c, scene, opt);
    std::printf("%s: %zu layers, per-layer image max diff %.2f/255\n", c.name.c_str(), c.layers.size(),
                c.layers_diff.max_abs * 255);
    cases.push_back(std::move(c));
  }
  // One candidate per variant of every style, all interleaved.
  std::vector<std::function<double()>> candidates;
  for (Case& c : cases) {
    candidates.push_back([&c] { return value(c.fused_pass->run(c.scissor)); });
    candidates.push_back([&c] { return c.fused->time_once(); });
    candidates.push_back([&c] {
      double total = 0;
      for (size_t k = 0; k < c.layers.size(); ++k) {
        const double ms = value(c.layers[k]->run(c.scissor));
        c.layer_pass_ms[k].push_back(ms);
        total += ms;
      }
      return total;
    });
    if (c.hand) candidates.push_back([&c] { return value(c.hand->run(c.scissor)); });
    candidates.push_back([&c] { return value(c.optimized->run(c.scissor)); });
  }
  const std::vector<bench::Timing> t = bench::measure_interleaved(candidates, opt.repeats, opt.warmup);
  size_t i = 0;
  for (Case& c : cases) {
    c.fused_ms = t[i++];
    c.renderer_ms = t[i++];
    c.layers_ms = t[i++];
    if (c.hand) c.hand_ms = t[i++];
    c.optimized_ms = t[i++];
  }
  // The 5 % question: fused (as is, and with the hand-written shaders' acos) and hand-written
  // alone, alternating, three times as many rounds.
  for (Case& c : cases) {
    if (!c.hand) continue;
    const std::vector<bench::Timing> p = bench::measure_interleaved(
        {[&c] { return value(c.fused_pass->run(c.scissor)); }, [&c] { return value(c.hand->run(c.scissor)); },
         [&c] { return value(c.fused_builtin->run(c.scissor)); },
         [&c] { return c.baseline ? value(c.baseline->run(c.scissor)) : 0.0; }},
        3 * opt.repeats, opt.warmup);
    c.pair_fused_ms = p[0];
    c.pair_hand_ms = p[1];
    c.pair_builtin_ms = p[2];
    c.pair_baseline_ms = p[3];
  }
  bench::write_text_file((fs::path(opt.out) / "fusion.md").string(), report(cases, opt, scene));
  std::printf("wrote %s/fusion.md\n", opt.out.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "stylc_bench_fusion: %s\n", e.what());
  return 1;
}

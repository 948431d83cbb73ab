// stylc_bench_knobs: what each accuracy knob costs and buys, per example style.
//
// For every style: the style at its own quality (the "default") is rendered, and the
// double-precision reference of that default compile is evaluated on the G-buffer the GPU
// rendered. Then for every knob setting of knob_table(): compile with the override; if the SPIR-V
// and atlas are identical to the default's the setting has no effect on this style (a style pays
// only for what it uses) and is not measured; otherwise it is rendered, its 8-bit output compared
// with the reference, and its style-pass GPU time measured interleaved with the default's.
// Writes OUT/knobs.md, OUT/pareto-STYLE.png, OUT/noise.md and OUT/machine.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "bench/harness.h"
#include "knob_table.h"

namespace bench {
namespace {

const char* kUsage =
    "usage: stylc_bench_knobs [--styles a,b] [--size WxH] [--repeats N] [--warmup N] [--mesh M] [--out DIR]\n"
    "Times every knob setting of every example style against its default and measures its error\n"
    "against the double-precision reference. Writes DIR/knobs.md and DIR/pareto-STYLE.png.\n";

constexpr double kBar = 1.0 / 255.0;  // the accuracy bar of the defaults: 1/255 on 8-bit output

struct Row {
  std::string knob, setting, note;
  bool measured = false;
  Timing ratio;  // per-round ratios
  double ratio_of_medians = 0;
  double time_ratio = 0;  // median of the per-round ratios: what the report shows
  ErrorStats error;
  size_t spirv = 0;
};

struct StyleResult {
  std::string name;
  Timing default_ms;  // all default samples of the style's interleaved runs
  ErrorStats default_error;
  size_t default_spirv = 0;
  std::vector<Row> rows;
  std::vector<std::string> no_effect, unavailable;
};

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string psnr_text(double p) { return std::isinf(p) ? "inf" : fixed(p, 1); }

StyleResult run_style(const Scene& scene, const std::string& path, const Options& opt) {
  StyleResult res;
  res.name = style_name(path);
  StyleRun base(scene, compile_style(path), opt.width, opt.height);
  const auto t0 = std::chrono::steady_clock::now();
  const Reference ref = make_reference(base);
  std::fprintf(stderr, "%s: reference %.1f s\n", res.name.c_str(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  res.default_error = measure_error(base.output8(), ref);
  res.default_spirv = spirv_instructions(base.compiled());
  std::vector<double> default_samples;

  for (const Knob& knob : knob_table()) {
    std::vector<Row> rows;
    size_t identical = 0;
    bool unavailable = false;
    for (const KnobSetting& s : knob.settings) {
      for (const auto& o : s.overrides)
        if (rejected_setting(o)) unavailable = true;
      if (unavailable) break;
      Row row;
      row.knob = knob.name;
      row.setting = s.label;
      stylc::CompileResult compiled;
      try {
        compiled = compile_style(path, s.overrides);
      } catch (const std::exception& e) {
        row.note = "does not compile: " + first_line(e.what());
        rows.push_back(row);
        continue;
      }
      if (same_artifacts(compiled, base.compiled())) {
        row.note = "identical to the default (not measured)";
        rows.push_back(row);
        ++identical;
        continue;
      }
      row.spirv = spirv_instructions(compiled);
      StyleRun run(scene, std::move(compiled), opt.width, opt.height);
      row.error = measure_error(run.output8(), ref);
      const auto t = measure_interleaved({[&] { return base.time_once(); }, [&] { return run.time_once(); }},
                                         opt.repeats, opt.warmup);
      default_samples.insert(default_samples.end(), t[0].samples.begin(), t[0].samples.end());
      row.ratio = ratio_spread(t[0], t[1]);
      row.ratio_of_medians = t[1].median / t[0].median;
      row.time_ratio = row.ratio.median;
      row.measured = true;
      std::fprintf(stderr, "%s %s=%s: x%.3f, max %.5f mean %.6f\n", res.name.c_str(), knob.name.c_str(),
                   s.label.c_str(), row.time_ratio, row.error.max_abs, row.error.mean_abs);
      rows.push_back(row);
    }
    if (unavailable) {
      res.unavailable.push_back(knob.name);
      continue;
    }
    if (identical == rows.size()) {
      res.no_effect.push_back(knob.name);
      continue;
    }
    res.rows.insert(res.rows.end(), rows.begin(), rows.end());
  }
  // A style every knob leaves unchanged still gets its default timed.
  if (default_samples.empty()) default_samples = measure_interleaved({[&] { return base.time_once(); }}, opt.repeats, opt.warmup)[0].samples;
  res.default_ms = summarize(default_samples);
  return res;
}

void write_plot(const StyleResult& r, const std::string& out_dir) {
  PlotSpec spec;
  spec.title = r.name + ": knob settings (red: default)";
  spec.x_label = "style-pass time / default's (same run, median of paired frames)";
  spec.y_label = "mean abs error, 8-bit output vs double reference (log)";
  spec.points.push_back({1.0, r.default_error.mean_abs, "default", true});
  for (const Row& row : r.rows)
    if (row.measured && std::isfinite(row.error.mean_abs))
      spec.points.push_back({row.time_ratio, row.error.mean_abs, row.knob + "=" + row.setting, false});
  write_plot_png(out_dir + "/pareto-" + r.name + ".png", spec);
}

std::string style_section(const StyleResult& r, const std::string& image_prefix) {
  std::string md = "### " + r.name + "\n\n";
  md += "Default: style passes " + ms_spread(r.default_ms.min, r.default_ms.median, r.default_ms.max) + " ms over " +
        std::to_string(r.default_ms.samples.size()) + " frames; " + std::to_string(r.default_spirv) +
        " SPIR-V instructions; error max " + error_255(r.default_error.max_abs) + ", mean " +
        error_255(r.default_error.mean_abs) + ", PSNR " + psnr_text(r.default_error.psnr) + " dB over " +
        std::to_string(r.default_error.covered) + " covered pixels.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const Row& row : r.rows) {
    if (!row.measured) {
      rows.push_back({row.knob, row.setting, "", "", "", "", "", "", row.note});
      continue;
    }
    const std::string note = !std::isfinite(row.error.max_abs) ? std::to_string(row.error.non_finite) + " non-finite pixels"
                             : row.error.max_abs <= kBar   ? "within 1/255"
                                                           : "";
    rows.push_back({row.knob, row.setting, fixed(row.time_ratio, 3),
                    fixed(row.ratio.min, 2) + " – " + fixed(row.ratio.max, 2), error_255(row.error.max_abs),
                    error_255(row.error.mean_abs), psnr_text(row.error.psnr), std::to_string(row.spirv), note});
  }
  if (!rows.empty()) {
    md += markdown_table({"knob", "setting", "time ratio", "ratio min – max", "max abs error",
                          "mean abs error", "PSNR dB", "SPIR-V", "note"},
                         rows);
    md += "\n";
  }
  if (!r.no_effect.empty())
    md += "No effect on this style (identical SPIR-V and atlas for every setting, not measured): " +
          join(r.no_effect, ", ") + ".\n\n";
  if (!r.unavailable.empty()) md += "Not available in this build: " + join(r.unavailable, ", ") + ".\n\n";
  md += "![" + r.name + ": error against time](" + image_prefix + "pareto-" + r.name + ".png)\n\n";
  return md;
}

std::string summary_table(const std::vector<StyleResult>& results) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : results) {
    const Row* best = nullptr;  // the fastest measured setting within the bar
    int measured = 0;
    for (const Row& row : r.rows) {
      if (!row.measured) continue;
      ++measured;
      if (row.error.max_abs <= kBar && (!best || row.time_ratio < best->time_ratio)) best = &row;
    }
    rows.push_back({r.name, ms_spread(r.default_ms.min, r.default_ms.median, r.default_ms.max),
                    std::to_string(r.default_spirv), error_255(r.default_error.max_abs), psnr_text(r.default_error.psnr),
                    std::to_string(measured),
                    best ? best->knob + "=" + best->setting + " (x" + fixed(best->time_ratio, 3) + ")" : "none"});
  }
  return markdown_table({"style", "default style passes ms (min – max)", "SPIR-V", "default max abs error",
                         "default PSNR dB", "settings measured", "fastest setting within 1/255"},
                        rows);
}

std::string knob_legend() {
  std::vector<std::vector<std::string>> rows;
  for (const Knob& k : knob_table()) {
    std::vector<std::string> labels;
    for (const auto& s : k.settings) labels.push_back(s.label);
    rows.push_back({k.name, join(labels, ", "), k.trades});
  }
  return markdown_table({"knob", "settings", "trades"}, rows);
}

int run(int argc, char** argv) {
  const Options opt = parse_options(argc, argv, kUsage);
  std::filesystem::create_directories(opt.out);
  const std::vector<std::string> styles = example_styles(opt.styles);
  if (styles.empty()) {
    std::fprintf(stderr, "error: no style of styles/ matches --styles %s\n", opt.styles.c_str());
    return 2;
  }
  Scene scene(opt.mesh);
  const Machine machine = describe_machine(scene.context());
  std::vector<StyleResult> results;
  for (const auto& path : styles) {
    results.push_back(run_style(scene, path, opt));
    write_plot(results.back(), opt.out);
  }

  std::string md = "## Accuracy knobs\n\n";
  md += "Every example style at every knob setting, `" + scene.mesh_name() + "` at " + std::to_string(opt.width) + "x" +
        std::to_string(opt.height) + " with the default camera. **Time ratio**: GPU time (timestamp queries) of "
        "the style passes with the setting over the default's, the two measured interleaved in the same run, one frame "
        "of each per round; the median of the rounds' ratios (" +
        std::to_string(opt.warmup) + " warm-up round(s) excluded, then " + std::to_string(opt.repeats) +
        " rounds, odd rounds in reverse order; the range of the rounds' ratios shows the noise). **Error**: the 8-bit output against the double-precision "
        "CPU reference of the style at its default quality, evaluated on the G-buffer the GPU rendered (covered pixels; "
        "a pixel on a hard map step may take either side, as in `stylrun --validate`). The reference reads the default's "
        "atlas texels, so map settings are measured against the default's maps: a finer map moves a hard step by up to "
        "half a default texel, which shows in the max error of a few pixels (the mean error tells more there). **Default** is the style as "
        "written (its own `quality:` section). Settings that change neither SPIR-V nor atlas are not measured.\n\n";
  md += knob_legend() + "\n";
  md += "### Summary\n\n" + summary_table(results) + "\n";
  for (const auto& r : results) md += style_section(r, "images/bench/");
  write_text_file(opt.out + "/knobs.md", md);

  // How noisy the machine was: the spread of the default's frames, per style.
  std::vector<double> spreads;
  for (const auto& r : results)
    if (r.default_ms.median > 0) spreads.push_back((r.default_ms.max - r.default_ms.min) / r.default_ms.median * 100);
  const Timing s = summarize(spreads);
  write_text_file(opt.out + "/noise.md", "Spread of the default's style-pass frames per style ((max - min) / median): min " +
                                             fixed(s.min, 1) + " %, median " + fixed(s.median, 1) + " %, max " +
                                             fixed(s.max, 1) + " % over " + std::to_string(spreads.size()) + " styles.\n");
  write_text_file(opt.out + "/machine.md", machine_line(machine) + "\n");
  std::fprintf(stderr, "wrote %s/knobs.md\n", opt.out.c_str());
  return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) { return bench::run_program("stylc_bench_knobs", bench::run, argc, argv); }

// stylc_bench_compile: what compiling a style costs. Per example style: stylc's in-process
// wall time split into its stages (CompileResult::timings), the `stylc` process (start and
// library loading included) and `glslangValidator -V` alone on the same GLSL, medians of
// repeated runs. Writes DIR/compile.md.
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include <fstream>
#include <unistd.h>

#include "bench/harness.h"
#include "process_timer.h"
#include "stylc/compiler.h"
#include "study_util.h"

namespace fs = std::filesystem;
using namespace stylbench;

namespace {

struct Row {
  std::string name;
  size_t passes = 0;
  std::vector<double> front_end, bake, emit, glslang, spirv_tools, manifest, total, total_opt, process, validator;
};

stylc::CompileResult compile_once(const fs::path& style, const fs::path& out, bool optimize) {
  stylc::CompileOptions o;
  o.style_path = style.string();
  o.output_path = out.string();
  o.optimize_spirv = optimize;
  stylc::CompileResult r = stylc::compile(o);
  if (!r.ok) throw std::runtime_error(style.string() + " does not compile:\n" + r.diagnostics_text);
  return r;
}

// The CPU and core count: compiling touches no Vulkan device.
std::string cpu_line() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0)
      return line.substr(line.find(':') + 2) + ", " + std::to_string(std::thread::hardware_concurrency()) + " CPUs";
  return std::to_string(std::thread::hardware_concurrency()) + " CPUs";
}

double median(const std::vector<double>& v) { return bench::summarize(v).median; }

std::string spread(const std::vector<double>& v) {
  const bench::Timing t = bench::summarize(v);
  return bench::ms_spread(t.min, t.median, t.max);
}

}  // namespace

int main(int argc, char** argv) try {
  const bench::Options opt = bench::parse_options(
      argc, argv, "stylc_bench_compile [--styles a,b] [--repeats N] [--out DIR]\nWrites DIR/compile.md: stylc's compile time per stage.");
  fs::create_directories(opt.out);
  load_line();
  const fs::path tmp = fs::temp_directory_path() / ("stylc-bench-compile-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  std::vector<fs::path> styles;
  for (const std::string& s : bench::example_styles(opt.styles)) styles.push_back(s);

  std::vector<Row> rows;
  std::vector<double> version;  // `stylc --version`: process start alone, measured beside the first style
  for (const fs::path& style : styles) {
    Row& row = rows.emplace_back();
    row.name = style.stem().string();
    const fs::path out = tmp / (row.name + ".glsl");
    // The GLSL of every pass, for glslangValidator; it needs the stage from the extension.
    const stylc::CompileResult first = compile_once(style, out, false);
    row.passes = first.passes.size();
    std::vector<fs::path> frags;
    for (const auto& p : first.passes) {
      frags.push_back(tmp / (row.name + "." + p.name + ".frag"));
      std::ofstream(frags.back()) << p.glsl;
    }
    // In-process, process and validator runs interleaved, so load drifts hit all of them.
    for (int i = 0; i < opt.repeats; ++i) {
      const stylc::StageTimings t = compile_once(style, out, false).timings;
      row.front_end.push_back(t.front_end);
      row.bake.push_back(t.bake);
      row.emit.push_back(t.emit);
      row.glslang.push_back(t.glslang);
      row.spirv_tools.push_back(t.spirv_tools);
      row.manifest.push_back(t.manifest);
      row.total.push_back(t.total);
      row.total_opt.push_back(compile_once(style, out, true).timings.total);
      const ProcessRun p = time_process({STYLC_BINARY, style.string(), "-o", out.string()});
      if (p.status != 0) throw std::runtime_error("stylc failed on " + style.string());
      row.process.push_back(p.ms);
      if (rows.size() == 1) version.push_back(time_process({STYLC_BINARY, "--version"}).ms);
      double v = 0;
      for (const fs::path& f : frags) {
        const ProcessRun g = time_process({GLSLANG_VALIDATOR, "-V", "-o", (tmp / "validator.spv").string(), f.string()});
        if (g.status != 0) throw std::runtime_error("glslangValidator failed on " + f.string());
        v += g.ms;
      }
      row.validator.push_back(v);
    }
  }
  fs::remove_all(tmp);

  std::ostringstream md;
  md << "## Compile cost\n\n"
     << "Measured by `stylc_bench_compile` (bench/cost) on " << cpu_line() << ", " << load_line() << ". Every example style of `styles/`, "
     << opt.repeats
     << " runs each (in-process, process and validator runs interleaved), medians in milliseconds. In-process: "
        "`stylc::compile()` to GLSL (what `stylc STYLE -o OUT.glsl` does before writing files), split by "
        "`CompileResult::timings`: front-end = read, resolve, lower, IR transforms, analysis, LIC partitioning; "
        "bake = maps to texels and the atlas; emit = GLSL writers; glslang = GLSL to SPIR-V (every generated shader "
        "is compiled, even for `--target glsl`); SPIRV-Tools = validation. `-O` adds the SPIRV-Tools optimizer. "
        "Process: `stylc STYLE -o OUT.glsl` from spawn to exit, files written. glslangValidator: `glslangValidator -V` on the same GLSL, one process "
        "per pass, summed.\n\n"
     << "| style | passes | front-end | bake | emit | glslang | SPIRV-Tools | manifest | total | total with -O | "
        "`stylc` process | `glslangValidator -V` |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> share_glslang, ratio_process;
  for (const Row& r : rows) {
    md << "| " << r.name << " | " << r.passes << " | " << bench::fixed(median(r.front_end), 2) << " | " << bench::fixed(median(r.bake), 2)
       << " | " << bench::fixed(median(r.emit), 2) << " | " << bench::fixed(median(r.glslang), 2) << " | " << bench::fixed(median(r.spirv_tools), 2)
       << " | " << bench::fixed(median(r.manifest), 2) << " | " << spread(r.total) << " | " << bench::fixed(median(r.total_opt), 1)
       << " | " << spread(r.process) << " | " << spread(r.validator)
       << " |\n";
    share_glslang.push_back(median(r.glslang) / median(r.total));
    ratio_process.push_back(median(r.process) / median(r.validator));
  }
  const bench::Timing sg = bench::summarize(share_glslang), sp = bench::summarize(ratio_process);
  md << "\nglslang is " << bench::fixed(100 * sg.median, 0) << " % of the in-process time (median over styles; " << bench::fixed(100 * sg.min, 0)
     << " – " << bench::fixed(100 * sg.max, 0) << " %). The `stylc` process takes " << bench::fixed(sp.median, 2) << "x (" << bench::fixed(sp.min, 2)
     << " – " << bench::fixed(sp.max, 2)
     << ") the time of `glslangValidator -V` on its output. Process start alone, `stylc --version` (loading its "
     << "shared libraries, OpenImageIO's among them): " << spread(version) << " ms.\n";
  bench::write_text_file((fs::path(opt.out) / "compile.md").string(), md.str());
  std::printf("wrote %s/compile.md\n", opt.out.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "stylc_bench_compile: %s\n", e.what());
  return 1;
}

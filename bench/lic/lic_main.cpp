// stylc_bench_lic: what the LIC styles' passes cost now against their shaders as they were, and
// which quality setting buys a 2x faster frame at a mean error within 1/255.
//
// For every example style with LIC passes: the frozen baseline (bench/lic/baseline/STYLE, the
// compiler's output before the LIC passes were reworked, loaded as an engine loads a manifest),
// today's compile at the style's own quality (the "default"), and today's compile with each fast
// setting of kFastSettings. All are rendered on the same mesh and camera and timed interleaved in
// one run (one frame of each per round), with each pass's GPU time kept so the report says where
// the time went. Errors are against the double-precision reference of the default compile.
// Writes OUT/lic.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "bench/harness.h"
#include "stylrun/style_plan.h"

namespace bench {
namespace {

const char* kUsage =
    "usage: stylc_bench_lic [--styles a,b] [--size WxH] [--repeats N] [--warmup N] [--mesh M] [--out DIR]\n"
    "Times the LIC styles' passes against their frozen baseline (bench/lic/baseline) and the fast\n"
    "settings against the default, in one interleaved run. Writes DIR/lic.md.\n";

constexpr double kBar = 1.0 / 255.0;
constexpr double kSameErrorGoal = 1.3;  // style passes at least 1.3x faster than the baseline
constexpr double kFastGoal = 2.0;       // a setting at least 2x faster than the default

// The settings tried for the 2x goal (docs/style-format.md, "quality", describes each knob).
const std::vector<std::vector<std::string>> kFastSettings = {
    {"lic_resolution=half"},
    {"lic_resolution=half", "lic_field=half"},
    {"lic_steps_scale=0.5"},
    {"lic_resolution=half", "lic_steps_scale=0.5"},
    {"lic_resolution=half", "lic_field=half", "lic_steps_scale=0.5"},
};

const std::vector<std::string> kRoles = {"prepass", "field", "lic", "style"};

struct Candidate {
  std::string label;
  std::unique_ptr<StyleRun> run;
  ErrorStats error;
  std::map<std::string, std::vector<double>> role_ms;  // per round, summed over the role's passes
  Timing total;
};

Candidate candidate(std::string label, std::unique_ptr<StyleRun> run) {
  Candidate c;
  c.label = std::move(label);
  c.run = std::move(run);
  return c;
}

double timed(Candidate& c) {
  const double ms = c.run->time_once();
  const auto& per_pass = c.run->renderer().pass_ms();
  std::map<std::string, double> sum;
  for (size_t p = 0; p < per_pass.size(); ++p)
    if (per_pass[p]) sum[c.run->plan().passes[p].role] += *per_pass[p];
  for (const auto& role : kRoles) c.role_ms[role].push_back(sum.count(role) ? sum[role] : 0.0);
  return ms;
}

bool has_lic(const stylc::CompileResult& compiled) {
  const stylrun::StylePlan plan = stylrun::plan_from(compiled);
  for (const auto& p : plan.passes)
    if (p.role == "lic") return true;
  return false;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string role_cell(const Candidate& c, const std::string& role) {
  const Timing t = summarize(c.role_ms.at(role));
  return t.median > 0 ? fixed(t.median, 1) : "–";
}

struct StyleResult {
  std::string name;
  std::vector<std::vector<std::string>> same_error_rows, fast_rows;
  std::vector<std::string> lines;
};

StyleResult run_style(const Scene& scene, const std::string& path, const Options& opt) {
  StyleResult res;
  res.name = style_name(path);
  const std::filesystem::path frozen = std::filesystem::path(source_dir()) / "bench/lic/baseline" / res.name / "shader.json";
  std::vector<Candidate> cands;
  cands.push_back(candidate("baseline", std::make_unique<StyleRun>(scene, stylrun::load_plan(frozen), opt.width, opt.height)));
  cands.push_back(candidate("now", std::make_unique<StyleRun>(scene, compile_style(path), opt.width, opt.height)));
  const Reference ref = make_reference(*cands[1].run);
  for (const auto& settings : kFastSettings) {
    bool available = true;
    for (const auto& s : settings)
      if (rejected_setting(s)) available = false;
    if (!available) {
      res.lines.push_back("`" + join(settings, ", ") + "`: not available in this build");
      continue;
    }
    cands.push_back(candidate(join(settings, ", "), std::make_unique<StyleRun>(scene, compile_style(path, settings), opt.width, opt.height)));
  }
  for (auto& c : cands) c.error = measure_error(c.run->output8(), ref);
  std::vector<std::function<double()>> calls;
  for (auto& c : cands) calls.push_back([&c] { return timed(c); });
  // The warm-up rounds' pass times are dropped with them.
  std::vector<Timing> t = measure_interleaved(calls, opt.repeats, opt.warmup);
  for (size_t i = 0; i < cands.size(); ++i) {
    cands[i].total = t[i];
    for (auto& [role, v] : cands[i].role_ms) v.erase(v.begin(), v.begin() + std::min<size_t>(opt.warmup, v.size()));
  }
  const Candidate& base = cands[0];
  const Candidate& now = cands[1];
  const RatioCi speedup = ratio_ci(now.total, base.total);  // baseline time / today's time
  auto by_role = [&](const Candidate& c) {
    std::vector<std::string> cells;
    for (const auto& role : kRoles) cells.push_back(role_cell(c, role));
    return cells;
  };
  for (const Candidate* c : {&base, &now}) {
    std::vector<std::string> row = {res.name, c->label, ms_spread(c->total.min, c->total.median, c->total.max)};
    for (const auto& cell : by_role(*c)) row.push_back(cell);
    row.push_back(error_255(c->error.max_abs));
    row.push_back(error_255(c->error.mean_abs));
    row.push_back(c == &now ? ci_text(speedup, 2) + ": **" + verdict(speedup, kSameErrorGoal, true) + "**" : "");
    res.same_error_rows.push_back(row);
  }
  for (size_t i = 2; i < cands.size(); ++i) {
    const Candidate& c = cands[i];
    const RatioCi s = ratio_ci(c.total, now.total);  // default time / the setting's time
    const bool accurate = c.error.mean_abs <= kBar;
    std::vector<std::string> row = {res.name, c.label, ms_spread(c.total.min, c.total.median, c.total.max)};
    for (const auto& cell : by_role(c)) row.push_back(cell);
    row.push_back(error_255(c.error.max_abs));
    row.push_back(error_255(c.error.mean_abs));
    row.push_back(ci_text(s, 2) + ": " + verdict(s, kFastGoal, true) + (accurate ? "" : ", mean error over 1/255"));
    res.fast_rows.push_back(row);
    std::fprintf(stderr, "%s %s: x%.2f faster, mean %.3f/255\n", res.name.c_str(), c.label.c_str(), s.median,
                 c.error.mean_abs * 255);
  }
  std::fprintf(stderr, "%s: now x%.2f faster than the baseline\n", res.name.c_str(), speedup.median);
  return res;
}

int run(int argc, char** argv) {
  const Options opt = parse_options(argc, argv, kUsage);
  std::filesystem::create_directories(opt.out);
  Scene scene(opt.mesh);
  std::vector<StyleResult> results;
  for (const auto& path : example_styles(opt.styles))
    if (has_lic(compile_style(path))) results.push_back(run_style(scene, path, opt));
  if (results.empty()) {
    std::fprintf(stderr, "stylc_bench_lic: no LIC style matches --styles %s\n", opt.styles.c_str());
    return 2;
  }
  const std::vector<std::string> header = {"style", "shaders", "style passes ms", "pre-pass", "field", "LIC",
                                           "style pass", "max abs error", "mean abs error"};
  std::vector<std::vector<std::string>> same, fast;
  std::vector<std::string> lines;
  for (const auto& r : results) {
    same.insert(same.end(), r.same_error_rows.begin(), r.same_error_rows.end());
    fast.insert(fast.end(), r.fast_rows.begin(), r.fast_rows.end());
    for (const auto& l : r.lines) lines.push_back(r.name + ": " + l);
  }
  std::string md = "## LIC styles\n\n";
  md += "Every example style with LIC passes, `" + scene.mesh_name() + "` at " + std::to_string(opt.width) + "x" +
        std::to_string(opt.height) + " with the default camera, measured by `stylc_bench_lic` (bench/lic). Each "
        "candidate's style passes (every pass after the G-buffer) are timed interleaved in one run, one frame of each "
        "per round (" + std::to_string(opt.warmup) + " warm-up round(s) dropped, then " + std::to_string(opt.repeats) +
        " rounds); the columns per pass are medians in ms. Errors: the 8-bit output against the double-precision "
        "reference of the style at its own quality, on the same G-buffer. A goal is **met** when the whole 95 % "
        "confidence interval of the median per-round ratio meets it.\n\n";
  md += "### Against the frozen baseline (same error)\n\n";
  md += "**baseline**: the shaders and manifest stylc wrote for each style before the LIC passes were reworked, "
        "kept in bench/lic/baseline and loaded as an engine loads them. **now**: today's compiler at the same quality. "
        "Goal: at least " + fixed(kSameErrorGoal, 1) + "x faster.\n\n";
  std::vector<std::string> h1 = header;
  h1.push_back("baseline time / now");
  md += markdown_table(h1, same) + "\n";
  md += "### Faster settings\n\n";
  md += "Goal: for every LIC style a setting at least " + fixed(kFastGoal, 0) + "x faster than its default at a mean "
        "error within 1/255. The ratio is the default's time over the setting's, in the same run.\n\n";
  std::vector<std::string> h2 = header;
  h2[1] = "setting";
  h2.push_back("default time / setting");
  md += markdown_table(h2, fast) + "\n";
  for (const auto& l : lines) md += "- " + l + "\n";
  if (!lines.empty()) md += "\n";
  write_text_file(opt.out + "/lic.md", md);
  std::fprintf(stderr, "wrote %s/lic.md\n", opt.out.c_str());
  return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) { return bench::run_program("stylc_bench_lic", bench::run, argc, argv); }

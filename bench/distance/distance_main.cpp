// stylc_bench_distance: what the accuracy of the distance passes costs in time (docs/style-format.md,
// "Distance to contours"; issue #27 item 3).
//
// For every example style with distance passes, on one mesh at --size: the default compile and
// each knob of kKnobs. Each flood the GPU wrote is read back and its distances compared, pixel by
// pixel, with an exact Euclidean distance transform of the same seeds in double precision
// (tests/independent/distance_reference.h, Felzenszwalb-Huttenlocher, which shares no code with
// the compiler): mean and max error in pixels and the share of pixels more than 0.5 px off, over
// the pixels whose exact distance is within the style's reach. Then the error after the style's
// own map: the value of each layer's distance parametrization from the GPU's floods and from the
// exact distances, each through the map the style applies to it (atlas texels, the shader's
// lookup), in /255. The distance passes' GPU time is measured interleaved with the default's in
// one run, and for the styles whose reach allows it, against a brute-force search of the same
// radius (bench/distance/brute_force.h). Writes OUT/distance.md and OUT/distance-STYLE.png.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "bench/harness.h"
#include "brute_force.h"
#include "flood_error.h"
#include "stylc/maps.h"
#include "stylrun/style_plan.h"

namespace bench {


namespace {

const char* kUsage =
    "usage: stylc_bench_distance [--styles a,b] [--size WxH] [--repeats N] [--warmup N] [--mesh M] [--out DIR]\n"
    "Measures the distance passes' floods against an exact distance transform, per knob, and their\n"
    "time against the default's and a brute-force search. Writes DIR/distance.md.\n";

constexpr double kBar = 1.0 / 255.0;
constexpr double kFastGoal = 2.0;
constexpr double kShareGoal = 0.999;  // of the pixels within 0.5 px
constexpr int kMaxBruteRadius = 64;   // (2R + 1)^2 fetches a pixel: beyond this, not measured

struct Knob {
  std::string label;
  std::vector<std::string> settings;
};

// The knobs of the format (quality.distance_*); a reach below the style's own is one of them.
std::vector<Knob> knobs(double reach) {
  auto max = [](double r) { return "distance_max=" + fixed(std::max(1.0, std::round(r)), 0); };
  return {{"jfa+1", {"distance_passes=jfa+1"}},
          {"1+jfa", {"distance_passes=1+jfa"}},
          {"half", {"distance_resolution=half"}},
          {"half, jfa+1", {"distance_resolution=half", "distance_passes=jfa+1"}},
          {"max / 2", {max(reach / 2)}},
          {"max / 4", {max(reach / 4)}}};
}

bool is_distance(stylc::ir::Op op) {
  return op == stylc::ir::Op::Contour || op == stylc::ir::Op::Outside || op == stylc::ir::Op::Sculpt;
}

// A distance parametrization a layer reads through a map: the map's atlas row.
struct MappedDistance {
  stylc::ir::NodeId node;
  int row = -1;
  std::string map;
};

std::vector<MappedDistance> mapped_distances(const stylc::CompileResult& c) {
  const stylc::ir::Module& m = c.module;
  auto row_of = [&](int map) {
    for (size_t r = 0; c.atlas && r < c.atlas->rows.size(); ++r)
      if (c.atlas->rows[r].map == map) return static_cast<int>(r);
    return -1;
  };
  std::vector<MappedDistance> out;
  for (const auto& n : m.nodes)
    if (n.op == stylc::ir::Op::Map && is_distance(m.nodes[n.args[0]].op))
      out.push_back({n.args[0], row_of(n.ref), m.maps[n.ref].name});
  for (const auto& l : m.layers)
    if (is_distance(m.nodes[l.behavior].op) && l.color_map >= 0)
      out.push_back({l.behavior, row_of(l.color_map), m.maps[l.color_map].name});
  return out;
}

struct Floods {
  stylc::FloodImage contour, centre;
  std::vector<uint8_t> centre_seeds;
  bool has_centre = false;
};

// The last pass of each flood, as the plan lists them (a brute-force plan has no compile).
Floods read_floods(StyleRun& run) {
  std::string contour, centre;
  int stride = 1;
  for (const auto& p : run.plan().passes) {
    if (p.role == "contour_jump") contour = p.name;
    if (p.role == "centre_jump") centre = p.name;
    if (p.role == "contour" && p.half_resolution) stride = 2;
  }
  Floods f;
  f.contour = flood_from(run.renderer().read_output(contour), stride);
  if (!centre.empty()) {
    f.has_centre = true;
    f.centre = flood_from(run.renderer().read_output(centre), stride);
    f.centre_seeds = seed_mask(run.renderer().read_output("centre"), static_cast<int>(run.width()), static_cast<int>(run.height()));
  }
  return f;
}

struct MapError {
  double mean = 0, max = 0;
  size_t pixels = 0;
};

// The value of each mapped node at every pixel from the floods (the style pass's formulas,
// stylc/distance.h, with the candidate's own reach `flood_reach`), and exactly at the style's
// reach (independent/distance_reference.h); `c` is the style's default compile.
MapError map_error(const stylc::CompileResult& c, double flood_reach, int w, int h, const Floods& floods,
                   const independent::DistanceFrame& exact, const std::vector<MappedDistance>& mapped,
                   const std::vector<uint8_t>& covered) {
  const double reach = c.module.passes.distance.settings.reach;
  const double width = c.module.param(*c.module.find_param("contour_width")).value;
  MapError e;
  double sum = 0;
  for (const MappedDistance& md : mapped) {
    const stylc::ir::Node& n = c.module.nodes[md.node];
    const auto texels = c.atlas->texels(md.row);
    const stylc::MapFilter filter = c.atlas->rows[md.row].filter;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool on = covered[static_cast<size_t>(y) * w + x];
        double gpu = 0, ref = 0;
        const float dc = stylc::seed_distance(floods.contour, x, y, h, flood_reach);
        if (n.op == stylc::ir::Op::Outside) {
          // Beyond the silhouette, where the exact distance is within the layer's extend.
          if (on || !independent::within_extend(exact, x, y, n.value, reach)) continue;
          gpu = stylc::outside_value(dc, static_cast<float>(n.value));
          ref = independent::outside_at(exact, x, y, n.value, reach);
        } else {
          if (!on) continue;
          if (n.op == stylc::ir::Op::Contour) {
            gpu = stylc::contour_value(dc, static_cast<float>(width));
            ref = independent::contour_at(exact, x, y, width, reach);
          } else {
            const float dm = stylc::seed_distance(floods.centre, x, y, h, flood_reach);
            gpu = stylc::sculpt_value(dc, dm, static_cast<float>(flood_reach));
            ref = independent::sculpt_at(exact, x, y, reach);
          }
        }
        const stylc::Color a = stylc::lookup(texels, filter, gpu), b = stylc::lookup(texels, filter, ref);
        double err = 0;
        for (int k = 0; k < 4; ++k) err = std::max(err, std::abs(a[k] - b[k]));
        sum += err;
        e.max = std::max(e.max, err);
        ++e.pixels;
      }
  }
  if (e.pixels) e.mean = sum / static_cast<double>(e.pixels);
  return e;
}

independent::Image image_of(const stylrun::FloatImage& f) {
  return {static_cast<int>(f.width), static_cast<int>(f.height), static_cast<int>(f.channels), f.pixels};
}

struct Candidate {
  std::string label;
  std::unique_ptr<StyleRun> run;
  FloodError contour, centre;
  MapError map;
  std::vector<double> distance_ms;  // per round, the distance passes summed
  Timing total;
  bool brute = false;
};

double timed(Candidate& c) {
  const double ms = c.run->time_once();
  double sum = 0;
  const auto& per_pass = c.run->renderer().pass_ms();
  for (size_t p = 0; p < per_pass.size(); ++p) {
    const std::string& role = c.run->plan().passes[p].role;
    if (per_pass[p] && (role == "contour" || role == "contour_jump" || role == "centre" || role == "centre_jump"))
      sum += *per_pass[p];
  }
  c.distance_ms.push_back(sum);
  return ms;
}

struct StyleResult {
  std::string name;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> lines;
  PlotSpec plot;
};

std::string pct(double share) { return fixed(100.0 * share, 3) + " %"; }

StyleResult run_style(const Scene& scene, const std::string& path, const Options& opt) {
  StyleResult res;
  res.name = style_name(path);
  std::vector<Candidate> cands;
  cands.push_back({"default", std::make_unique<StyleRun>(scene, compile_style(path), opt.width, opt.height)});
  StyleRun& base = *cands[0].run;
  const auto& settings = base.compiled().module.passes.distance.settings;
  const double reach = settings.reach;
  const int w = static_cast<int>(opt.width), h = static_cast<int>(opt.height);
  for (const Knob& k : knobs(reach))
    cands.push_back({k.label, std::make_unique<StyleRun>(scene, compile_style(path, k.settings), opt.width, opt.height)});
  const int radius = static_cast<int>(std::ceil(reach * h / 1080.0));
  if (radius <= kMaxBruteRadius) {
    Candidate b{"brute force, radius " + std::to_string(radius) + " px"};
    b.run = std::make_unique<StyleRun>(scene, with_brute_force(stylrun::plan_from(base.compiled()), "contour", radius), opt.width,
                                       opt.height);
    b.brute = true;
    cands.push_back(std::move(b));
  } else {
    res.lines.push_back("no brute-force search: a radius of " + std::to_string(radius) + " px is " +
                        std::to_string((2 * radius + 1) * (2 * radius + 1)) + " fetches a pixel");
  }
  // The exact distances, on the G-buffer every candidate drew (same scene, camera and size).
  independent::GBufferImages g;
  g.normal = image_of(base.renderer().gbuffer().read_back(stylrun::GBufferChannel::normal));
  g.depth = image_of(base.renderer().gbuffer().read_back(stylrun::GBufferChannel::depth));
  const independent::DistanceFrame exact = independent::distance_frame(g);
  const auto mapped = mapped_distances(base.compiled());
  const double reach_px = reach * h / 1080.0;
  // The pixels the style pass reads a distance at: the object's, and beyond the silhouette those
  // within the widest extend.
  const double extend_px = base.compiled().module.widest_extend() * h / 1080.0;
  std::vector<uint8_t> read = exact.covered;
  for (size_t i = 0; i < read.size(); ++i)
    read[i] = read[i] || (exact.to_contour[i].found() && exact.to_contour[i].distance <= extend_px);
  for (Candidate& c : cands) {
    const Floods f = read_floods(*c.run);
    c.contour = flood_error(f.contour, w, exact.to_contour, read, reach_px);
    if (f.has_centre) c.centre = flood_error(f.centre, w, independent::exact_nearest_sites(w, h, f.centre_seeds), exact.covered, reach_px);
    const double flood_reach = c.brute ? reach : c.run->compiled().module.passes.distance.settings.reach;
    c.map = map_error(base.compiled(), flood_reach, w, h, f, exact, mapped, exact.covered);
  }
  std::vector<std::function<double()>> calls;
  for (auto& c : cands) calls.push_back([&c] { return timed(c); });
  const std::vector<Timing> t = measure_interleaved(calls, opt.repeats, opt.warmup);
  for (size_t i = 0; i < cands.size(); ++i) {
    cands[i].total = t[i];
    cands[i].distance_ms.erase(cands[i].distance_ms.begin(),
                               cands[i].distance_ms.begin() + std::min<size_t>(opt.warmup, cands[i].distance_ms.size()));
  }
  const Timing base_ms = summarize(cands[0].distance_ms);
  res.plot.title = res.name + ": distance passes";
  res.plot.x_label = "distance passes' time / the default's";
  res.plot.y_label = "mean error after the map (/255)";
  bool fast_found = false;
  for (const Candidate& c : cands) {
    const Timing ms = summarize(c.distance_ms);
    const RatioCi ratio = ratio_ci(ms, base_ms);  // the default's time / this one's
    const bool is_default = &c == &cands[0];
    std::vector<std::string> row = {res.name, c.label, std::to_string(c.run->plan().passes.size() - 1),
                                    ms_spread(ms.min, ms.median, ms.max), is_default ? "1" : ci_text(ratio, 2),
                                    fixed(c.contour.mean, 3), fixed(c.contour.max, 2), pct(c.contour.share_off),
                                    c.centre.pixels ? fixed(c.centre.mean, 3) + " / " + pct(c.centre.share_off) : "–",
                                    fixed(c.map.mean * 255, 3), fixed(c.map.max * 255, 1)};
    res.rows.push_back(row);
    if (!c.brute) res.plot.points.push_back({ms.median / base_ms.median, std::max(c.map.mean * 255, 1e-4), c.label, is_default});
    if (!is_default && !c.brute && c.map.mean <= kBar && ratio.lo >= kFastGoal) fast_found = true;
    std::fprintf(stderr, "%s %s: %.2f ms, contour %.3f px mean, %.4f %% off, map %.3f/255\n", res.name.c_str(),
                 c.label.c_str(), ms.median, c.contour.mean, 100 * c.contour.share_off, c.map.mean * 255);
  }
  const Candidate& d = cands[0];
  res.lines.push_back("the default within 0.5 px of the exact distance on " + pct(1 - d.contour.share_off) +
                      " of the pixels within the reach (goal " + pct(kShareGoal) + "): **" +
                      (1 - d.contour.share_off >= kShareGoal ? "met" : "not met") + "**");
  res.lines.push_back("the default's mean error after the map " + fixed(d.map.mean * 255, 3) + "/255 (goal 1/255): **" +
                      (d.map.mean <= kBar ? "met" : "not met") + "**");
  res.lines.push_back(std::string("a knob at least 2x faster within 1/255 on average: **") +
                      (fast_found ? "met" : "not met") + "**");
  for (const Candidate& c : cands)
    if (c.brute) {
      const RatioCi r = ratio_ci(summarize(d.distance_ms), summarize(c.distance_ms));  // brute / default
      res.lines.push_back("brute force of the same radius against the default: " + ci_text(r, 2) + " the default's time");
    }
  return res;
}

int run(int argc, char** argv) {
  const Options opt = parse_options(argc, argv, kUsage);
  std::filesystem::create_directories(opt.out);
  Scene scene(opt.mesh);
  std::vector<StyleResult> results;
  for (const auto& path : example_styles(opt.styles))
    if (compile_style(path).module.passes.distance.contour) results.push_back(run_style(scene, path, opt));
  if (results.empty()) {
    std::fprintf(stderr, "stylc_bench_distance: no distance style matches --styles %s\n", opt.styles.c_str());
    return 2;
  }
  const Machine machine = describe_machine(scene.context());
  std::string md = "## Distance passes\n\n";
  md += "Every example style with distance passes, `" + scene.mesh_name() + "` at " + std::to_string(opt.width) + "x" +
        std::to_string(opt.height) + " with the default camera, measured by `stylc_bench_distance` (bench/distance) on " +
        machine_line(machine) + ". Each flood's distances against an exact Euclidean distance transform of the same "
        "seeds in double precision (Felzenszwalb-Huttenlocher, tests/independent/distance_reference.h), over the pixels "
        "whose exact distance is within the style's reach: mean and max error in pixels, share more than 0.5 px off (the "
        "centre-line flood of sculpt against the exact transform of its own seeds). After the map: each layer's distance "
        "parametrization from the floods and from the exact distances (with sculpt, the exact centre line too), each through "
        "the map the style applies to it, mean and max over the pixels it is drawn on, in /255. Pixels counted: those the "
        "style pass reads a distance at (the object's, and beyond the silhouette those within the widest `extend`). Time: the distance passes' "
        "GPU time, interleaved in one run (" + std::to_string(opt.warmup) + " warm-up round(s) dropped, then " +
        std::to_string(opt.repeats) + " rounds), medians in ms; the ratio is the default's over the candidate's, per "
        "round, with its 95 % confidence interval.\n\n";
  const std::vector<std::string> header = {"style", "setting", "passes", "distance passes ms", "default / this",
                                           "mean px", "max px", "> 0.5 px", "centre flood mean px / > 0.5 px",
                                           "after map mean /255", "after map max /255"};
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : results) rows.insert(rows.end(), r.rows.begin(), r.rows.end());
  md += markdown_table(header, rows) + "\n";
  for (const auto& r : results) {
    for (const auto& l : r.lines) md += "- " + r.name + ": " + l + "\n";
    const std::string png = "distance-" + r.name + ".png";
    write_plot_png(opt.out + "/" + png, r.plot);
    md += "\n![" + r.plot.title + "](images/bench/" + png + ")\n\n";
  }
  write_text_file(opt.out + "/distance.md", md);
  std::fprintf(stderr, "wrote %s/distance.md\n", opt.out.c_str());
  return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) { return bench::run_program("stylc_bench_distance", bench::run, argc, argv); }

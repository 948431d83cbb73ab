// stylc_bench_shadow: what shadow(L)'s accuracy knobs cost in time (docs/style-format.md, "Cast
// shadows"; issue #28 item 3).
//
// bench/shadow/shadow-key.yaml (the raw parametrization, so the output is shadow(key)) on one mesh
// at --size, at the default knobs and each knob of kKnobs. The output is compared, pixel by pixel,
// with whether the light reaches the pixel's surface point: a ray cast toward the light against
// the mesh's triangles in double precision (tests/independent/shadow_reference.h, Embree, which
// shares nothing with the shadow pass). The reference has no bias and no filter: it is the
// visibility the knobs approximate. Reported: the mean error over every covered pixel (a soft or
// late edge counts there), and away from shadow boundaries (pixels whose surface point is within
// 3 default-map texels of a change of visibility are left out, the same pixels for every knob)
// the share within 1/255, the lit pixels the map darkens below 0.5 (acne) and the shadowed ones
// it leaves above 0.5 (leaks). Time: the shadow pass's and the whole style's GPU time, interleaved
// in one run; the price of shadows in a style (styles/toon.yaml against styles/toon-shadow.yaml).
// Writes OUT/shadow.md and OUT/shadow.png.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/glm.hpp>

#include "bench/harness.h"
#include "independent/shadow_reference.h"
#include "stylrun/mesh.h"
#include "stylrun/style_plan.h"

namespace bench {
namespace {

const char* kUsage =
    "usage: stylc_bench_shadow [--size WxH] [--repeats N] [--warmup N] [--mesh M] [--out DIR]\n"
    "Measures shadow(L)'s knobs against visibility by ray casting, and their time against the\n"
    "default's. Writes DIR/shadow.md.\n";

constexpr double kBoundaryTexels = 3;  // of the default map (pcf3's reach and a texel more)
constexpr int kDefaultMap = 2048;      // quality.shadow_resolution's default

struct Knob {
  std::string label;
  std::vector<std::string> settings;
};

const std::vector<Knob> kKnobs = {
    {"default (2048, pcf3, bias 1)", {}},
    {"resolution 512", {"shadow_resolution=512"}},
    {"resolution 1024", {"shadow_resolution=1024"}},
    {"resolution 4096", {"shadow_resolution=4096"}},
    {"filter none", {"shadow_filter=none"}},
    {"filter pcf5", {"shadow_filter=pcf5"}},
    {"bias 0", {"shadow_bias=0"}},
    {"bias 0.25", {"shadow_bias=0.25"}},
    {"bias 4", {"shadow_bias=4"}},
};

using Vec3 = std::array<double, 3>;
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 unit(const Vec3& v) {
  const double l = std::sqrt(dot(v, v));
  return {v[0] / l, v[1] / l, v[2] / l};
}
Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// The exact visibility of every covered pixel, and whether it is near a boundary.
struct Exact {
  std::vector<int8_t> visible;  // -1 not covered, 0 in shadow (cast or attached), 1 lit
  std::vector<uint8_t> boundary;
  // Shadowed only by surface within the default bias of the point along the light: near the
  // terminator of a tessellated surface the flat neighbouring facets occlude a point whose
  // smooth normal faces the light. The documented bias lets no knob see them (it does not draw
  // a lit surface's own facets as casters); they are counted apart, out of every figure.
  std::vector<uint8_t> near_only;
  size_t covered = 0, cast = 0, near_boundary = 0, near_occluded = 0;
};

Exact exact_visibility(StyleRun& run, const std::string& mesh_source) {
  const stylrun::Mesh mesh = stylrun::load_mesh(mesh_source);
  independent::Triangles tri;
  for (const auto& p : mesh.positions) tri.vertices.push_back({p.x, p.y, p.z});
  tri.indices = mesh.indices;
  const independent::RayScene scene(tri);
  const auto normal = run.renderer().gbuffer().read_back(stylrun::GBufferChannel::normal);
  const auto position = run.renderer().gbuffer().read_back(stylrun::GBufferChannel::position);
  const glm::vec4 lv = run.frame().lights.at("key");
  // View-space directions back to model space (the mesh is drawn untransformed): R^T v.
  const glm::mat3 r(run.frame().camera.view);
  auto to_model = [&](const glm::vec3& v) {
    const glm::vec3 m = glm::transpose(r) * v;
    return unit({m.x, m.y, m.z});
  };
  const Vec3 l = to_model(glm::vec3(lv));
  const Vec3 x = unit(cross(std::abs(l[1]) > 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0}, l)), y = cross(l, x);
  const double radius = run.frame().object.w > 0 ? 1.0 / run.frame().object.w : 1.0;
  const double band = kBoundaryTexels * 2 * radius / kDefaultMap, tnear = 1e-4 * radius;
  Exact e;
  const size_t n = static_cast<size_t>(normal.width) * normal.height;
  e.visible.assign(n, -1);
  e.boundary.assign(n, 0);
  e.near_only.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const float* nv = &normal.pixels[i * normal.channels];
    if (!(nv[3] > 0.5f)) continue;
    ++e.covered;
    const float* pv = &position.pixels[i * position.channels];
    const Vec3 nm = to_model({nv[0], nv[1], nv[2]}), p{pv[0], pv[1], pv[2]};
    const double v = scene.visibility(p, nm, l, tnear);
    e.visible[i] = static_cast<int8_t>(v);
    const double nl = dot(nm, l);
    if (nl <= 1e-4) continue;  // attached: 0 for every knob, no boundary to blur
    // The probes start beyond the surface near them as the default bias does (the independent
    // test's rule, docs/style-format.md "Cast shadows"): a probe point on the tangent plane of a
    // saddle lies under the surface, and a ray from there would find the point's own surface.
    const double tan_theta = std::min(std::sqrt(std::max(1 - nl * nl, 0.0)) / nl, 64.0);
    const double probe_near = std::max(tnear, (1 + 2 * std::sqrt(2.0) * tan_theta) * 2 * radius / kDefaultMap);
    if (v == 0 && !scene.occluded(p, l, probe_near)) {
      e.near_only[i] = 1;
      ++e.near_occluded;
      continue;
    }
    e.cast += v == 0;
    for (int k = 0; k < 8 && !e.boundary[i]; ++k) {
      const double phi = k * M_PI / 4, c = std::cos(phi) * band, s = std::sin(phi) * band;
      const Vec3 d{c * x[0] + s * y[0], c * x[1] + s * y[1], c * x[2] + s * y[2]};
      const double t = -dot(nm, d) / nl;  // back onto the tangent plane along l
      const Vec3 q{p[0] + d[0] + t * l[0], p[1] + d[1] + t * l[1], p[2] + d[2] + t * l[2]};
      e.boundary[i] = scene.occluded(q, l, probe_near) != (v == 0);
    }
    e.near_boundary += e.boundary[i];
  }
  return e;
}

struct Error {
  double mean_all = 0, agree = 0, acne = 0, leak = 0;
};

Error measure(const std::vector<float>& out8, const Exact& e) {
  Error r;
  double sum = 0;
  size_t all = 0, away = 0, agree = 0, lit = 0, acne = 0, shadowed = 0, leak = 0;
  for (size_t i = 0; i < e.visible.size(); ++i) {
    if (e.visible[i] < 0 || e.near_only[i]) continue;
    const double got = out8[i * 4], want = e.visible[i];
    sum += std::abs(got - want);
    ++all;
    if (e.boundary[i]) continue;
    ++away;
    agree += std::abs(got - want) <= 1.0 / 255;
    if (want == 1) ++lit, acne += got < 0.5;
    else ++shadowed, leak += got > 0.5;
  }
  r.mean_all = all ? sum / all : 0;
  r.agree = away ? static_cast<double>(agree) / away : 0;
  r.acne = lit ? static_cast<double>(acne) / lit : 0;
  r.leak = shadowed ? static_cast<double>(leak) / shadowed : 0;
  return r;
}

struct Candidate {
  std::string label;
  std::unique_ptr<StyleRun> run;
  Error error;
  std::vector<double> shadow_ms;
};

double timed(Candidate& c) {
  const double ms = c.run->time_once();
  double sum = 0;
  const auto& per_pass = c.run->renderer().pass_ms();
  for (size_t p = 0; p < per_pass.size(); ++p)
    if (per_pass[p] && c.run->plan().passes[p].role == "shadow") sum += *per_pass[p];
  c.shadow_ms.push_back(sum);
  return ms;
}

std::string pct(double share) { return fixed(100.0 * share, 3) + " %"; }

int run(int argc, char** argv) {
  const Options opt = parse_options(argc, argv, kUsage);
  std::filesystem::create_directories(opt.out);
  Scene scene(opt.mesh);
  const std::string style = source_dir() + "/bench/shadow/shadow-key.yaml";
  std::vector<Candidate> cands;
  for (const Knob& k : kKnobs)
    cands.push_back({k.label, std::make_unique<StyleRun>(scene, compile_style(style, k.settings), opt.width, opt.height), {}, {}});
  const Exact exact = exact_visibility(*cands[0].run, opt.mesh);
  for (Candidate& c : cands) c.error = measure(c.run->output8(), exact);
  // The price of shadows in a style: the paper's toon without and with them.
  StyleRun toon(scene, compile_style(source_dir() + "/styles/toon.yaml"), opt.width, opt.height);
  Candidate toon_shadow{"toon-shadow",
                        std::make_unique<StyleRun>(scene, compile_style(source_dir() + "/styles/toon-shadow.yaml"), opt.width, opt.height), {}, {}};

  std::vector<std::function<double()>> calls;
  for (auto& c : cands) calls.push_back([&c] { return timed(c); });
  calls.push_back([&toon] { return toon.time_once(); });
  calls.push_back([&toon_shadow] { return timed(toon_shadow); });
  const std::vector<Timing> t = measure_interleaved(calls, opt.repeats, opt.warmup);
  auto drop_warmup = [&](Candidate& c) {
    c.shadow_ms.erase(c.shadow_ms.begin(), c.shadow_ms.begin() + std::min<size_t>(opt.warmup, c.shadow_ms.size()));
  };
  for (auto& c : cands) drop_warmup(c);
  drop_warmup(toon_shadow);

  PlotSpec plot;
  plot.title = "shadow(key) on " + scene.mesh_name();
  plot.x_label = "style time / the default's";
  plot.y_label = "mean error over covered pixels";
  std::vector<std::vector<std::string>> rows;
  for (size_t i = 0; i < cands.size(); ++i) {
    const Candidate& c = cands[i];
    const Timing sm = summarize(c.shadow_ms);
    const RatioCi ratio = ratio_ci(t[i], t[0]);  // the default's time / this one's
    rows.push_back({c.label, ms_spread(sm.min, sm.median, sm.max), ms_spread(t[i].min, t[i].median, t[i].max),
                    i == 0 ? "1" : ci_text(ratio, 2), fixed(c.error.mean_all, 4), pct(c.error.agree), pct(c.error.acne),
                    pct(c.error.leak)});
    plot.points.push_back({t[i].median / t[0].median, std::max(c.error.mean_all, 1e-5), c.label, i == 0});
    std::fprintf(stderr, "%s: shadow pass %.2f ms, style %.2f ms, mean %.4f, agree %.3f %%, acne %.3f %%, leak %.3f %%\n",
                 c.label.c_str(), sm.median, t[i].median, c.error.mean_all, 100 * c.error.agree, 100 * c.error.acne,
                 100 * c.error.leak);
  }
  const size_t toon_i = cands.size(), shadow_i = cands.size() + 1;
  const Timing toon_shadow_pass = summarize(toon_shadow.shadow_ms);
  const Machine machine = describe_machine(scene.context());
  std::string md = "## Shadow maps\n\n";
  md += "`shadow(key)` (bench/shadow/shadow-key.yaml, the light at azimuth 100, elevation 30) on `" + scene.mesh_name() +
        "` at " + std::to_string(opt.width) + "x" + std::to_string(opt.height) +
        " with the default camera, measured by `stylc_bench_shadow` (bench/shadow) on " + machine_line(machine) +
        ". Each knob's output against the visibility of each covered pixel's surface point by a ray cast toward the "
        "light through the mesh's triangles in double precision (Embree, tests/independent/shadow_reference.h; no bias, "
        "no filter): the mean error over the " + std::to_string(exact.covered - exact.near_occluded) + " covered pixels (" +
        std::to_string(exact.cast) + " of them in a cast shadow), where soft and late edges count (" +
        std::to_string(exact.near_occluded) + " more are left out of every figure: shadowed only by the surface within "
        "the default bias of the point, the flat neighbouring facets of a tessellated surface near its terminator, which "
        "the documented bias keeps every knob from drawing); then away from shadow "
        "boundaries (the " + std::to_string(exact.near_boundary) + " pixels within " + fixed(kBoundaryTexels, 0) +
        " default-map texels of a change of visibility left out, the same for every knob): the share within 1/255, lit "
        "pixels darker than 0.5 (acne) and shadowed pixels brighter than 0.5 (leaks). Time: the shadow pass's and the "
        "style's GPU time, interleaved in one run (" + std::to_string(opt.warmup) + " warm-up round(s) dropped, then " +
        std::to_string(opt.repeats) + " rounds), medians in ms; the ratio is the default's over the knob's, per round, "
        "with its 95 % confidence interval.\n\n";
  md += markdown_table({"setting", "shadow pass ms", "style ms", "default / this", "mean error, all covered",
                        "within 1/255 away from boundaries", "acne", "leaks"},
                       rows) +
        "\n";
  md += "- The price of shadows in a style: `styles/toon.yaml` " + fixed(t[toon_i].median, 2) + " ms, `styles/toon-shadow.yaml` " +
        fixed(t[shadow_i].median, 2) + " ms (" + ci_text(ratio_ci(t[toon_i], t[shadow_i]), 2) +
        " toon's time), of which the shadow pass " + fixed(toon_shadow_pass.median, 2) + " ms.\n";
  md += "\n![" + plot.title + "](images/bench/shadow.png)\n\n";
  write_plot_png(opt.out + "/shadow.png", plot);
  write_text_file(opt.out + "/shadow.md", md);
  std::fprintf(stderr, "wrote %s/shadow.md\n", opt.out.c_str());
  return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) { return bench::run_program("stylc_bench_shadow", bench::run, argc, argv); }

// stylc_bench_ladder: pay for what you use, in code and in pixels. (1) The ladder of
// bench/ladder/*.yaml, one diffuse layer up to every feature at once: SPIR-V instructions,
// G-buffer attachments, G-buffer / style / frame time (DIR/ladder.md). (2) Coverage: one
// style on a sphere the camera approaches until it fills the screen, style-pass time against
// covered area with the scissor over the object's screen rectangle on and off
// (DIR/coverage.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>

#include "bench/harness.h"
#include "stylrun/camera.h"
#include "study_util.h"

namespace fs = std::filesystem;
using namespace stylrun;
using namespace stylbench;

namespace {

double value(std::optional<double> ms) {
  if (!ms) throw std::runtime_error("the device has no timestamp queries");
  return *ms;
}

std::string spread(const bench::Timing& t) {
  return bench::ms_spread(t.min, t.median, t.max);
}

// --- ladder -------------------------------------------------------------------------------

struct Rung {
  std::string name;
  std::unique_ptr<bench::StyleRun> run;
  std::vector<double> gbuffer_ms, style_ms, wall_ms;  // every frame, warm-up rounds included
};

std::string ladder(const bench::Scene& scene, const bench::Options& opt) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(bench::source_dir()) / "bench/ladder"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Rung> rungs;
  for (const fs::path& f : files) {
    Rung& r = rungs.emplace_back();
    r.name = f.stem().string();
    r.run = std::make_unique<bench::StyleRun>(scene, bench::compile_style(f.string()), opt.width, opt.height);
  }
  // A whole frame (G-buffer and style passes) per call; the frame's GPU time is returned.
  std::vector<std::function<double()>> frames;
  for (Rung& r : rungs)
    frames.push_back([&r, &scene] {
      const double t0 = now_ms();
      r.run->renderer().render(scene.gpu_mesh(), scene.bounds(), scene.view());
      r.wall_ms.push_back(now_ms() - t0);
      r.gbuffer_ms.push_back(value(r.run->renderer().gbuffer_ms()));
      r.style_ms.push_back(value(r.run->renderer().style_ms()));
      return r.gbuffer_ms.back() + r.style_ms.back();
    });
  const std::vector<bench::Timing> frame = bench::measure_interleaved(frames, opt.repeats, opt.warmup);
  auto timed = [&](const std::vector<double>& all) {
    return bench::summarize({all.begin() + std::min<size_t>(opt.warmup, all.size()), all.end()});
  };
  std::vector<std::vector<std::string>> rows;
  for (size_t i = 0; i < rungs.size(); ++i) {
    const Rung& r = rungs[i];
    const stylc::CompileResult& c = r.run->compiled();
    const GBuffer& g = r.run->renderer().gbuffer();
    std::string images;
    for (const GBufferChannel ch : g.channels().list()) images += (images.empty() ? "" : ", ") + std::string(channel_name(ch));
    rows.push_back({r.name, std::to_string(c.module.layers.size()), std::to_string(c.passes.size()),
                    std::to_string(bench::spirv_instructions(c)), images,
                    std::to_string(g.color_attachment_count()) + " + " + std::to_string(g.depth_buffer_count()),
                    spread(timed(r.gbuffer_ms)), spread(timed(r.style_ms)), spread(frame[i]), spread(timed(r.wall_ms))});
  }
  std::ostringstream md;
  md << "## Pay for what you use: the ladder\n\n"
     << "Measured by `stylc_bench_ladder` (bench/cost): " << bench::machine_line(bench::describe_machine(scene.context())) << ", " << load_line()
     << ". The styles of `bench/ladder/`, each adding one feature to the one before; `" << scene.mesh_name() << "` at "
     << opt.width << "x" << opt.height << ", camera (30°, 20°). " << opt.repeats << " frames per style after "
     << opt.warmup
     << " warm-up frame(s) and the first (JIT) frame, the styles interleaved; GPU timestamps, median (min – max) in ms. "
        "Frame = G-buffer + style passes on the GPU; wall = the whole `render()` call (uniforms, submissions, waits).\n\n"
     << bench::markdown_table({"style", "layers", "passes", "SPIR-V instructions (all passes)", "G-buffer images",
                               "colour attachments + depth buffers", "G-buffer ms", "style ms", "frame ms", "wall ms"},
                              rows)
     << "\nA style pays only for what it uses: the G-buffer holds only the channels the live IR reads (`thickness` adds "
        "the back-face depth pass), and only LIC adds passes.\n";
  return md.str();
}

// --- coverage -----------------------------------------------------------------------------

// The fraction of a width x height image a centred disc of radius rho (in half image heights)
// covers.
double disc_fraction(double rho, double aspect) {
  const int w = 384, h = 216;
  int in = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double px = ((x + 0.5) / w * 2 - 1) * aspect, py = (y + 0.5) / h * 2 - 1;
      in += px * px + py * py <= rho * rho;
    }
  return double(in) / (w * h);
}

// Camera distance, in sphere radii, at which a centred sphere covers about `fraction` of the
// image (its outline is a disc of radius tan(asin(1/d)) / tan(fov/2) half heights).
double distance_for(double fraction, double aspect, float fov_y_deg) {
  double lo = 0.01, hi = 3.0;
  if (fraction >= 1.0) lo = hi = 1.1 * std::sqrt(aspect * aspect + 1);  // the corners too
  for (int i = 0; i < 40 && fraction < 1.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    (disc_fraction(mid, aspect) < fraction ? lo : hi) = mid;
  }
  return 1.0 / std::sin(std::atan(hi * std::tan(glm::radians(fov_y_deg) / 2)));
}

std::string coverage(const bench::Options& opt, const std::string& style) {
  const bench::Scene scene("builtin:sphere");
  const double aspect = double(opt.width) / opt.height;
  bench::StyleRun run(scene, bench::compile_style((fs::path(bench::source_dir()) / style).string()), opt.width, opt.height);
  StyleRenderer& renderer = run.renderer();
  const std::vector<double> targets{0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0};
  struct Setting {
    ViewSettings view;
    double covered = 0, scissor_area = 0;
  };
  std::vector<Setting> settings;
  for (double t : targets) {
    Setting s;
    s.view = scene.view();
    s.view.orbit.elevation_deg = 0;
    s.view.orbit.distance = float(scene.bounds().radius * distance_for(t, aspect, s.view.orbit.fov_y_deg));
    renderer.set_scissor_enabled(true);
    renderer.render(scene.gpu_mesh(), scene.bounds(), s.view);  // also the JIT at the first draw
    const FloatImage n = renderer.gbuffer().read_back(GBufferChannel::normal);
    size_t covered = 0;
    for (uint32_t y = 0; y < n.height; ++y)
      for (uint32_t x = 0; x < n.width; ++x) covered += n.at(x, y, 3) > 0.5f;
    const double pixels = double(opt.width) * opt.height;
    s.covered = double(covered) / pixels;
    const VkRect2D r = renderer.scissor().value_or(VkRect2D{{0, 0}, {opt.width, opt.height}});
    s.scissor_area = double(r.extent.width) * r.extent.height / pixels;
    settings.push_back(s);
  }
  // Every setting with the scissor on and off, interleaved; each call renders the frame (the
  // G-buffer is the same either way) and returns the style pass's time.
  std::vector<std::function<double()>> candidates;
  for (const Setting& s : settings)
    for (bool on : {true, false})
      candidates.push_back([&renderer, &scene, &s, on] {
        renderer.set_scissor_enabled(on);
        renderer.render(scene.gpu_mesh(), scene.bounds(), s.view);
        return value(renderer.style_ms());
      });
  const std::vector<bench::Timing> t = bench::measure_interleaved(candidates, opt.repeats, opt.warmup);
  renderer.set_scissor_enabled(true);
  std::vector<std::vector<std::string>> rows;
  for (size_t i = 0; i < settings.size(); ++i) {
    const bench::Timing &on = t[2 * i], &off = t[2 * i + 1];
    rows.push_back({bench::fixed(100 * settings[i].covered, 1) + " %", bench::fixed(100 * settings[i].scissor_area, 1) + " %",
                    spread(on), spread(off), bench::fixed(off.median / on.median, 2)});
  }
  // Least squares of the median time against the covered fraction: the pass's fixed cost and
  // the cost of covering the whole image.
  auto fit = [&](size_t offset, bool by_rectangle = false) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(settings.size());
    for (size_t i = 0; i < settings.size(); ++i) {
      const double x = by_rectangle ? settings[i].scissor_area : settings[i].covered, y = t[2 * i + offset].median;
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return std::pair<double, double>{(sy - slope * sx) / n, slope};
  };
  const auto [a_on, b_on] = fit(0);
  const auto [a_off, b_off] = fit(1);
  const auto [a_rect, b_rect] = fit(0, true);
  std::ostringstream md;
  md << "## Pay for what you use: time against covered area\n\n"
     << "Measured by `stylc_bench_ladder` (bench/cost): " << bench::machine_line(bench::describe_machine(scene.context())) << ", " << load_line()
     << ". `" << style << "` on `builtin:sphere` at " << opt.width << "x" << opt.height
     << ", the camera moved toward the sphere until it fills the image; style-pass GPU time, median (min – max) in ms "
        "of "
     << opt.repeats
     << " frames per setting, every setting with the scissor on and off interleaved. **Scissor on** (the runtime's "
        "default): the pass is drawn over the screen rectangle containing the object's bounding sphere; **off**: over "
        "the whole image, where lavapipe shades the uncovered pixels too (they read the coverage and return early, "
        "which saves little: branches run under a mask).\n\n"
     << bench::markdown_table({"covered (of the image)", "scissor rectangle (of the image)", "style ms, scissor on",
                               "style ms, scissor off", "off ÷ on"},
                              rows)
     << "\nLeast-squares fit of the medians, style ms ≈ a + b × covered fraction: scissor on a = " << bench::fixed(a_on, 2)
     << ", b = " << bench::fixed(b_on, 1) << "; scissor off a = " << bench::fixed(a_off, 2) << ", b = " << bench::fixed(b_off, 1)
     << ". Against the scissor rectangle's fraction instead (what lavapipe actually shades), scissor on: a = "
     << bench::fixed(a_rect, 2) << ", b = " << bench::fixed(b_rect, 1)
     << ". The rectangle is the bounding sphere's, so it overshoots the object (most for a round object seen whole).\n";
  return md.str();
}

}  // namespace

int main(int argc, char** argv) try {
  const bench::Options opt = bench::parse_options(
      argc, argv,
      "stylc_bench_ladder [--size WxH] [--repeats N] [--warmup N] [--mesh M] [--out DIR]\n"
      "Writes DIR/ladder.md (the pay-for-what-you-use ladder) and DIR/coverage.md (time against covered area).");
  fs::create_directories(opt.out);
  load_line();
  const bench::Scene scene(opt.mesh);
  bench::write_text_file((fs::path(opt.out) / "ladder.md").string(), ladder(scene, opt));
  std::printf("wrote %s/ladder.md\n", opt.out.c_str());
  bench::write_text_file((fs::path(opt.out) / "coverage.md").string(), coverage(opt, "styles/edge-light.yaml"));
  std::printf("wrote %s/coverage.md\n", opt.out.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "stylc_bench_ladder: %s\n", e.what());
  return 1;
}

// bench/fit: stylfit against ground truth (docs/fit.md, cases A-F of issue #17, G and H of #30).
//
// Ground truth comes from the example styles and from generated noise-free styles, rendered by
// the runtime (StyleRenderer, as stylrun -o draws them) on four meshes; stylfit fits from one and
// from three samples; the fitted style is rendered again and compared with the clean render under
// held-out views and held-out lights. Writes the Markdown fragment to --out and the worked
// example's pictures to --images.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "bench/machine.h"
#include "bench/scene.h"
#include "bench/markdown.h"
#include "matcap.h"
#include "stylfit/fit.h"
#include "stylrun/image_io.h"

namespace fs = std::filesystem;
using stylrun::FloatImage;

namespace {

constexpr uint32_t kSize = 192;

struct View {
  float az, el;
};
// Training views (the first is the one-sample case), held-out views, and held-out lights (seen
// from the first training view). The ground truth's key light is at azimuth 35, elevation 40.
const View kTrain[] = {{30, 20}, {-50, 10}, {140, 25}};
const View kHeldViews[] = {{85, 40}, {-110, 0}};
const View kHeldLights[] = {{-60, 30}, {100, 10}};

glm::vec3 direction(View v) {
  const float az = glm::radians(v.az), el = glm::radians(v.el);
  return {std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
}

stylrun::ViewSettings settings(View camera, const View* light = nullptr) {
  stylrun::ViewSettings s;
  s.orbit.azimuth_deg = camera.az;
  s.orbit.elevation_deg = camera.el;
  if (light) s.light_overrides["key"] = direction(*light);
  return s;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex(std::mt19937& rng) {
  std::uniform_int_distribution<int> d(20, 240);
  char buf[10];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", d(rng), d(rng), d(rng));
  return buf;
}

struct Truth {
  std::string name;
  std::string text;
  std::vector<std::string> behaviors;  // what stylfit should find, layer by layer
};

// A generated one-layer style: a behavior, three or four stops of random colours.
Truth one_layer(int seed) {
  std::mt19937 rng(1000 + seed);
  const char* behaviors[] = {"silhouette", "diffuse(key)", "specular(key)", "diffuse(key)"};
  const char* interpolation[] = {"linear", "smooth", "linear", "constant"};
  const std::string behavior = behaviors[seed % 4];
  std::ostringstream t;
  t << "stylc: 1\nlights:\n  key: { azimuth: 35, elevation: 40 }\nmaps:\n  m:\n    stops: [";
  std::vector<double> p = {0};
  std::uniform_real_distribution<double> u(0.2, 0.9);
  const int stops = 3 + seed % 2;
  for (int k = 1; k < stops; ++k) p.push_back(u(rng));
  std::sort(p.begin(), p.end());
  for (int k = 0; k < stops; ++k) t << (k ? ", " : "") << "[" << p[k] << ", \"" << hex(rng) << "\"]";
  t << "]\n    interpolation: " << interpolation[seed % 4] << "\nlayers:\n  - behavior: " << behavior << "\n    color_map: m\n";
  return {std::string("generated ") + behavior + " " + interpolation[seed % 4], t.str(), {behavior}};
}

// A generated two-layer style: a smooth diffuse ramp and a rim of silhouette over it.
Truth two_layer(int seed) {
  std::mt19937 rng(2000 + seed);
  std::ostringstream t;
  const std::string rim = hex(rng);
  t << "stylc: 1\nlights:\n  key: { azimuth: 35, elevation: 40 }\nmaps:\n"
    << "  ramp: { stops: [[0, \"" << hex(rng) << "\"], [0.5, \"" << hex(rng) << "\"], [1, \"" << hex(rng)
    << "\"]], interpolation: smooth }\n"
    << "  rim: { stops: [[0, \"" << rim << "ff\"], [0.35, \"" << rim << "00\"]] }\n"
    << "layers:\n  - behavior: diffuse(key)\n    color_map: ramp\n  - behavior: silhouette\n    color_map: rim\n";
  return {"generated diffuse ramp + silhouette rim", t.str(), {"diffuse(key)", "silhouette"}};
}

double psnr(const FloatImage& want, const FloatImage& got) {
  double sse = 0;
  size_t n = 0;
  for (size_t p = 0; p < size_t{want.width} * want.height; ++p) {
    if (want.pixels[p * 4 + 3] < 0.5f) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = std::clamp(want.pixels[p * 4 + c], 0.0f, 1.0f) - std::clamp(got.pixels[p * 4 + c], 0.0f, 1.0f);
      sse += d * d;
      ++n;
    }
  }
  return n ? -10 * std::log10(std::max(sse / n, 1e-10)) : 0;
}

// Gaussian blur (sigma 1 pixel) over the covered pixels only, then Gaussian noise.
FloatImage blur_and_noise(const FloatImage& img, double sigma_noise, unsigned seed) {
  FloatImage out = img;
  const int r = 3;
  double k[2 * r + 1];
  for (int i = -r; i <= r; ++i) k[i + r] = std::exp(-0.5 * i * i);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, sigma_noise);
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      if (img.at(x, y, 3) < 0.5f) continue;
      double s[3] = {0, 0, 0}, w = 0;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = int(x) + dx, yy = int(y) + dy;
          if (xx < 0 || yy < 0 || xx >= int(img.width) || yy >= int(img.height) || img.at(xx, yy, 3) < 0.5f) continue;
          const double ww = k[dx + r] * k[dy + r];
          for (int c = 0; c < 3; ++c) s[c] += ww * img.at(xx, yy, c);
          w += ww;
        }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = static_cast<float>(std::clamp(s[c] / w + g(rng), 0.0, 1.0));
    }
  return out;
}

// Brush strokes (discs of radius 3 along random walks) until `fraction` of the object is painted;
// the rest gets alpha 0.
FloatImage strokes(const FloatImage& img, double fraction, unsigned seed) {
  std::vector<uint32_t> covered;
  for (uint32_t p = 0; p < img.width * img.height; ++p)
    if (img.pixels[p * 4 + 3] > 0.5f) covered.push_back(p);
  FloatImage out = img;
  for (uint32_t p = 0; p < img.width * img.height; ++p) out.pixels[p * 4 + 3] = 0;
  std::mt19937 rng(seed);
  size_t painted = 0;
  const size_t want = static_cast<size_t>(fraction * covered.size());
  while (painted < want) {
    const uint32_t start = covered[rng() % covered.size()];
    double x = start % img.width, y = start / img.width, a = std::uniform_real_distribution<double>(0, 6.283)(rng);
    for (int step = 0; step < 12 && painted < want; ++step) {
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
          const int xx = int(x) + dx, yy = int(y) + dy;
          if (dx * dx + dy * dy > 9 || xx < 0 || yy < 0 || xx >= int(img.width) || yy >= int(img.height)) continue;
          if (img.at(xx, yy, 3) < 0.5f || out.at(xx, yy, 3) > 0.5f) continue;
          out.at(xx, yy, 3) = 1;
          ++painted;
        }
      a += std::normal_distribution<double>(0, 0.3)(rng);
      x += 2.5 * std::cos(a), y += 2.5 * std::sin(a);
    }
  }
  return out;
}

// A cast shadow: pixels whose surface point sees the key light through a sphere floating between
// the object and the light are painted in the toon style's shadow tone (#4a3658).
FloatImage cast_shadow(const FloatImage& img, const stylfit::SampleView& view, const stylrun::GBufferImages& g,
                       const stylrun::BoundingSphere& bounds, const glm::vec3& light, size_t* shadowed) {
  FloatImage out = img;
  const glm::vec3 side = glm::normalize(glm::cross(light, glm::vec3(0, 1, 0)));
  const glm::vec3 centre = bounds.center + 1.5f * bounds.radius * light + 0.25f * bounds.radius * side;
  const float radius = 0.4f * bounds.radius;
  const glm::mat4 to_world = glm::inverse(view.view);
  *shadowed = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (!g.covered(x, y)) continue;
      const float d = g.depth[g.pixel(x, y)];
      const float nx = (x + 0.5f) / g.width * 2 - 1, ny = 1 - (y + 0.5f) / g.height * 2;
      const glm::vec3 p = glm::vec3(to_world * glm::vec4(nx * view.view_uniform.x * d, ny * view.view_uniform.y * d, -d, 1));
      // Ray p + s light, s > 0, against the sphere.
      const glm::vec3 oc = p - centre;
      const float b = glm::dot(oc, light), c = glm::dot(oc, oc) - radius * radius;
      if (b * b - c < 0 || -b < 0) continue;
      out.at(x, y, 0) = 0x4a / 255.0f, out.at(x, y, 1) = 0x36 / 255.0f, out.at(x, y, 2) = 0x58 / 255.0f;
      ++*shadowed;
    }
  return out;
}

struct Bench {
  const stylfit::Scene& scene;
  std::string mesh_label;
  double fit_seconds = 0;
  int fits = 0;

  FloatImage render(const stylc::CompileResult& c, const stylrun::ViewSettings& s, stylrun::FrameUniforms* u = nullptr) {
    return scene.render(c, s, kSize, kSize, u);
  }
  // Clean paintings of the truth from the first `count` training views.
  std::vector<stylfit::Sample> samples(const stylc::CompileResult& truth, int count) {
    std::vector<stylfit::Sample> out;
    for (int i = 0; i < count; ++i) {
      stylrun::FrameUniforms u;
      stylfit::Sample s;
      // 8 bits a channel, as the PNG that stylrun -o writes holds it.
      s.painting = render(truth, settings(kTrain[i]), &u);
      s.painting.pixels = bench::quantize_unorm8(s.painting.pixels);
      s.view = stylfit::view_from_frame(u);
      s.view.file = "view" + std::to_string(i + 1) + ".json";
      s.painting_file = "painting" + std::to_string(i + 1) + ".png";
      out.push_back(std::move(s));
    }
    return out;
  }
  std::string truth_text;  // for STYLFIT_BENCH_DUMP
  stylfit::FitResult fit(const std::vector<stylfit::Sample>& samples, stylc::CompileResult* compiled) {
    const auto t0 = std::chrono::steady_clock::now();
    stylfit::FitResult r = stylfit::fit_style(scene, samples);
    fit_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++fits;
    const std::string text = stylfit::style_text(r, samples, "fitted");
    *compiled = stylfit::compile_text(text, "fitted.yaml");
    // STYLFIT_BENCH_DUMP=DIR keeps every fitted style and report, for looking into a figure.
    if (const char* dump = std::getenv("STYLFIT_BENCH_DUMP")) {
      const std::string stem = (fs::path(dump) / (mesh_label + "-" + std::to_string(fits))).string();
      bench::write_text_file(stem + ".yaml", text);
      bench::write_text_file(stem + ".truth.yaml", truth_text);
      bench::write_text_file(stem + ".md", stylfit::report_text(r, samples, mesh_label, stem + ".yaml"));
    }
    return r;
  }
  // The worst PSNR over the held-out views, and over the held-out lights.
  std::pair<double, double> held_out(const stylc::CompileResult& truth, const stylc::CompileResult& fitted) {
    double views = 1e9, lights = 1e9;
    for (View v : kHeldViews) views = std::min(views, psnr(render(truth, settings(v)), render(fitted, settings(v))));
    for (const View& l : kHeldLights)
      lights = std::min(lights, psnr(render(truth, settings(kTrain[0], &l)), render(fitted, settings(kTrain[0], &l))));
    return {views, lights};
  }
};

std::string behaviors(const stylfit::FitResult& r) {
  std::string s;
  for (size_t j = 0; j < r.selection.layers.size(); ++j)
    s += (j ? " + " : "") + std::string("`") + r.behavior(j) + "`" +
         (j ? std::string(" (") + stylfit::blend_name(r.selection.layers[j].blend) + ")" : "");
  return s;
}

bool same_behaviors(const stylfit::FitResult& r, const std::vector<std::string>& want) {
  if (r.selection.layers.size() != want.size()) return false;
  for (size_t j = 0; j < want.size(); ++j)
    if (r.behavior(j) != want[j]) return false;
  return true;
}

std::string db(double v) { return bench::fixed(v, 1); }

// What the report says when the paint shows too little of a layer's behavior (report.cpp: a
// painted range inside 0.1..0.9): the fit is under-determined there, and says so.
std::string under_determined(const stylfit::FitResult& r) {
  for (size_t j = 0; j < r.painted_range.size(); ++j)
    if (r.painted_range[j].first > 0.1 || r.painted_range[j].second < 0.9)
      return "under-determined: painted " + bench::fixed(r.painted_range[j].first, 2) + ".." +
             bench::fixed(r.painted_range[j].second, 2) + " of `" + r.behavior(j) + "`";
  return "";
}

// One sample's verdict: met, or reported as under-determined rather than extrapolated silently.
std::string one_sample_verdict(bool ok, const stylfit::FitResult& r, bool& accepted) {
  const std::string u = under_determined(r);
  accepted = ok || !u.empty();
  return ok ? "met" : !u.empty() ? u : "**not met**";
}

FloatImage side_by_side(const std::vector<FloatImage>& images) {
  FloatImage out(kSize * images.size(), kSize, 4, 1.0f);
  for (size_t i = 0; i < images.size(); ++i)
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const float a = images[i].at(x, y, 3);
        for (int c = 0; c < 3; ++c) out.at(i * kSize + x, y, c) = images[i].at(x, y, c) * a + (1 - a);  // over white
        out.at(i * kSize + x, y, 3) = 1;
      }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path, images_dir, only, mesh_dir = STYLRUN_TEST_MESH_DIR;
  const char* usage = "usage: stylc_bench_fit --out FILE.md [--images DIR] [--meshes DIR] [--only MESH] [--cases ADGH]\n";
  CLI::App app("", "stylc_bench_fit");
  app.set_help_flag();
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  bool help = false;
  app.add_flag("-h,--help", help);
  app.add_option("--out", out_path);
  app.add_option("--images", images_dir);
  app.add_option("--meshes", mesh_dir);
  app.add_option("--only", only);
  std::string cases = "ABCDEFGH";
  app.add_option("--cases", cases);  // letters: A (with B, C, E and F, fitted from the same paintings), D, G, H
  try {
    app.parse(argc, argv);
    if (!help && out_path.empty()) throw CLI::RequiredError("--out");
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n" << usage;
    return 2;
  }
  if (help) {
    std::cout << usage;
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  const char* meshes[] = {"spot", "stanford-bunny", "suzanne", "teapot"};
  const Truth toon{"styles/toon.yaml", read(fs::path(STYLC_SOURCE_DIR) / "styles/toon.yaml"), {"diffuse(key)"}};
  std::vector<std::vector<std::string>> rows_a, rows_b, rows_c, rows_d, rows_e, rows_f, rows_g, rows_h;
  int met[7] = {0}, total[7] = {0}, false_flags = 0, clean_fits = 0;
  std::string machine, example;
  for (int m = 0; m < 4; ++m) {
    if (!only.empty() && only != meshes[m]) continue;
    const std::string mesh = (fs::path(mesh_dir) / (std::string(meshes[m]) + ".obj")).string();
    stylfit::Scene scene(mesh);
    if (machine.empty()) machine = bench::machine_line(bench::describe_machine(scene.context()));
    Bench b{scene, meshes[m]};
    std::cerr << "bench/fit: " << meshes[m] << "\n";
    const Truth truths[] = {toon, one_layer(m)};
    for (const Truth& truth : truths) {
      if (cases.find('A') == std::string::npos) break;
      const stylc::CompileResult gt = stylfit::compile_text(truth.text, "truth.yaml");
      b.truth_text = truth.text;
      for (int count : {1, 3}) {
        const auto samples = b.samples(gt, count);
        // A: clean, full paintings.
        stylc::CompileResult fitted;
        const stylfit::FitResult r = b.fit(samples, &fitted);
        const auto [views, lights] = b.held_out(gt, fitted);
        const bool right = same_behaviors(r, truth.behaviors);
        const bool ok = right && std::min(views, lights) >= 40;
        bool accepted = ok;
        const std::string verdict = count == 1 ? one_sample_verdict(ok, r, accepted) : ok ? "met" : "**not met**";
        met[0] += accepted, ++total[0];
        ++clean_fits;
        false_flags += !r.flags.empty();
        rows_a.push_back({meshes[m], truth.name, std::to_string(count), behaviors(r) + (r.flags.empty() ? "" : " (flagged)"), db(views),
                          db(lights), verdict});
        // E: the MatCap from the same samples, on the held-out lights.
        if (&truth == &truths[0]) {
          std::vector<benchfit::MatcapPixel> px;
          for (int i = 0; i < count; ++i) {
            const auto g = scene.gbuffer(samples[i].view, kSize, kSize);
            for (int y = 0; y < g.height; ++y)
              for (int x = 0; x < g.width; ++x) {
                if (!g.covered(x, y)) continue;
                const size_t p = g.pixel(x, y);
                const uint8_t fold = count > 1 ? i : (x / 16 % 2) + 2 * (y / 16 % 2);
                px.push_back({g.normal[p * 4], g.normal[p * 4 + 1],
                              {samples[i].painting.pixels[p * 4], samples[i].painting.pixels[p * 4 + 1], samples[i].painting.pixels[p * 4 + 2]},
                              fold});
              }
          }
          const benchfit::Matcap cap = benchfit::fit_matcap(px, count > 1 ? count : 4);
          double cap_psnr = 1e9;
          for (const View& l : kHeldLights) {
            stylrun::FrameUniforms u;
            const FloatImage want = b.render(gt, settings(kTrain[0], &l), &u);
            const auto g = scene.gbuffer(stylfit::view_from_frame(u), kSize, kSize);
            FloatImage got(kSize, kSize, 4, 0.0f);
            for (int y = 0; y < g.height; ++y)
              for (int x = 0; x < g.width; ++x) {
                if (!g.covered(x, y)) continue;
                const size_t p = g.pixel(x, y);
                const auto c = cap.at(g.normal[p * 4], g.normal[p * 4 + 1]);
                for (int k = 0; k < 3; ++k) got.pixels[p * 4 + k] = static_cast<float>(c[k]);
                got.pixels[p * 4 + 3] = 1;
              }
            cap_psnr = std::min(cap_psnr, psnr(want, got));
          }
          const bool e_ok = lights - cap_psnr >= 3;
          met[4] += e_ok, ++total[4];
          rows_e.push_back({meshes[m], std::to_string(count), db(lights), db(cap_psnr), db(lights - cap_psnr), e_ok ? "met" : "**not met**"});

        }
        // B and C (toon, and every truth from three samples): the samples' paintings changed, the
        // fit against the clean render; one sample is met or reported as under-determined.
        if (&truth == &truths[0] || count == 3) {
          auto perturbed = [&](auto perturb, int which, std::vector<std::vector<std::string>>& rows) {
            std::vector<stylfit::Sample> changed = samples;
            for (size_t i = 0; i < changed.size(); ++i) changed[i].painting = perturb(samples[i].painting, i);
            stylc::CompileResult fitted;
            const stylfit::FitResult r = b.fit(changed, &fitted);
            const auto h = b.held_out(gt, fitted);
            const bool ok = std::min(h.first, h.second) >= 32;
            bool accepted = ok;
            const std::string verdict = count == 1 ? one_sample_verdict(ok, r, accepted) : ok ? "met" : "**not met**";
            met[which] += accepted, ++total[which];
            rows.push_back({meshes[m], truth.name, std::to_string(count), behaviors(r), db(h.first), db(h.second), verdict});
          };
          // B: noise sigma 0.03 and a 1-pixel blur.
          perturbed([](const stylrun::FloatImage& p, size_t i) { return blur_and_noise(p, 0.03, 7 + i); }, 1, rows_b);
          // C: strokes over 5 % of the object.
          perturbed([](const stylrun::FloatImage& p, size_t i) { return strokes(p, 0.05, 11 + i); }, 2, rows_c);
        }
        if (&truth == &truths[0]) {
          // F: a cast shadow painted into the samples.
          std::vector<stylfit::Sample> shadowed = samples;
          size_t shadow_pixels = 0;
          for (size_t i = 0; i < shadowed.size(); ++i) {
            const auto g = scene.gbuffer(samples[i].view, kSize, kSize);
            size_t n = 0;
            shadowed[i].painting = cast_shadow(samples[i].painting, samples[i].view, g, scene.bounds(), direction({35, 40}), &n);
            shadow_pixels += n;
          }
          stylc::CompileResult ff;
          const stylfit::FitResult rf = b.fit(shadowed, &ff);
          const bool f_ok = !rf.flags.empty();
          met[5] += f_ok, ++total[5];
          size_t flagged = 0;
          for (const auto& f : rf.flags) flagged += f.pixels;
          rows_f.push_back({meshes[m], std::to_string(count), std::to_string(shadow_pixels), f_ok ? "yes" : "no",
                            std::to_string(rf.flags.size()) + " (" + std::to_string(flagged) + " px)", f_ok ? "met" : "**not met**"});
        }
      }
    }
    // D: two layers.
    const Truth two = two_layer(m);
    const stylc::CompileResult gt = stylfit::compile_text(two.text, "truth.yaml");
    b.truth_text = two.text;
    for (int count : {1, 2, 3}) {
      if (cases.find('D') == std::string::npos) break;
      const auto samples = b.samples(gt, count);
      stylc::CompileResult fitted;
      const stylfit::FitResult r = b.fit(samples, &fitted);
      const auto [views, lights] = b.held_out(gt, fitted);
      const bool ok = std::min(views, lights) >= 30;
      bool accepted = ok;
      const std::string verdict = count == 1 ? one_sample_verdict(ok, r, accepted) : ok ? "met" : "**not met**";
      met[3] += accepted, ++total[3];
      ++clean_fits;
      false_flags += !r.flags.empty();
      rows_d.push_back({meshes[m], two.name, std::to_string(count), behaviors(r) + (r.flags.empty() ? "" : " (flagged)"), db(views),
                        db(lights), verdict});
    }
    // H: the mesh's own cast shadows (styles/toon-shadow.yaml) from two views, fitted with
    // shadow(key), not flagged, and held out under other views and lights (the shadows move).
    if (cases.find('H') != std::string::npos) {
      const std::string text = read(fs::path(STYLC_SOURCE_DIR) / "styles/toon-shadow.yaml");
      const stylc::CompileResult gt = stylfit::compile_text(text, "toon-shadow.yaml");
      b.truth_text = text;
      const auto samples = b.samples(gt, 2);
      stylc::CompileResult fitted;
      const stylfit::FitResult r = b.fit(samples, &fitted);
      const auto [views, lights] = b.held_out(gt, fitted);
      bool shadow = false;
      for (size_t j = 0; j < r.selection.layers.size(); ++j) shadow = shadow || r.behavior(j).find("shadow(key)") != std::string::npos;
      // The pixels the shadows darken in the two paintings: toon.yaml's render differs there.
      const stylc::CompileResult plain = stylfit::compile_text(toon.text, "toon.yaml");
      size_t shadowed = 0;
      for (int i = 0; i < 2; ++i) {
        const FloatImage a = b.render(plain, settings(kTrain[i])), c = b.render(gt, settings(kTrain[i]));
        for (size_t p = 0; p < size_t{a.width} * a.height; ++p)
          shadowed += a.pixels[p * 4 + 3] > 0.5f && std::abs(a.pixels[p * 4] - c.pixels[p * 4]) > 0.05f;
      }
      const bool ok = shadow && r.flags.empty() && std::min(views, lights) >= 30;
      met[6] += ok, ++total[6];
      rows_h.push_back({meshes[m], std::to_string(shadowed), behaviors(r) + (r.flags.empty() ? "" : " (flagged)"), db(views), db(lights),
                        ok ? "met" : "**not met**"});
    }
    // G: every example style without noise or LIC (the fitter infers neither), on two meshes
    // from two views, refitted and compared from the held-out views.
    if (cases.find('G') != std::string::npos && (std::string(meshes[m]) == "spot" || std::string(meshes[m]) == "teapot")) {
      std::vector<fs::path> styles;
      for (const auto& e : fs::directory_iterator(fs::path(STYLC_SOURCE_DIR) / "styles"))
        if (e.path().extension() == ".yaml") styles.push_back(e.path());
      std::sort(styles.begin(), styles.end());
      for (const fs::path& style : styles) {
        const std::string text = read(style);
        if (text.find("noise") != std::string::npos || text.find("lic:") != std::string::npos) continue;
        const std::string name = "styles/" + style.filename().string();
        b.truth_text = text;
        try {
          const stylc::CompileResult gt = stylfit::compile_text(text, style.filename().string());
          const auto samples = b.samples(gt, 2);
          stylc::CompileResult fitted;
          const stylfit::FitResult r = b.fit(samples, &fitted);
          double views = 1e9;
          for (View v : kHeldViews) views = std::min(views, psnr(b.render(gt, settings(v)), b.render(fitted, settings(v))));
          rows_g.push_back({meshes[m], name, std::to_string(gt.style.layers.size()), behaviors(r) + (r.flags.empty() ? "" : " (flagged)"),
                            db(views)});
        } catch (const std::exception& e) {
          rows_g.push_back({meshes[m], name, "", std::string("error: ") + e.what(), ""});
        }
      }
    }
    // The worked example of docs/fit.md: styles/cel.yaml (three layers) on the teapot from two
    // views, as its commands do it with stylrun and stylfit.
    if (!images_dir.empty() && std::string(meshes[m]) == "teapot") {
      const stylc::CompileResult cel = stylfit::compile_text(read(fs::path(STYLC_SOURCE_DIR) / "styles/cel.yaml"), "cel.yaml");
      const auto samples = b.samples(cel, 2);
      stylc::CompileResult fitted;
      const stylfit::FitResult r = b.fit(samples, &fitted);
      const auto [views, lights] = b.held_out(cel, fitted);
      std::cerr << "  worked example: " << behaviors(r) << ", held-out " << db(views) << " / " << db(lights) << " dB\n";
      fs::create_directories(images_dir);
      stylrun::write_png(fs::path(images_dir) / "fit-painting.png", side_by_side({samples[0].painting, samples[1].painting}));
      stylrun::write_png(fs::path(images_dir) / "fit-fitted.png",
                         side_by_side({b.render(fitted, settings(kTrain[0])), b.render(fitted, settings(kTrain[1]))}));
      stylrun::write_png(fs::path(images_dir) / "fit-heldout.png",
                         side_by_side({b.render(cel, settings(kHeldViews[0])), b.render(fitted, settings(kHeldViews[0])),
                                       b.render(cel, settings(kTrain[0], &kHeldLights[0])), b.render(fitted, settings(kTrain[0], &kHeldLights[0]))}));
      // The fitted style and report beside the table (not among the pictures), for docs/fit.md.
      const fs::path dir = fs::path(out_path).parent_path();
      bench::write_text_file((dir / "fit-example.yaml").string(), stylfit::style_text(r, samples, "cel-fit"));
      bench::write_text_file((dir / "fit-example.md").string(), stylfit::report_text(r, samples, meshes[m], "cel-fit.yaml"));
      example = "The worked example (styles/cel.yaml on the teapot, two samples): " + behaviors(r) + "; held-out views " + db(views) +
                " dB, held-out lights " + db(lights) + " dB.\n\n";
    }
    std::cerr << "  " << b.fits << " fits, " << bench::fixed(b.fit_seconds / b.fits, 2) << " s each\n";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream md;
  auto verdict = [&](int k) { return std::to_string(met[k]) + " of " + std::to_string(total[k]) + (met[k] == total[k] ? ": **met**" : ": **not met**"); };
  md << "Measured by `make bench-fit` (`stylc_bench_fit`, " << bench::fixed(seconds, 0) << " s) on " << machine << ". Images "
     << kSize << "x" << kSize << "; training views (azimuth, elevation) (30, 20), (-50, 10), (140, 25) with the key light at (35, 40); "
     << "held-out views (85, 40), (-110, 0); held-out lights (-60, 30), (100, 10) seen from the first view. PSNR over the object's pixels, "
     << "RGB, against the clean render of the ground truth; each figure is the worst of the two held-out views or lights.\n\n";
  md << example;
  md << "| case | goal | result |\n|---|---|---|\n";
  md << "| A | noise-free, one layer: the right behavior, held-out PSNR >= 40 dB (one sample: or reported under-determined) | " << verdict(0) << " |\n";
  md << "| B | noise sigma 0.03 and a 1-pixel blur: >= 32 dB (one sample: or reported under-determined) | " << verdict(1) << " |\n";
  md << "| C | strokes over 5 % of the object: >= 32 dB (one sample: or reported under-determined) | " << verdict(2) << " |\n";
  md << "| D | two-layer ground truth: >= 30 dB (one sample: or reported under-determined) | " << verdict(3) << " |\n";
  md << "| E | >= 3 dB better than a MatCap on held-out lights | " << verdict(4) << " |\n";
  md << "| F | a cast shadow of a separate occluder flagged by the report | " << verdict(5) << "; false flags on the " << clean_fits
     << " clean fits of A and D: " << false_flags << " (marked in their tables) |\n";
  md << "| H | the mesh's own cast shadows (styles/toon-shadow.yaml, two samples): `shadow(key)` in the layers, nothing flagged, >= 30 dB | "
     << verdict(6) << " |\n\n";
  const std::vector<std::string> head = {"mesh", "ground truth", "samples", "layers found", "held-out views dB", "held-out lights dB", "goal"};
  md << "**A. Noise-free, one layer** (goal: the ground truth's behavior, >= 40 dB)\n\n" << bench::markdown_table(head, rows_a) << "\n";
  md << "**B. Noise sigma 0.03, 1-pixel blur** (>= 32 dB against the clean render)\n\n" << bench::markdown_table(head, rows_b) << "\n";
  md << "**C. Strokes over 5 % of the object** (>= 32 dB)\n\n" << bench::markdown_table(head, rows_c) << "\n";
  md << "**D. Two-layer ground truth** (>= 30 dB)\n\n" << bench::markdown_table(head, rows_d) << "\n";
  md << "**E. Against a MatCap on held-out lights** (toon; the MatCap: a 24x24 bilinear lit sphere by view-space normal, "
        "second-difference penalty by cross-validation, the same folds)\n\n"
     << bench::markdown_table({"mesh", "samples", "stylfit dB", "MatCap dB", "gain dB", "goal"}, rows_e) << "\n";
  md << "**F. A cast shadow** (toon, a sphere between the object and the key light, not part of the mesh, so that "
        "shadow(key) does not draw its shadow; shadowed pixels painted in the shadow tone)\n\n"
     << bench::markdown_table({"mesh", "samples", "shadowed pixels", "flagged", "regions", "goal"}, rows_f);
  if (!rows_h.empty())
    md << "\n**H. The mesh's own cast shadows** (styles/toon-shadow.yaml from the first two training views; shadowed pixels: "
          "where toon.yaml's render of those views differs)\n\n"
       << bench::markdown_table({"mesh", "shadowed pixels", "layers found", "held-out views dB", "held-out lights dB", "goal"}, rows_h);
  if (!rows_g.empty())
    md << "\n**G. The example styles** (every one of `styles/` without noise or LIC, painted from the first two training views, "
          "refitted; the worst of the two held-out views)\n\n"
       << bench::markdown_table({"mesh", "style", "its layers", "layers found", "held-out views dB"}, rows_g);
  bench::write_text_file(out_path, md.str());
  std::cout << md.str();
  return 0;
}

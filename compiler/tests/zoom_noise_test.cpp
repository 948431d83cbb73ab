// space: screen (docs/noise.md, "Zoom-coherent noise"): the noise keeps its apparent size on screen
// over a 4x zoom (the peak of its spectrum), where object space shrinks with the distance; it is
// continuous in the zoom, keeps its variance, and moves with the surface under a small rotation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "emit/template_library.h"
#include "stylc/compiler.h"
#include "stylc/noise.h"
#include "stylc/spirv.h"
#include "test_util.h"

namespace stylc {
namespace {

constexpr int kSize = 256;
const float kTanHalfFov = std::tan(15.0f * std::numbers::pi_v<float> / 180.0f);  // stylrun's 30 degrees

// An oblique slice through the lattice, so every level cuts its cells alike: a plane z = 0 would
// sit on every level's lattice plane.
std::array<float, 3> oblique(float a, float b) { return {0.8f * a + 0.36f * b, -0.6f * a + 0.48f * b, 0.8f * b + 0.1f}; }

// A plane facing the camera at `distance`, filling the view; noise in object units (radius 1).
std::vector<float> facing_plane(const NoiseParams& p, bool screen, float distance) {
  std::vector<float> image(kSize * kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float nx = (x + 0.5f) / kSize * 2 - 1, ny = 1 - (y + 0.5f) / kSize * 2;
      const auto q = oblique(nx * kTanHalfFov * distance, ny * kTanHalfFov * distance);
      const float h = noise_detail::zoom_view_height(distance, kTanHalfFov, 0, 1);
      image[y * kSize + x] = static_cast<float>(screen ? evaluate_zoom_noise(p, q[0], q[1], q[2], h)
                                                       : evaluate_noise(p, q[0], q[1], q[2]));
    }
  return image;
}

// The energy of a Hann-windowed image per eighth of an octave of radial frequency, from 2 cycles per
// image to Nyquist, added into `bins`.
constexpr int kBinsPerOctave = 8, kBins = 6 * kBinsPerOctave;
void add_radial_energy(const std::vector<float>& image, std::vector<double>& bins) {
  double mean = 0;
  for (float v : image) mean += v;
  mean /= image.size();
  std::vector<std::complex<float>> a(image.size()), row(kSize), out(kSize);
  auto hann = [](int i) { return 0.5f - 0.5f * std::cos(2 * std::numbers::pi_v<float> * (i + 0.5f) / kSize); };
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) a[y * kSize + x] = static_cast<float>(image[y * kSize + x] - mean) * hann(x) * hann(y);
  Eigen::FFT<float> fft;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < kSize; ++i) {
      auto at = [&](int k) -> std::complex<float>& { return pass == 0 ? a[i * kSize + k] : a[k * kSize + i]; };
      for (int k = 0; k < kSize; ++k) row[k] = at(k);
      fft.fwd(out, row);
      for (int k = 0; k < kSize; ++k) at(k) = out[k];
    }
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int fx = x < kSize / 2 ? x : x - kSize, fy = y < kSize / 2 ? y : y - kSize;
      const double r = std::sqrt(double(fx * fx + fy * fy));
      if (r < 2 || r >= kSize / 2) continue;
      const int b = static_cast<int>(std::floor(std::log2(r / 2) * kBinsPerOctave));
      if (b < kBins) bins[b] += std::norm(a[y * kSize + x]);
    }
}

// The peak of the radially averaged power spectrum, taken as energy per octave (the density's own
// maximum sits at the lowest frequencies for any 2D slice of a solid noise): the vertex of a
// quadratic fitted to log energy over the bins above half the (3-bin smoothed) maximum. Cycles
// per image height.
double spectrum_peak(const std::vector<double>& e) {
  std::vector<double> sm(kBins);
  for (int b = 0; b < kBins; ++b) {
    double s = 0, w = 0;
    for (int k = -2; k <= 2; ++k)
      if (b + k >= 0 && b + k < kBins) s += (3 - std::abs(k)) * e[b + k], w += 3 - std::abs(k);
    sm[b] = s / w;
  }
  int best = 0;
  for (int b = 1; b < kBins; ++b)
    if (sm[b] > sm[best]) best = b;
  int lo = best, hi = best;
  while (lo > 0 && sm[lo - 1] > 0.5 * sm[best]) --lo;
  while (hi < kBins - 1 && sm[hi + 1] > 0.5 * sm[best]) ++hi;
  Eigen::MatrixXd m(hi - lo + 1, 3);
  Eigen::VectorXd v(hi - lo + 1);
  for (int b = lo; b <= hi; ++b) m.row(b - lo) << 1, b - best, (b - best) * (b - best), v(b - lo) = std::log(e[b]);
  const Eigen::Vector3d c = m.colPivHouseholderQr().solve(v);
  const double vertex = c(2) < 0 ? best - c(1) / (2 * c(2)) : best;
  return 2 * std::exp2((vertex + 0.5) / kBinsPerOctave);
}

double peak_at_zoom(NoiseParams p, bool screen, float zoom) {
  std::vector<double> bins(kBins, 0.0);
  for (int seed : {1, 8, 15, 22}) {  // four images: one alone leaves the peak +-10 % to chance
    p.seed = seed;
    add_radial_energy(facing_plane(p, screen, 3.6f / zoom), bins);
  }
  return spectrum_peak(bins);
}

// Zooms 1, 1.41, 2, 2.83, 4: the half steps matter, 1, 2 and 4 alone are the same phase of the blend.
TEST(ZoomNoise, KeepsItsApparentSizeWithinTenPercentOverAFourTimesZoom) {
  NoiseParams p;
  p.frequency = 64;  // finer features give the estimate more samples: 4 images then pin it to 3 %
  p.octaves = 1;
  double lo = 1e9, hi = 0;
  for (int k = 0; k <= 4; ++k) {
    const double peak = peak_at_zoom(p, true, std::exp2(0.5f * k));
    lo = std::min(lo, peak);
    hi = std::max(hi, peak);
  }
  EXPECT_LT(hi / lo, 1.10) << "peak between " << lo << " and " << hi << " cycles per image";
  // Measured: 30.6 .. 31.4 cycles per image height, half the frequency as for a Perlin octave.
  EXPECT_GT(lo, 26.0);
  EXPECT_LT(hi, 37.0);
  // Object space: the features grow with the zoom, the peak falls by about the zoom.
  NoiseParams o = p;
  o.frequency = 16;
  EXPECT_GT(peak_at_zoom(o, false, 1) / peak_at_zoom(o, false, 4), 2.0);
}

// Through a level's fade-in and out, over two octaves of zoom in 4000 steps: no step jumps.
TEST(ZoomNoise, IsContinuousInTheZoom) {
  NoiseParams p;
  p.frequency = 32;
  for (int octaves : {1, 3}) {
    p.octaves = octaves;
    for (float x : {0.13f, -2.7f, 40.2f}) {
      double prev = evaluate_zoom_noise(p, x, 0.4f, -0.31f, 1.0f), worst = 0;
      for (int i = 1; i <= 4000; ++i) {
        const double d = evaluate_zoom_noise(p, x, 0.4f, -0.31f, std::exp2(-2.0f * i / 4000));
        worst = std::max(worst, std::abs(d - prev));
        prev = d;
      }
      EXPECT_LT(worst, 0.01) << "octaves " << octaves << " at x " << x;
    }
  }
}

// The energy normalization keeps the contrast at every phase of the blend (a plain sum would pulse).
TEST(ZoomNoise, KeepsItsVarianceAtEveryPhaseOfTheBlend) {
  NoiseParams p;
  p.frequency = 4;
  p.gain = 0.5f;
  std::vector<double> stds;
  for (float phase : {0.0f, 0.125f, 0.25f, 0.375f}) {
    double s = 0, s2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const float x = 0.37f * i, y = 0.011f * i - 40, z = std::fmod(0.73f * i, 13.0f);
      const double d = evaluate_zoom_noise(p, x, y, z, std::exp2(-phase));
      s += d, s2 += d * d;
    }
    stds.push_back(std::sqrt(s2 / n - (s / n) * (s / n)));
  }
  for (double v : stds) EXPECT_NEAR(v, stds[0], 0.05 * stds[0]);
  EXPECT_NEAR(stds[0], 0.135, 0.02) << "the contrast of one Perlin octave";
}

// A plane z = 0 turned by `deg` about the line x = 0, z = -1 behind it (parallel to +Y), seen from
// (0, 0, 2.5) down -Z: a small turn slides its points sideways and changes their depth. Its noise
// at each pixel, its local coordinates under a pixel, and the pixel a local point projects to.
struct TurnedPlane {
  float deg;
  static constexpr float kEye = 2.5f;
  float c() const { return std::cos(deg * std::numbers::pi_v<float> / 180); }
  float s() const { return std::sin(deg * std::numbers::pi_v<float> / 180); }
  bool local(float x, float y, float& a, float& b, float& depth) const {
    const float dx = ((x + 0.5f) / kSize * 2 - 1) * kTanHalfFov, dy = (1 - (y + 0.5f) / kSize * 2) * kTanHalfFov;
    // normal n = (s, 0, c) through q = (s, 0, c - 1); the ray kEye + depth (dx, dy, -1).
    const float denom = s() * dx - c();
    depth = (s() * s() + c() * (c() - 1 - kEye)) / denom;
    if (!(depth > 0)) return false;
    const float vx = dx * depth, vy = dy * depth, vz = kEye - depth + 1;  // relative to the pivot
    a = c() * vx - s() * vz;
    b = vy;
    return true;
  }
  std::array<float, 2> project(float a, float b) const {
    const float px = c() * a + s(), pz = -s() * a + c() - 1, depth = kEye - pz;
    return {((px / depth) / kTanHalfFov + 1) * kSize / 2 - 0.5f, (1 - (b / depth) / kTanHalfFov) * kSize / 2 - 0.5f};
  }
  std::vector<float> image(const NoiseParams& p) const {
    std::vector<float> img(kSize * kSize, 0.5f);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        float a, b, depth;
        if (!local(float(x), float(y), a, b, depth)) continue;
        const auto q = oblique(a, b);
        img[y * kSize + x] = static_cast<float>(
            evaluate_zoom_noise(p, q[0], q[1], q[2], noise_detail::zoom_view_height(depth, kTanHalfFov, 0, 1)));
      }
    return img;
  }
};

double correlation(const std::vector<float>& a, int ax, int ay, const std::vector<float>& b, int bx, int by, int half) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (int dy = -half; dy <= half; ++dy)
    for (int dx = -half; dx <= half; ++dx, ++n) {
      const double u = a[(ay + dy) * kSize + ax + dx], v = b[(by + dy) * kSize + bx + dx];
      sa += u, sb += v, saa += u * u, sbb += v * v, sab += u * v;
    }
  const double cov = sab / n - sa / n * sb / n;
  return cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

// The plane turns by 4 degrees: the patch's cross-correlation peak lands where the surface point
// under its centre projects, and the patch keeps its look (the zoom changes by about 1 %).
TEST(ZoomNoise, SticksToTheSurfaceUnderASmallRotation) {
  NoiseParams p;
  p.frequency = 24;
  p.octaves = 2;
  const TurnedPlane a{10}, b{14};
  const std::vector<float> ia = a.image(p), ib = b.image(p);
  for (auto [cx, cy] : {std::array<int, 2>{80, 128}, {176, 90}, {128, 170}}) {
    float la, lb, depth;
    ASSERT_TRUE(a.local(float(cx), float(cy), la, lb, depth));
    const auto to = b.project(la, lb);
    const int half = 12, reach = 24;
    double best = -2;
    int bx = 0, by = 0;
    std::vector<double> c((2 * reach + 1) * (2 * reach + 1));
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const double r = correlation(ia, cx, cy, ib, cx + dx, cy + dy, half);
        c[(dy + reach) * (2 * reach + 1) + dx + reach] = r;
        if (r > best) best = r, bx = dx, by = dy;
      }
    ASSERT_LT(std::abs(bx), reach);
    ASSERT_LT(std::abs(by), reach);
    auto at = [&](int dx, int dy) { return c[(dy + reach) * (2 * reach + 1) + dx + reach]; };
    auto vertex = [](double l, double m, double r) { return 0.5 * (l - r) / (l - 2 * m + r); };
    const double fx = cx + bx + vertex(at(bx - 1, by), best, at(bx + 1, by));
    const double fy = cy + by + vertex(at(bx, by - 1), best, at(bx, by + 1));
    EXPECT_GT(std::abs(to[0] - cx), 5.0) << "the surface moves";
    // Measured: the surface moves 12 to 14 px; the peak is within 0.21 px of it, correlation 0.989 or more.
    EXPECT_NEAR(fx, to[0], 0.4) << "patch at " << cx << "," << cy;
    EXPECT_NEAR(fy, to[1], 0.4) << "patch at " << cx << "," << cy;
    EXPECT_GT(best, 0.9);
  }
}

TEST(ZoomNoise, IsFiniteForHostileInputs) {
  NoiseParams p;
  const float bad[] = {0.0f, -0.0f, 1e-40f, -1.0f, 3.4e38f, INFINITY, -INFINITY, NAN};
  for (float h : bad)
    for (float x : bad) {
      const double d = evaluate_zoom_noise(p, x, 0.5f, 0.25f, h);
      EXPECT_TRUE(d >= 0 && d <= 1) << h << " " << x;
    }
  p.frequency = NAN;
  p.gain = NAN;
  p.octaves = 99;
  EXPECT_TRUE(evaluate_zoom_noise(p, 0.3f, 0.5f, 0.25f, 1.0f) >= 0);
}

// No GPU here: the GLSL is the same algorithm, so it must carry the CPU's constants; it compiles,
// validates and keeps its split `precise` through the optimizer.
TEST(ZoomNoiseGlsl, CompilesAndUsesTheCpuConstants) {
  TemplateLibrary lib;
  const std::string body = lib.functions({"noise_zoom"});
  for (const char* needle : {"uint((j >> 1) + 127) << 23u", "1.41421356", "gain >= 0.0625 ? min(gain, 1.0) : 0.0625",
                             "clamp(log2(f / h), -48.0, 48.0)", "2.0 * s - float(count + 1)", "float(2 * count + 2) - r",
                             "e * e * (3.0 - 2.0 * e)", "exp2((0.5 * r) * log_gain)", "sum / sqrt(energy)",
                             "2.0 * view.y * (view.z > 0.5 ? 1.0 : depth) * inv_radius", "stylc_noise_octave_key(seed, j)"})
    EXPECT_NE(body.find(needle), std::string::npos) << needle;
  EXPECT_EQ(0x1.6a09e6p0f, 1.41421356f) << "the float nearest sqrt(2), as the GLSL literal parses";
  const std::string glsl = "#version 450\n" + body +
                           "layout(location = 0) in vec3 p;\nlayout(location = 1) in float depth;\n"
                           "layout(location = 0) out vec4 o;\n"
                           "void main() { float h = stylc_noise_view_height(depth, vec4(0.27, 0.27, 0.0, 0.0), 0.5);\n"
                           "  o = vec4(stylc_noise_zoom(p, h,"
                           " 90.0, 2, 0.7, 1.0, 11u)); }\n";
  test::expect_spirv_keeps_precise(glsl);
}

// A style without space: screen pays nothing for it; one with it reads the depth and the view.
TEST(ZoomNoiseGlsl, OnlyAScreenSpaceNoiseReadsTheDepthAndTheView) {
  const char* base = "stylc: 1\nlights: { key: { azimuth: 30, elevation: 40 } }\n"
                     "noise: { g: { type: gradient, frequency: 30%s } }\n"
                     "layers:\n  - behavior: diffuse(key)\n    perturb: [ { offset: { noise: g, scale: 0.3 } } ]\n";
  char object[512], screen[512];
  std::snprintf(object, sizeof object, base, "");
  std::snprintf(screen, sizeof screen, base, ", space: screen");
  const CompileResult o = test::compile_text(object, "object.yaml");
  const CompileResult s = test::compile_text(screen, "screen.yaml");
  ASSERT_TRUE(o.ok && s.ok) << o.diagnostics_text << s.diagnostics_text;
  EXPECT_EQ(o.glsl.find("noise_h"), std::string::npos);
  EXPECT_EQ(o.glsl.find("g_depth"), std::string::npos);
  EXPECT_NE(s.glsl.find("float noise_h = stylc_noise_view_height(depth, u.view, u.object.w);"), std::string::npos);
  EXPECT_NE(s.glsl.find("stylc_noise_zoom(noise_p, noise_h, 30.0, 1, 0.5, 1.0, 0u)"), std::string::npos);
  EXPECT_NE(s.manifest.find("\"semantic\": \"view\""), std::string::npos);
  EXPECT_NE(s.manifest.find("\"semantic\": \"object\""), std::string::npos);
  EXPECT_NE(s.ir_text.find("seed 0 space screen"), std::string::npos) << "the IR text keeps the space";
}

}  // namespace
}  // namespace stylc

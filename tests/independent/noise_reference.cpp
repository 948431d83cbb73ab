#include "noise_reference.h"

#include <algorithm>
#include <cmath>

namespace independent {
namespace {

using U4 = std::array<uint32_t, 4>;

U4 pcg4d(U4 v) {
  for (uint32_t& x : v) x = x * 1664525u + 1013904223u;
  const auto mix = [&] {
    v[0] += v[1] * v[3];
    v[1] += v[2] * v[0];
    v[2] += v[0] * v[1];
    v[3] += v[1] * v[2];
  };
  mix();
  for (uint32_t& x : v) x ^= x >> 16u;
  mix();
  return v;
}

// floor(x) mod 2^32 and the fraction: x is a float32 times a float32, exact in double.
void split(double x, uint32_t& cell, double& t) {
  const double f = std::floor(x);
  t = x - f;
  cell = static_cast<uint32_t>(static_cast<int64_t>(f));  // two's complement wrap for negative cells
}

// Perlin 2002: one of 12 edge directions (4 repeated) from four bits, dotted with (x, y, z).
double grad(uint32_t b, double x, double y, double z) {
  const double u = b < 8 ? x : y;
  const double v = b < 4 ? y : (b == 12 || b == 14 ? x : z);
  return ((b & 1) ? -u : u) + ((b & 2) ? -v : v);
}

double fade(double t) { return t * t * t * (t * (6 * t - 15) + 10); }

double perlin(const std::array<double, 3>& p, double frequency, uint32_t key) {
  uint32_t c[3];
  double t[3];
  for (int i = 0; i < 3; ++i) split(p[i] * frequency, c[i], t[i]);
  double corner[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        const uint32_t h = pcg4d({c[0] + i, c[1] + j, c[2] + k, key})[0];
        corner[i][j][k] = grad(h >> 28, t[0] - i, t[1] - j, t[2] - k);
      }
  const double wx = fade(t[0]), wy = fade(t[1]), wz = fade(t[2]);
  const auto lerp = [](double a, double b, double w) { return a + w * (b - a); };
  double yz[2][2];
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 2; ++k) yz[j][k] = lerp(corner[0][j][k], corner[1][j][k], wx);
  return lerp(lerp(yz[0][0], yz[1][0], wy), lerp(yz[0][1], yz[1][1], wy), wz);
}

double worley_f1(const std::array<double, 3>& p, double frequency, double regularity, uint32_t key) {
  const U4 shift = pcg4d({key, 0x632BE5ABu, 0x85EBCA6Bu, 0xC2B2AE35u});
  uint32_t c[3];
  double t[3];
  for (int i = 0; i < 3; ++i) split(p[i] * frequency + (shift[i] >> 20) * 0x1p-12, c[i], t[i]);
  double best = INFINITY;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const U4 h = pcg4d({c[0] + i, c[1] + j, c[2] + k, key});
        const int o[3] = {i, j, k};
        double d2 = 0;
        for (int a = 0; a < 3; ++a) {
          const double u = (h[a] >> 8) * 0x1p-24;
          const double feature = o[a] + 0.5 + (1 - regularity) * (u - 0.5);
          d2 += (feature - t[a]) * (feature - t[a]);
        }
        best = std::min(best, d2);
      }
  return std::sqrt(best);
}

}  // namespace

NoiseDef parse_noise(const YAML::Node& node, int octaves_max) {
  NoiseDef n;
  const auto num = [&](const char* key, double fallback) { return node[key] ? node[key].as<double>() : fallback; };
  n.cellular = node["type"].as<std::string>() == "cellular";
  n.object_space = !node["space"] || node["space"].as<std::string>() != "model";
  n.screen_space = node["space"] && node["space"].as<std::string>() == "screen";
  // float32 on both sides (docs/noise.md): the style's numbers as the floats the shaders hold.
  n.frequency = static_cast<float>(num("frequency", 1));
  n.lacunarity = static_cast<float>(num("lacunarity", 2));
  n.gain = static_cast<float>(num("gain", 0.5));
  n.amplitude = static_cast<float>(num("amplitude", 1));
  n.regularity = static_cast<float>(num("regularity", 0.5));
  n.octaves = std::min(node["octaves"] ? node["octaves"].as<int>() : 1, octaves_max);
  n.seed = node["seed"] ? node["seed"].as<int32_t>() : 0;
  return n;
}

double noise_at(const NoiseDef& n, const std::array<double, 3>& p) {
  double value;
  if (n.cellular) {
    value = std::min(worley_f1(p, n.frequency, n.regularity, static_cast<uint32_t>(n.seed)) / (std::sqrt(3.0) / 2), 1.0);
  } else {
    double sum = 0, weights = 0, a = 1, f = n.frequency;
    for (int k = 0; k < n.octaves; ++k) {
      sum += a * perlin(p, f, static_cast<uint32_t>(n.seed) + static_cast<uint32_t>(k) * 0x9E3779B9u);
      weights += a;
      a *= n.gain;
      f *= n.lacunarity;
    }
    value = 0.5 + 0.5 * sum / weights;
  }
  return std::clamp(0.5 + n.amplitude * (value - 0.5), 0.0, 1.0);
}

double zoom_noise_at(const NoiseDef& n, const std::array<double, 3>& p, double view_height) {
  const int bands = 2 * n.octaves + 2;  // half-octave steps across the band
  const double s = std::log2(n.frequency / view_height);
  const double u = 2 * s - (n.octaves + 1), first = std::floor(u), t = u - first;
  const double gain = std::clamp(n.gain, 1.0 / 16, 1.0);
  const double sqrt2 = static_cast<float>(std::sqrt(2.0));  // the float the text names
  double sum = 0, energy = 0;
  for (int i = 1; i <= bands; ++i) {
    const double r = i - t;
    const double x = std::clamp(std::min(r, bands - r) / 2, 0.0, 1.0);
    const double e = x * x * (3 - 2 * x);
    const int j = static_cast<int>(first) + i;
    const double f = std::ldexp(j % 2 != 0 ? sqrt2 : 1.0, static_cast<int>(std::floor(j / 2.0)));
    const double a = std::sqrt(e) * std::pow(gain, r / 2);
    sum += a * perlin(p, f, static_cast<uint32_t>(n.seed) + static_cast<uint32_t>(j) * 0x9E3779B9u);
    energy += a * a;
  }
  return std::clamp(0.5 + n.amplitude * (0.5 * sum / std::sqrt(energy)), 0.0, 1.0);
}

}  // namespace independent

#pragma once
// Solid noise from its definition in docs/noise.md, in the plainest form: the lattice cell and
// fraction by floor() in double, PCG4D on uint32, the gradient selection and the cellular feature
// points as the text states them, every interpolation and the fBm chain in double. None of the
// compiler's Dekker split, wrap or float32 operation order: the shaders and this agree because
// both follow the definition (to float32 rounding: the noise is continuous), not because one
// copies the other.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace independent {

struct NoiseDef {
  bool cellular = false;
  bool object_space = true;
  bool screen_space = false;  // space: screen (object space, octaves by the zoom)
  double frequency = 1, lacunarity = 2, gain = 0.5, amplitude = 1, regularity = 0.5;
  int octaves = 1;
  int32_t seed = 0;
};

// The noise as written in the style (its keys and defaults from docs/style-format.md), octaves
// capped by quality.noise_octaves_max.
NoiseDef parse_noise(const YAML::Node& node, int octaves_max);

// d in [0, 1] at position p (already in the noise's space).
double noise_at(const NoiseDef& n, const std::array<double, 3>& p);

// space: screen, from docs/noise.md "Zoom-coherent noise": d at object-space p where the view is
// `view_height` object units high at the pixel's depth.
double zoom_noise_at(const NoiseDef& n, const std::array<double, 3>& p, double view_height);

}  // namespace independent

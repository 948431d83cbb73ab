#pragma once
// A style's noise as the float parameters both the shader and the CPU reference use, with
// quality.noise_octaves_max applied, so the two evaluate exactly the same function.
#include "noise/solid_noise.h"
#include "resolve/style.h"

namespace stylc {

inline NoiseParams noise_params(const Noise& n, const Quality& q) {
  NoiseParams p;
  p.type = n.type == Noise::Type::Cellular ? NoiseParams::Type::Cellular : NoiseParams::Type::Gradient;
  p.frequency = static_cast<float>(n.frequency);
  p.octaves = std::min(n.octaves, q.noise_octaves_max);
  p.lacunarity = static_cast<float>(n.lacunarity);
  p.gain = static_cast<float>(n.gain);
  p.amplitude = static_cast<float>(n.amplitude);
  p.regularity = static_cast<float>(n.regularity);
  p.seed = n.seed;
  return p;
}

}  // namespace stylc

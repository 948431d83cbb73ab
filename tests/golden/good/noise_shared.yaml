# One noise perturbing two layers is evaluated once; octaves are capped by quality.
stylc: 1
lights: { key: { azimuth: 30, elevation: 30 } }
quality: { noise_octaves_max: 2 }
noise:
  grain: { type: gradient, frequency: 4, octaves: 6, lacunarity: 2.5, gain: 0.4, amplitude: 0.8, seed: -3 }
  cells: { type: cellular, frequency: 10, regularity: 1, seed: 9 }
layers:
  - behavior: offset(diffuse, grain, 0.2)
  - behavior: texture(silhouette, grain) * texture(specular, cells)
    blend: multiply

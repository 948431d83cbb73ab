# Found by the random style generator (seed 103038): a few pixels next to a steep colour or
# value ramp missed the reference by more than 2/255 while the behavior was within about 1e-4:
# the driver's acos (off by up to 5e-5 on lavapipe) through a ramp of slope ~100. Passes since
# acos: exact became the float32-accurate fit (1ee1b34).
# scene: builtin:sphere 126 12
stylc: 1
lights:
  key: { azimuth: 264.2, elevation: -85.5 }
params:
  curvature_scale: 0.062
maps:
  tone2: { stops: [[0, 0], [1, 0.057]], resolution: 7, paint: [{ tool: flat, range: [0.242, 0.795], value: 0.873 }, { tool: gradient, range: [0.291, 0.417], from: 1, to: 0.909 }, { tool: flat, range: [0.551, 0.828], value: 0.585 }] }
  _ink: { stops: [[0.552, 0.176], [0.708, 0.156], [0.757, 0.956], [0.805, 0.947], [0.805, 0.427], [0.896, 0.798]] }
  m_1:
    stops: [[0, 0.951], [0.069, 0.76], [0.306, 0.912], [0.396, 0.814], [1, 0.416]]
    paint: [{ tool: blur, range: [0.753, 0.783], sigma: 0.009 }, { tool: blur, range: [0.514, 0.967], sigma: 0.223 }]
  ramp: { stops: [[0.317, "#3847f8"], [0.371, "#b5b51dff"], [0.433, [0.094, 0.132, 0.107, 1]], [0.496, "#e901d4ff"], [0.496, [0.565, 0.288, 0.813]], [0.953, [0.717, 0.036, 0.749]]], interpolation: linear, paint: [{ tool: flat, range: [0.059, 0.715], value: "#4ad26619" }] }
  gloss: { stops: [[0.099, [0.469, 0.784, 0.924]], [0.583, [0.246, 0.78, 0.061, 0.043]], [0.583, "#e6d75a31"]] }
  toon: { stops: [[0, "#3c31faff"], [0.692, [0.898, 0.628, 0.013, 1]], [0.866, "#654941"], [1, "#6943eb74"]], resolution: 1000 }
noise:
  cells: { type: gradient, frequency: 0.94, octaves: 1, lacunarity: 1.89, gain: 0.91, amplitude: 0.24, seed: 1708183012 }
layers:
  - { behavior: "silhouette", value_map: m_1, color_map: ramp, blend: add, opacity: 0.065 }

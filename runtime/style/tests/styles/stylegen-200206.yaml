# stylegen seed 200206: check with --mesh builtin:knot --orbit 3,-50
stylc: 1
name: "gen-style 59012"
description: "generated: \"quotes\", colons: and # hashes"
lights:
  fill: { direction: [-0.09, -0.08, 0.07] }
  kicker-2: { azimuth: 303.2, elevation: -77.9 }
maps:
  rim: { stops: [[0, 0], [1, 0.477]], resolution: 256 }
  bands: { stops: [[0, 0.601], [0.071, 0.801], [1, 0.425]], paint: [{ tool: blur, range: [0.325, 0.77], sigma: 0.213 }, { tool: gradient, range: [0.645, 0.928], from: 0.561, to: 0.186 }] }
  gloss: { stops: [[0.138, "#375cf7ff"], [0.586, "#38bc2682"], [0.586, [0.143, 0.019, 0.558, 0.621]], [0.792, [0.784, 0.622, 0.715]], [0.935, [0.864, 0.102, 0.775, 1]]], interpolation: linear, paint: [{ tool: flat, range: [0.354, 0.354], value: "#a3d3dd" }, { tool: flat, range: [0.419, 0.419], value: [0.954, 0.008, 0.243] }, { tool: gradient, range: [0.381, 0.393], from: "#09bbfd26", to: [0.543, 0.951, 0.357, 1] }] }
  _ink:
    stops: [[0.232, [0.483, 0.707, 0.39, 0.106]]]
  tone2:
    stops: [[0.042, "#97e857"], [0.089, "#337277"], [0.169, [0.77, 0.317, 0.675, 1]], [0.318, [0.539, 0.443, 0.611]], [0.569, [0.988, 0.477, 0.664, 0.649]], [0.873, "#2cc5aa6c"]]
    interpolation: linear
quality:
  acos: approx
  precision: high
  noise_subpixel: keep
layers:
  - { behavior: "map(silhouette, rim)", opacity: 0 }
  - { behavior: "specular(fill)", value_map: bands, color_map: gloss, blend: normal }

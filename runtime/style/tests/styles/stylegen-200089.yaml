# stylegen seed 200089: check with --mesh builtin:torus --orbit 168,34
stylc: 1
name: "gen-style 71558"
lights:
  kicker-2: { azimuth: 317.7, elevation: 62.8 }
  key: { direction: [-0.56, 0.38, 0.08], intensity: 2.41 }
params:
  curvature_scale: 0.169
  thickness_range: 3.737
maps:
  tone2: { stops: [[0, 0.311], [0.111, 0.37], [0.622, 0.312], [0.622, 0.386], [0.881, 0], [1, 0.678]], paint: [{ tool: flat, range: [0.436, 0.796], value: 0.543 }, { tool: blur, range: [0.015, 0.346], sigma: 0.179 }, { tool: gradient, range: [0.427, 0.657], from: 0.269, to: 0.42 }] }
  rim: { stops: [[0.127, 0.333], [0.427, 0.688], [0.476, 0.139], [0.693, 1], [0.978, 0.327]], interpolation: smooth }
  bands:
    stops: [[0.64, 0.153], [0.769, 0.362], [0.881, 0.266]]
    paint: [{ tool: gradient, range: [0.07, 0.897], from: 1, to: 0.696 }, { tool: flat, range: [0.563, 0.945], value: 1 }, { tool: gradient, range: [0.436, 0.557], from: 0.41, to: 0.121 }]
  key:
    stops: [[0.092, [0.237, 0.645, 0.304, 1]], [0.106, [0.068, 0.164, 0.356, 0.641]], [0.134, "#90e5b5"], [0.185, "#8be3e7"], [0.809, "#16542f"]]
    paint: [{ tool: gradient, range: [0.074, 0.966], from: [0.96, 0.773, 0.692, 0.853], to: [0.081, 0.9, 0.323] }, { tool: blur, range: [0.038, 0.524], sigma: 0.254 }]
  _ink: { stops: [[0, "#46a039"], [0, "#dd220f"], [0.133, [0.433, 0.504, 0.239, 0.258]], [0.149, [0.405, 0.45, 0.202]], [0.808, [0.95, 0.358, 0.599]], [1, [0.286, 0.204, 0.257, 1]]], interpolation: smooth }
noise:
  cells: { type: cellular, frequency: 0.42, regularity: 0.25 }
  fbm3: { type: gradient, frequency: 3.16, gain: 0.04, seed: 1801337119, lic: { field: tangent, rotate: 0, length: 38, steps: 4 } }
  n-1: { type: gradient, frequency: 2.7, octaves: 2, lacunarity: 3.83, amplitude: 1.11 }
quality:
  acos: approx
  precision: high
  lic_field: full
  curvature_stencil: box
layers:
  - { name: "layer 0", behavior: "map(diffuse(kicker-2), bands)", value_map: rim, color_map: _ink, blend: multiply }
  - { name: "layer 1", behavior: "diffuse(kicker-2)", blend: screen, opacity: 0.282 }

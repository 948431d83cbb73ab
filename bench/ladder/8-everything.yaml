# Pay-for-what-you-use ladder (bench/cost/ladder_bench): every feature at once — two lights,
# every parametrization, gradient and cellular noise (offset and texture perturbations), LIC
# along the gradient and along the tangent, every blend mode, painted and stepped maps.
stylc: 1
name: 8-everything
lights:
  key: { azimuth: 35, elevation: 40 }
  fill: { direction: [-0.8, 0.3, -0.5], intensity: 0.5 }
params:
  curvature_scale: 0.1
  thickness_range: 1.0
noise:
  grain: { type: gradient, frequency: 8, octaves: 3, seed: 7 }
  cells: { type: cellular, frequency: 12, regularity: 0.5, seed: 3 }
  strokes: { type: gradient, frequency: 45, amplitude: 1.6, seed: 2, lic: { field: gradient, rotate: 90, length: 12, steps: 12 } }
  brushed: { type: gradient, frequency: 60, amplitude: 1.4, seed: 5, lic: { field: tangent, length: 10, steps: 10 } }
maps:
  tones:
    stops: [[0.0, "#2b2f45"], [0.5, "#6a5a7a"], [1.0, "#f0d8b8"]]
    interpolation: smooth
    paint:
      - { tool: flat, range: [0.80, 0.90], value: "#f8e4c8" }
      - { tool: blur, range: [0.70, 1.00], sigma: 0.02 }
  bands:
    stops: [[0.0, 0.2], [0.5, 0.6], [0.8, 1.0]]
    interpolation: constant
  gloss:
    stops: [[0.0, 0.0], [0.9, 0.0], [0.96, 1.0], [1.0, 1.0]]
    interpolation: smooth
  white:
    stops: [[0.0, [1.0, 1.0, 1.0, 0.0]], [1.0, [1.0, 1.0, 1.0, 1.0]]]
  rim:
    stops: [[0.0, 1.0], [0.2, 1.0], [0.45, 0.0], [1.0, 0.0]]
    interpolation: smooth
  cyan:
    stops: [[0.0, [0.0, 0.9, 1.0, 0.0]], [1.0, [0.0, 0.9, 1.0, 1.0]]]
  ridges:
    stops: [[0.0, 0.0], [0.72, 0.0], [0.88, 1.0], [1.0, 1.0]]
    interpolation: smooth
  thin:
    stops: [[0.0, 0.55], [1.0, 1.0]]
  hatch:
    stops: [[0.0, [0.1, 0.1, 0.2, 0.0]], [1.0, [0.1, 0.1, 0.2, 0.6]]]
  warm:
    stops: [[0.0, [0.5, 0.45, 0.4, 1.0]], [1.0, [0.75, 0.6, 0.5, 1.0]]]
layers:
  - name: diffuse
    behavior: diffuse(key)
    perturb: [{ offset: { noise: grain, scale: 0.2 } }]
    color_map: tones
  - name: fill
    behavior: diffuse(fill)
    value_map: bands
    perturb: [{ texture: { noise: cells } }]
    blend: overlay
    opacity: 0.4
  - name: specular
    behavior: screen(specular(key), specular(fill))
    value_map: gloss
    color_map: white
    blend: add
  - name: silhouette
    behavior: map(silhouette, rim) * invert(map(diffuse(key), gloss))
    color_map: cyan
    blend: screen
  - name: curvature
    behavior: curvature
    value_map: ridges
    color_map: white
    blend: screen
    opacity: 0.5
  - name: thickness
    behavior: thickness
    value_map: thin
    blend: multiply
  - name: noise
    behavior: texture(invert(diffuse(key)), grain)
    color_map: hatch
  - name: lic
    behavior: texture(invert(diffuse(key)), strokes)
    color_map: hatch
    blend: multiply
  - name: brushed
    behavior: texture(specular(key), brushed)
    color_map: warm
    blend: overlay
    opacity: 0.3

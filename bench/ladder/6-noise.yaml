# Pay-for-what-you-use ladder (bench/cost/ladder_bench): + solid noise
stylc: 1
name: 6-noise
lights:
  key: { azimuth: 35, elevation: 40 }
params:
  curvature_scale: 0.1
  thickness_range: 1.0
noise:
  grain: { type: gradient, frequency: 8, octaves: 3, seed: 7 }
maps:
  tones:
    stops: [[0.0, "#2b2f45"], [0.5, "#6a5a7a"], [1.0, "#f0d8b8"]]
    interpolation: smooth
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
layers:
  - name: diffuse
    behavior: diffuse(key)
    color_map: tones
  - name: specular
    behavior: specular(key)
    value_map: gloss
    color_map: white
    blend: add
  - name: silhouette
    behavior: silhouette
    value_map: rim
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

# Fusion benchmark (bench/fusion): four layers that share no parametrization — one per base
# parametrization that needs no extra G-buffer pass (diffuse, specular, silhouette, curvature).
# Fusing can only save the per-pass work here (G-buffer fetches, view vector, compositing
# reads and writes); the issue's goal for it is >= 1.4x over one pass per layer.
stylc: 1
name: four-independent
lights:
  key: { azimuth: 35, elevation: 40 }
params:
  curvature_scale: 0.1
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
  gold:
    stops: [[0.0, [1.0, 0.8, 0.3, 0.0]], [1.0, [1.0, 0.8, 0.3, 0.8]]]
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
    color_map: gold
    blend: screen

# Fusion benchmark (bench/fusion): four layers sharing parametrizations — curvature in three
# layers, diffuse(key) in three, specular in one. Fused, common-subexpression elimination
# computes each parametrization once; one pass per layer computes curvature three times. The
# issue's goal for it is >= 2x over one pass per layer.
stylc: 1
name: four-shared
lights:
  key: { azimuth: 35, elevation: 40 }
params:
  curvature_scale: 0.1
maps:
  tones:
    stops: [[0.0, "#2b2f45"], [0.5, "#6a5a7a"], [1.0, "#f0d8b8"]]
    interpolation: smooth
  unlit:
    stops: [[0.0, 1.0], [0.42, 1.0], [0.52, 0.0], [1.0, 0.0]]
    interpolation: smooth
  lit:
    stops: [[0.0, 0.0], [0.5, 0.0], [0.6, 1.0], [1.0, 1.0]]
    interpolation: smooth
  ridges:
    stops: [[0.0, 0.0], [0.72, 0.0], [0.88, 1.0], [1.0, 1.0]]
    interpolation: smooth
  creases:
    stops: [[0.0, 1.0], [0.3, 1.0], [0.45, 0.0], [1.0, 0.0]]
    interpolation: smooth
  broad:
    stops: [[0.0, 0.0], [0.72, 0.0], [0.90, 1.0], [1.0, 1.0]]
    interpolation: smooth
  cyan:
    stops: [[0.0, [0.0, 0.9, 1.0, 0.0]], [1.0, [0.0, 0.9, 1.0, 1.0]]]
  ink:
    stops: [[0.0, [0.1, 0.05, 0.1, 0.0]], [1.0, [0.1, 0.05, 0.1, 0.7]]]
  glow:
    stops: [[0.0, "#fff6d600"], [0.5, "#ffe9a8c0"], [1.0, "#ffffffff"]]
layers:
  - name: base
    behavior: diffuse(key)
    color_map: tones
  - name: edge
    behavior: map(curvature, ridges) * map(diffuse(key), unlit)
    color_map: cyan
    blend: screen
  - name: crease
    behavior: map(curvature, creases) * map(diffuse(key), lit)
    color_map: ink
  - name: highlight
    behavior: multiply(map(specular, broad), map(curvature, ridges))
    color_map: glow
    blend: add

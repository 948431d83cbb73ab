# The artist's loop benchmark (bench/cost/artist_loop_main.cpp): a two-layer style, edited
# and re-rendered at 512x512. The benchmark rewrites the "* 0.99" (a constant in the edge
# behavior: new shader code) and the "#d8692a" stop (same shader, new atlas).
stylc: 1
name: artist-two-layer
lights:
  key: { azimuth: 35, elevation: 40 }
params:
  curvature_scale: 0.1
maps:
  orange:
    stops: [[0.0, "#3a1c0b"], [0.45, "#8a3a14"], [0.6, "#d8692a"], [1.0, "#ff9a3c"]]
    interpolation: smooth
  rim:
    stops: [[0.0, 1.0], [0.2, 1.0], [0.45, 0.0], [1.0, 0.0]]
    interpolation: smooth
  ridges:
    stops: [[0.0, 0.0], [0.72, 0.0], [0.88, 1.0], [1.0, 1.0]]
    interpolation: smooth
  unlit:
    stops: [[0.0, 1.0], [0.42, 1.0], [0.52, 0.0], [1.0, 0.0]]
    interpolation: smooth
  cyan:
    stops: [[0.0, [0.0, 0.9, 1.0, 0.0]], [1.0, [0.0, 0.9, 1.0, 1.0]]]
layers:
  - name: base
    behavior: diffuse(key)
    color_map: orange
  - name: edge
    behavior: screen(map(silhouette, rim), map(curvature, ridges)) * map(diffuse(key), unlit) * 0.99
    color_map: cyan
    blend: screen

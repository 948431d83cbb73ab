# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: edge-light
description: orange diffuse, cyan edge light on silhouettes and sharp convex features, only where unlit (RR-9225 fig. 16)

lights:
  key: { azimuth: 35, elevation: 40 }

params:
  # kappa is about 1/r for a feature of screen radius r (normalized screen units): a few units
  # for the whole object, tens on sharp features. 0.1 keeps the body near 0.65 and pushes
  # edges toward 1; tune per mesh and framing.
  curvature_scale: 0.1

maps:
  orange:
    stops: [[0.0, "#3a1c0b"], [0.45, "#8a3a14"], [0.6, "#d8692a"], [1.0, "#ff9a3c"]]
    interpolation: smooth
  rim:
    # silhouette 0 at grazing angles: keep a band along the outline
    stops: [[0.0, 1.0], [0.2, 1.0], [0.45, 0.0], [1.0, 0.0]]
    interpolation: smooth
  ridges:
    # curvature 0.5 is flat; keep clearly convex features only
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
    # Screen merges the two behaviors (logical or), multiply masks them (logical and).
    behavior: screen(map(silhouette, rim), map(curvature, ridges)) * map(diffuse(key), unlit)
    color_map: cyan
    blend: screen

# yaml-language-server: $schema=../docs/style-format.schema.json
stylc: 1
name: curvature-highlight
description: specular highlights kept only on sharp convex edges, value-mapped specular times value-mapped curvature (RR-9225 fig. 17)

lights:
  key: { azimuth: 35, elevation: 40 }

params:
  # kappa is about 1/r for a feature of screen radius r (normalized screen units): a few units
  # for the whole object, tens on sharp features. 0.1 keeps the body near 0.65 and pushes
  # edges toward 1; also resizes the edge highlights (paper, sec. 9).
  curvature_scale: 0.1

maps:
  matte:
    stops: [[0.0, "#1d2230"], [0.5, "#3e4a63"], [1.0, "#93a3bd"]]
    interpolation: smooth
  broad:
    # a broad specular lobe: edges are thin, so the highlight must be wide to catch them
    stops: [[0.0, 0.0], [0.72, 0.0], [0.90, 1.0], [1.0, 1.0]]
    interpolation: smooth
  sharp:
    stops: [[0.0, 0.0], [0.72, 0.0], [0.88, 1.0], [1.0, 1.0]]
    interpolation: smooth
  edge_glow:
    stops: [[0.0, "#fff6d600"], [0.5, "#ffe9a8c0"], [1.0, "#ffffffff"]]

layers:
  - name: base
    behavior: diffuse          # one light: diffuse == diffuse() == diffuse(key)
    color_map: matte
  - name: edge_highlight
    behavior: multiply(map(specular, broad), map(curvature, sharp))
    color_map: edge_glow
    blend: add
